# expect: joints: expected at least one revolute or prismatic joint, got only fixed ones
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: flange
    type: fixed
    origin: {xyz: [0.3, 0, 0]}
    link: {mass: 2, com: [0.1, 0, 0], inertia: {xx: 0.02, yy: 0.02, zz: 0.02}}
