# Couplings whose joints' sines and cosines cannot be exact polynomials in the independent ones
# (symbolic/coupled_coordinates.cpp), checked by tests/numeric/coupled_model_test.cpp like the
# sample robots with couplings: an integer ratio with an offset of 0.5 rad (cos 0.5 is not
# rational), one with pi/4 (a surd), and a total degree of 9 (past the polynomial limit of 8).
# Each used to make the exact base-parameter step take minutes; now each joint's sine and cosine
# are computed from its angle and the whole file generates in well under a second.
name: offsets_and_degrees
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 2, com: [0.1, 0.02, 0.05], inertia: {xx: 0.01, yy: 0.02, zz: 0.03, xy: 0.001}}
    friction: {viscous: 0.1, coulomb: [0.3, -0.2]}
    motor: {gear_ratio: 10, inertia: 0.001}
  - name: j2
    type: revolute
    origin: {xyz: [0.3, 0, 0.1], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    coupling: 2*j1 + 0.5
    link: {mass: 1.5, com: [0.15, 0.01, -0.02], inertia: {xx: 0.01, yy: 0.015, zz: 0.02, xz: 0.002}}
    friction: {viscous: 0.2, coulomb: [0.5, -0.4]}
  - name: j3
    type: revolute
    origin: {xyz: [0.25, 0.05, 0], rpy: [0, -pi/2, 0]}
    axis: [0, 0, 1]
    link: {mass: 1.0, com: [0.1, 0.0, 0.03], inertia: {xx: 0.005, yy: 0.006, zz: 0.007}}
    friction: {viscous: 0.05, coulomb: 0.1}
  - name: j4
    type: revolute
    origin: {xyz: [0.2, 0, 0]}
    axis: [0, 0, 1]
    coupling: 3*j3 - j2 + pi/4
    link: {mass: 0.5, com: [0.05, 0.01, 0.0], inertia: {xx: 0.002, yy: 0.002, zz: 0.003}}
    friction: {viscous: 0.03}
  - name: j5
    type: revolute
    parent: j3
    origin: {xyz: [0.1, 0.1, 0], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    coupling: 5*j1 + 4*j3
    link: {mass: 0.7, com: [0.05, 0.0, 0.02], inertia: {xx: 0.001, yy: 0.001, zz: 0.001}}
    friction: {viscous: 0.4}
tool: {xyz: [0.1, 0, 0]}
