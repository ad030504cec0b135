# A planar five-bar parallel robot (a "DexTAR"-like pick-and-place arm): two actuated proximal
# links on base pivots 0.2 m apart, two passive distal links whose tips meet at the end effector.
# As for the four-bar (four_bar.yaml) and Siciliano et al., *Robotics*, Sec. 7.3.3, the loop is
# cut open at the tip into two branches from the base and closed again by a planar point loop;
# two joints are actuated (the mechanism has 4 - 2 = 2 degrees of freedom). Illustrative numbers,
# chosen here:
#   - base pivots at x = -0.1 and x = 0.1; proximal links 0.25 m, distal links 0.3 m.
#   - uniform rods: proximal 0.6 kg, distal 0.4 kg, centres mid-link, moments m L^2 / 12.
#   - the horizontal plane (x-y) with gravity along -z, as such robots are mounted: gravity does
#     no work on the planar motion; no motors, no friction.
#   - the tool: the end effector at the tip of the right distal link.
name: five_bar
gravity: [0, 0, -9.81]
joints:
  - name: left_proximal
    type: revolute
    parent: base
    origin: {xyz: [-0.1, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.6, com: [0.125, 0, 0], inertia: {xx: 0.00002, yy: 0.003125, zz: 0.003125}}
    limits: {effort: 10}
  - name: left_distal
    type: revolute
    parent: left_proximal
    origin: {xyz: [0.25, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.4, com: [0.15, 0, 0], inertia: {xx: 0.00002, yy: 0.003, zz: 0.003}}
  - name: right_proximal
    type: revolute
    parent: base
    origin: {xyz: [0.1, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.6, com: [0.125, 0, 0], inertia: {xx: 0.00002, yy: 0.003125, zz: 0.003125}}
    limits: {effort: 10}
  - name: right_distal
    type: revolute
    parent: right_proximal
    origin: {xyz: [0.25, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.4, com: [0.15, 0, 0], inertia: {xx: 0.00002, yy: 0.003, zz: 0.003}}
tool: {xyz: [0.3, 0, 0]}
frames:
  - {name: left_tip, parent: left_distal, origin: {xyz: [0.3, 0, 0]}}
  - {name: right_tip, parent: right_distal, origin: {xyz: [0.3, 0, 0]}}
loops:
  - {name: end_effector, frames: [left_tip, right_tip], constraint: planar_point, plane: xy}
actuated: [left_proximal, right_proximal]
