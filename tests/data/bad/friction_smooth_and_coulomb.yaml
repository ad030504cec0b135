# expect: joints[0].friction.smooth: expected one Coulomb model, coulomb (discontinuous) or smooth, found both
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    friction: {coulomb: 0.5, smooth: {form: tanh, amplitude: 0.5, slope: 10}}
