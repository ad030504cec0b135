name: pendulum
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}
    link: {mass: 1e999, com: [-0.25, 0, 0], inertia: {xx: 0, yy: 0.0417, zz: 0.0417}}
