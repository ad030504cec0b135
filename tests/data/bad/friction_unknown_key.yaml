# expect: joints[1].friction.stiction: unknown key "stiction" (allowed keys: viscous, coulomb, smooth, offset, side)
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
      inertia: {xx: 0.001, yy: 0.02, zz: 0.02}
    friction: {viscous: 0.1, stiction: 0.2}
