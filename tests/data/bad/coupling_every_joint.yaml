# expect: joints[0].coupling: every joint is coupled (the model would have no coordinates)
name: coupled
gravity: [0, -9.81, 0]
joints:
  - name: shoulder
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    coupling: pi/4
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
