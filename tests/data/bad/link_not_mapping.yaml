# expect: joints[1].link: expected a mapping {mass, com, inertia}, {mass, origin, inertia} or {parameters: [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]}, got an empty value
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.3, theta: 0}
    link:
      mass: 2
      com: [0, -0.1, 0]
      inertia: {xx: 0.02, yy: 0.01, zz: 0.02}
  - name: elbow
    type: revolute
    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}
    link:
