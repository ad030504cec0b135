# expect: joints[0].friction.smooth.shift: a tanh model has no shift (it is odd in qd); use form: sigmoid
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    friction: {smooth: {form: tanh, amplitude: 0.5, slope: 10, shift: 0.01}}
