# expect: joints[1].link.inertia: the tensor about the centre of mass it implies, I_C = I_O - m (c^T c E - c c^T), is not physical: expected principal moments satisfying the triangle inequality
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.3, theta: 0}
    link:
      mass: 2
      com: [0, -0.1, 0]
      inertia: {xx: 0.02, yy: 0.01, zz: 0.02}
  - name: elbow
    type: revolute
    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}
    link:
      mass: 1.5
      com: [-0.2, 0, 0]
      inertia_about: link_frame
      inertia: {xx: 0.001, yy: 0.08, zz: 0.14}
