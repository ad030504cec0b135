# expect: rotor_model: expected full (the rotor as a body on the previous link, Siciliano et al., Sec. 7.1.1) or reflected (k_r^2 I_m on the diagonal of B alone), got "armature"
name: arm
gravity: [0, 0, -9.81]
rotor_model: armature
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    motor: {gear_ratio: 100, inertia: 1e-4}
