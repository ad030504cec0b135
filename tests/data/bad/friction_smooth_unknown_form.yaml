# expect: joints[0].friction.smooth.form: expected sigmoid (a / (1 + exp(-b (qd + c))) - a / (1 + exp(-b c)), Gaz et al.) or tanh (a tanh(b qd)), got "stribeck"
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    friction: {smooth: {form: stribeck, amplitude: 0.5, slope: 10}}
