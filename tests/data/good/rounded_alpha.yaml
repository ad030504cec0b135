# alpha written as vendors round it (1.5708 for pi/2): snapped with a warning, or kept with
# --snap-tolerance 0 (then with a warning that it makes generation slower).
name: rounded
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    dh: {a: 0, alpha: 1.5708, d: 0.3, theta: 0}
    link: {mass: 2, com: [0, -0.1, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
  - name: j2
    type: revolute
    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [-0.2, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
