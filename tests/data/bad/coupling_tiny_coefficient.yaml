# expect: joints[1].coupling: joint "elbow" coupled to "shoulder": expected a coefficient of magnitude between 1e-6 and 1e6, got 1e-07 (dyngen's input limit)
name: coupled
gravity: [0, -9.81, 0]
joints:
  - name: shoulder
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
  - name: elbow
    type: revolute
    origin: {xyz: [0.3, 0, 0]}
    axis: [0, 0, 1]
    coupling: 1e-7*shoulder
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
  - name: wrist
    type: revolute
    origin: {xyz: [0.3, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
