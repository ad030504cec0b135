# expect: joints[0].friction.smooth: a smooth Coulomb friction in a robot with coupled joints is not supported yet; use viscous and Coulomb friction there
name: arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link: {mass: 2, com: [0, 0, 0], inertia: {xx: 0.02, yy: 0.01, zz: 0.02}}
    friction: {smooth: {form: tanh, amplitude: 0.5, slope: 10}}
  - name: elbow
    type: revolute
    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}
    link: {mass: 1, com: [-0.2, 0, 0], inertia: {xx: 0.001, yy: 0.02, zz: 0.02}}
    coupling: 2*shoulder
