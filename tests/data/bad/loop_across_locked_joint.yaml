# expect: loops[0].frames: frames "coupler_tip" and "block_tip" move together (no independent joint moves one without the other: they are on one link, or only locked joints separate them): the loop closes nothing
name: linkage
gravity: [0, -9.81, 0]
joints:
  - name: crank
    type: revolute
    parent: base
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 0.5, com: [0.05, 0, 0], inertia: {xx: 0.00001, yy: 0.0004, zz: 0.0004}}
  - name: coupler
    type: revolute
    parent: crank
    origin: {xyz: [0.1, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 1.0, com: [0.175, 0, 0], inertia: {xx: 0.00002, yy: 0.01, zz: 0.01}}
  - name: block
    type: revolute
    parent: coupler
    origin: {xyz: [0.35, 0, 0]}
    axis: [0, 0, 1]
    coupling: 0.25
    link: {mass: 0.1, com: [0.01, 0, 0], inertia: {xx: 0.00001, yy: 0.00001, zz: 0.00001}}
  - name: rocker
    type: revolute
    parent: base
    origin: {xyz: [0.4, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.8, com: [0.15, 0, 0], inertia: {xx: 0.00002, yy: 0.006, zz: 0.006}}
frames:
  - {name: coupler_tip, parent: coupler, origin: {xyz: [0.35, 0, 0]}}
  - {name: block_tip, parent: block, origin: {xyz: [0.02, 0, 0]}}
  - {name: rocker_tip, parent: rocker, origin: {xyz: [0.3, 0, 0]}}
loops:
  - {name: pin, frames: [coupler_tip, block_tip], constraint: planar_point}
actuated: [crank]
