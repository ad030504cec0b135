# expect: physical_consistency: expected true or false, got "off"
name: arm
gravity: [0, 0, -9.81]
physical_consistency: off
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
