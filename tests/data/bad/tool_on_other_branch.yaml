# expect: joints[1]: the tool (or payload) follows a fixed joint that is not on the link of the last moving joint "elbow"
name: tree
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0.3, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.01, yy: 0.01, zz: 0.01}}
  - name: elbow
    parent: base
    type: revolute
    dh: {a: 0.3, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.01, yy: 0.01, zz: 0.01}}
  - name: flange
    parent: shoulder
    type: fixed
    origin: {xyz: [0.1, 0, 0]}
tool: {xyz: [0, 0, 0.1]}
