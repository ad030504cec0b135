# expect: joints[2].coupling: names the fixed joint "flange"; a coupling is written in moving joints
name: coupled
gravity: [0, -9.81, 0]
joints:
  - name: shoulder
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
  - name: flange
    type: fixed
    origin: {xyz: [0.3, 0, 0]}
  - name: elbow
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    coupling: flange
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
