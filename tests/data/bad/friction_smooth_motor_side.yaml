# expect: joints[0].friction.side: a smooth Coulomb model is given joint side (its slope would scale with the gear ratio); give it without side: motor
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    motor: {gear_ratio: 100, inertia: 1e-4}
    friction: {side: motor, smooth: {form: tanh, amplitude: 0.5, slope: 10}}
