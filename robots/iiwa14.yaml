# KUKA LBR iiwa 14 R820, general (URDF-style) frames.
# Source: ../shared/urdf/iiwa14.urdf, reduced from IFL-CAMP/iiwa_stack@011eb2d2
#   iiwa_description/urdf/iiwa14.urdf (joint origins, axes and inertials identical to the later
#   iiwa14.xacro; see ../shared/urdf/SOURCES.md).
# Mapping and choices:
#   - Base frame = iiwa_link_0 (world_iiwa_joint is the identity). iiwa_link_0 is fixed to the
#     world, so its inertial (5 kg) never enters the dynamics and is not listed.
#   - Each revolute iiwa_joint_i: origin xyz/rpy and axis exactly as in the URDF, with the
#     angles written exactly: 1.57079632679 -> pi/2, -1.57079632679 -> -pi/2,
#     3.14159265359 -> pi (the URDF's 11-decimal roundings of these angles).
#   - Links iiwa_link_1..7: mass, COM (inertial origin xyz, in the link frame = joint frame) and
#     the diagonal tensor ixx, iyy, izz as in the URDF; the inertial rpy is 0 for all of them, so
#     no rotation is needed (URDF ixy etc. are tensor elements, the same convention as dyngen's).
#   - Tool: the fixed iiwa_joint_ee, xyz (0, 0, 0.045), rpy (0, -1.57079632679, 0) -> (0, -pi/2, 0),
#     in iiwa_link_7; iiwa_link_ee has no inertial.
#   - Limits from the URDF <limit> tags: effort 300, velocity 10 (what the URDF says; KUKA's
#     datasheet rates are lower), lower/upper written as the exact angles the URDF rounds:
#     2.96705972839 = 170 deg = 17*pi/18, 2.09439510239 = 120 deg = 2*pi/3,
#     3.05432619099 = 175 deg = 35*pi/36.
#   - Gravity [0, 0, -9.81] (the URDF root frame's z is up; SOURCES.md).
#   - KUKA publishes no motor or friction data: no motors, no friction.
name: iiwa14
gravity: [0, 0, -9.81]
joints:
  - name: iiwa_joint_1
    type: revolute
    origin: {xyz: [0, 0, 0.1575], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      mass: 4
      com: [0, -0.03, 0.12]
      inertia: {xx: 0.1, yy: 0.09, zz: 0.02}
    limits: {lower: -17*pi/18, upper: 17*pi/18, velocity: 10, effort: 300}
  - name: iiwa_joint_2
    type: revolute
    origin: {xyz: [0, 0, 0.2025], rpy: [pi/2, 0, pi]}
    axis: [0, 0, 1]
    link:
      mass: 4
      com: [0.0003, 0.059, 0.042]
      inertia: {xx: 0.05, yy: 0.018, zz: 0.044}
    limits: {lower: -2*pi/3, upper: 2*pi/3, velocity: 10, effort: 300}
  - name: iiwa_joint_3
    type: revolute
    origin: {xyz: [0, 0.2045, 0], rpy: [pi/2, 0, pi]}
    axis: [0, 0, 1]
    link:
      mass: 3
      com: [0, 0.03, 0.13]
      inertia: {xx: 0.08, yy: 0.075, zz: 0.01}
    limits: {lower: -17*pi/18, upper: 17*pi/18, velocity: 10, effort: 300}
  - name: iiwa_joint_4
    type: revolute
    origin: {xyz: [0, 0, 0.2155], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    link:
      mass: 2.7
      com: [0, 0.067, 0.034]
      inertia: {xx: 0.03, yy: 0.01, zz: 0.029}
    limits: {lower: -2*pi/3, upper: 2*pi/3, velocity: 10, effort: 300}
  - name: iiwa_joint_5
    type: revolute
    origin: {xyz: [0, 0.1845, 0], rpy: [-pi/2, pi, 0]}
    axis: [0, 0, 1]
    link:
      mass: 1.7
      com: [0.0001, 0.021, 0.076]
      inertia: {xx: 0.02, yy: 0.018, zz: 0.005}
    limits: {lower: -17*pi/18, upper: 17*pi/18, velocity: 10, effort: 300}
  - name: iiwa_joint_6
    type: revolute
    origin: {xyz: [0, 0, 0.2155], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    link:
      mass: 1.8
      com: [0, 0.0006, 0.0004]
      inertia: {xx: 0.005, yy: 0.0036, zz: 0.0047}
    limits: {lower: -2*pi/3, upper: 2*pi/3, velocity: 10, effort: 300}
  - name: iiwa_joint_7
    type: revolute
    origin: {xyz: [0, 0.081, 0], rpy: [-pi/2, pi, 0]}
    axis: [0, 0, 1]
    link:
      mass: 0.3
      com: [0, 0, 0.02]
      inertia: {xx: 0.001, yy: 0.001, zz: 0.001}
    limits: {lower: -35*pi/36, upper: 35*pi/36, velocity: 10, effort: 300}
tool: {xyz: [0, 0, 0.045], rpy: [0, -pi/2, 0]}
