# expect: joints[0].link.origin: expected one of com (the centre of mass) or origin (the inertial frame), found both
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 2, com: [0.1, 0, 0], origin: {xyz: [0.1, 0, 0]}, inertia: {xx: 0.02, yy: 0.02, zz: 0.02}}
