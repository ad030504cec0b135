# expect: joints[1].link.parameters[0]: expected a non-negative number (kg), got -1.5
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
      parameters: [-1.5, -0.3, 0, 0, 0.001, 0, 0, 0.08, 0, 0.08]
      physical_consistency: false
