# expect: joints[2].link: merged with the link it is fixed to, the body is not physical: expected principal moments satisfying the triangle inequality
# A point mass and, on a fixed joint, a massless body with Iyy = 0.35 alone (accepted: a lumped
# inertia on a massless link, as the PUMA's link 1): merged, they are one body with mass that
# no mass distribution can have.
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
  - name: elbow
    type: revolute
    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [-0.2, 0, 0], inertia: {xx: 0, yy: 0, zz: 0}}
  - name: bracket
    type: fixed
    origin: {xyz: [0, 0, 0]}
    link: {mass: 0, com: [0, 0, 0], inertia: {xx: 0, yy: 0.35, zz: 0}}
