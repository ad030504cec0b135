# expect: joints[0].friction.side: side: motor needs the joint's motor (its gear ratio k_r carries the motor-side coefficients to the joint); add motor: {gear_ratio, inertia}, or give joint-side coefficients
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    friction: {viscous: 1e-3, side: motor}
