# expect: payload.mass: expected a non-negative number (kg), got -1
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 2, com: [0.1, 0, 0], inertia: {xx: 0.02, yy: 0.02, zz: 0.02}}
payload: {mass: -1, com: [0, 0, 0], inertia: {xx: 0, yy: 0, zz: 0}}
