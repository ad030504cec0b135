# expect: joints[1]: expected a joint mapping {name, type, dh | mdh | origin + axis, link, ...}, got "elbow"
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
  - elbow
