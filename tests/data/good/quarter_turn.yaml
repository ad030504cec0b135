# Two joints whose second frame is turned by pi/4 about x: the exact geometry holds sqrt(2)
# (the report printed it as LaTeX only after a fix; symbolic_report_test.cpp).
name: quarter_turn
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    origin: {xyz: [0, 0, 0.3], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      mass: 1.5
      com: [0.1, 0, 0]
      inertia: {xx: 0.01, yy: 0.02, zz: 0.02}
  - name: j2
    type: revolute
    origin: {xyz: [0.4, 0, 0], rpy: [pi/4, 0, 0]}
    axis: [0, 0, 1]
    link:
      mass: 1
      com: [0.2, 0, 0]
      inertia: {xx: 0.01, yy: 0.015, zz: 0.015}
