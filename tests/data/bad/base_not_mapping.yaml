# expect: base: expected a mapping {xyz: [x, y, z], rpy: [r, p, y]} (the base in the world)
name: tree
gravity: [0, 0, -9.81]
base: [0, 0, 1]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0.3, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [0.1, 0, 0], inertia: {xx: 0.01, yy: 0.01, zz: 0.01}}
