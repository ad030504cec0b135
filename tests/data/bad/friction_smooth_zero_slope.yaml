# expect: joints[0].friction.smooth.slope: expected a positive number (s/rad or s/m), got 0
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    friction: {smooth: {form: sigmoid, amplitude: 0.5, slope: 0, shift: 0.01}}
