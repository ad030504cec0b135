# expect: joints[1].link.inertia: expected principal moments satisfying the triangle inequality I1 + I2 >= I3 (no mass distribution has this inertia), but the principal moments are 0, 2, 4: I1 + I2 - I3 = -2 kg m^2 (50% of the largest principal moment, 4)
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
      inertia: {xx: 1, yy: 1, zz: 4, xy: -1}
