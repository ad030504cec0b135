# expect: joints[1].coupling: the couplings depend on themselves: elbow -> wrist -> elbow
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
    coupling: wrist
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
  - name: wrist
    type: revolute
    origin: {xyz: [0.3, 0, 0]}
    axis: [0, 0, 1]
    coupling: shoulder - elbow
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
