# robots/puma560.yaml (Corke's Robotics Toolbox model of the PUMA 560: Armstrong, Khatib and
# Burdick's links, the motors' Jm and G) with rotor_model: reflected, the toolbox's own rotor
# model: each rotor adds G^2 Jm to the diagonal of the inertia matrix and nothing else (RTB's
# inertia() and rne()). The numeric suite checks every generated function of it against the
# runtime's Newton-Euler with reflected rotors (tests/numeric/CMakeLists.txt).
name: puma560_reflected
rotor_model: reflected
gravity: [0, 0, -9.81]
joints:
  - name: joint1
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.67183, theta: 0}
    link:
      mass: 0                    # as RTB (see "Link 1" above)
      com: [0, 0, 0]
      inertia: {xx: 0, yy: 0.35, zz: 0}
    motor: {gear_ratio: -62.6111, inertia: 0.0002}
    friction: {viscous: 5.8018217679508, coulomb: [24.7313845, -27.2358285]}
    limits: {lower: -8*pi/9, upper: 8*pi/9}
  - name: joint2
    type: revolute
    dh: {a: {value: 0.4318, symbol: a2}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 17.4
      com: [-0.3638, 0.006, 0.2275]
      inertia: {xx: 0.12, yy: 0.514, zz: 0.539}  # RTB: [0.13, 0.524, 0.539] (see PITFALL, link 3)
    motor: {gear_ratio: 107.815, inertia: 0.0002}
    friction: {viscous: 9.496868641825, coulomb: [13.58469, -7.654865]}
    limits: {lower: -11*pi/18, upper: 11*pi/18}
  - name: joint3
    type: revolute
    dh: {a: {value: 0.0203, symbol: a3}, alpha: -pi/2, d: {value: 0.15005, symbol: d3}, theta: 0}
    link:
      mass: 4.8
      com: [-0.0203, -0.0141, 0.07]
      inertia: {xx: 0.076, yy: 0.086, zz: 0.0225}  # RTB: [0.066, 0.086, 0.0125] (see PITFALL, link 3)
    motor: {gear_ratio: -53.7063, inertia: 0.0002}
    friction: {viscous: 3.9804259903722, coulomb: [7.0892316, -5.6391615]}
    limits: {lower: -3*pi/4, upper: 3*pi/4}
  - name: joint4
    type: revolute
    dh: {a: 0, alpha: pi/2, d: {value: 0.4318, symbol: d4}, theta: 0}
    link:
      mass: 0.82
      com: [0, 0.019, 0]
      inertia: {xx: 0.0018, yy: 0.0013, zz: 0.0018}
    motor: {gear_ratio: 76.0364, inertia: 0.000033}
    friction: {viscous: 0.411645229697152, coulomb: [0.85160768, -1.28501516]}
    limits: {lower: -133*pi/90, upper: 133*pi/90}
  - name: joint5
    type: revolute
    dh: {a: 0, alpha: -pi/2, d: 0, theta: 0}
    link:
      mass: 0.34
      com: [0, 0, 0]
      inertia: {xx: 0.0003, yy: 0.0004, zz: 0.0003}
    motor: {gear_ratio: 71.923, inertia: 0.000033}
    friction: {viscous: 0.4272830209354, coulomb: [0.66600698, -1.0428835]}
    limits: {lower: -5*pi/9, upper: 5*pi/9}
  - name: joint6
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link:
      mass: 0.09
      com: [0, 0, 0.032]
      inertia: {xx: 0.00015, yy: 0.00015, zz: 0.00004}
    motor: {gear_ratio: 76.686, inertia: 0.000033}
    friction: {viscous: 0.2158232532732, coulomb: [0.30367656, -0.805203]}
    limits: {lower: -133*pi/90, upper: 133*pi/90}
