# expect: joints[1].motor.mass: has no effect with rotor_model: reflected (the rotor enters as k_r^2 I_m on the diagonal of B alone); remove it, or write rotor_model: full for the rotor as a body on the previous link
name: arm
gravity: [0, 0, -9.81]
rotor_model: reflected
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    motor: {gear_ratio: 100, inertia: 1e-4}
  - name: elbow
    type: revolute
    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [-0.2, 0, 0], inertia: {xx: 0.001, yy: 0.02, zz: 0.02}}
    motor: {gear_ratio: 50, inertia: 1e-4, mass: 0.3}
