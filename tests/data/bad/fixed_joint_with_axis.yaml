# expect: joints[1].axis: a fixed joint has only name, type, origin and link, got "axis"
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 2, com: [0.1, 0, 0], inertia: {xx: 0.02, yy: 0.02, zz: 0.02}}
  - name: flange
    type: fixed
    origin: {xyz: [0.3, 0, 0]}
    axis: [0, 0, 1]
