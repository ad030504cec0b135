# expect: joints[1].dh.a: symbol "d1" already stands for 3/10 (line 7), got 0.4
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: pi/2, d: {value: 0.3, symbol: d1}, theta: 0}
    link:
      mass: 2
      com: [0, -0.1, 0]
      inertia: {xx: 0.02, yy: 0.01, zz: 0.02}
  - name: elbow
    type: revolute
    dh: {a: {value: 0.4, symbol: d1}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 1.5
      com: [-0.2, 0, 0]
      inertia: {xx: 0.001, yy: 0.02, zz: 0.02}
