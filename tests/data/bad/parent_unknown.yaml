# expect: joints[1].parent: no joint named "elbo"; expected a joint written before this one, or base (base, shoulder, elbow)
name: tree
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0.3, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.01, yy: 0.01, zz: 0.01}}
  - name: elbow
    parent: elbo
    type: revolute
    dh: {a: 0.3, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.01, yy: 0.01, zz: 0.01}}
