# Overlay for puma560.urdf (docs/robot-format.md, "Overlay"): `dyngen robots/urdf/puma560.urdf
# --overlay robots/urdf/puma560_overlay.yaml -o out/` adds what the URDF cannot say.
#   - Motors and friction of the Corke Robotics Toolbox PUMA 560 (robot/Puma560.py, as in
#     robots/puma560.yaml, which gives the sources and the motor-to-joint-side conversion):
#     gear_ratio = G (signs as published), inertia = Jm; viscous = G^2 B, coulomb = |G| [Tc+, Tc-].
#   - A 1.5 kg payload 0.1 m along the tool (link 6) z axis, a 6 cm solid sphere: 2/5 m r^2.
#     It is an example load, not a published one.
joints:
  joint1:
    motor: {gear_ratio: -62.6111, inertia: 0.0002}
    friction: {viscous: 5.8018217679508, coulomb: [24.7313845, -27.2358285]}
  joint2:
    motor: {gear_ratio: 107.815, inertia: 0.0002}
    friction: {viscous: 9.496868641825, coulomb: [13.58469, -7.654865]}
  joint3:
    motor: {gear_ratio: -53.7063, inertia: 0.0002}
    friction: {viscous: 3.9804259903722, coulomb: [7.0892316, -5.6391615]}
  joint4:
    motor: {gear_ratio: 76.0364, inertia: 0.000033}
    friction: {viscous: 0.411645229697152, coulomb: [0.85160768, -1.28501516]}
  joint5:
    motor: {gear_ratio: 71.923, inertia: 0.000033}
    friction: {viscous: 0.4272830209354, coulomb: [0.66600698, -1.0428835]}
  joint6:
    motor: {gear_ratio: 76.686, inertia: 0.000033}
    friction: {viscous: 0.2158232532732, coulomb: [0.30367656, -0.805203]}
payload: {mass: 1.5, com: [0, 0, 0.1], inertia: {xx: 0.00216, yy: 0.00216, zz: 0.00216}}
