# Universal Robots UR5 (CB3), standard DH, manufacturer ("official") values.
# Source: ../shared/reference/ur5.yaml, block parameters.official: Universal Robots' article
#   "DH Parameters for calculations of kinematics and dynamics" (universal-robots.com), as
#   transcribed by UR into UniversalRobots/Universal_Robots_ROS2_Description@2221ec0f720fb1af99339eb891639b499b62f1da
#   config/ur5/default_kinematics.yaml and config/ur5/physical_parameters.yaml.
#   a, d, alpha (theta offsets 0), masses and COM (in the distal DH frame j) as given there.
#   This is NOT the RTB variant (RTB's UR5 has d1 = 0.089459, m6 = 0.1897, link-5 COM y = -0.0018).
# Inertia (choice): UR publishes no UR5 inertia, and point masses make the inertia matrix
#   singular (e.g. link 6's COM [0, 0, -0.001159] lies on its own joint axis z5 = z6, so nothing
#   resists qdd6). The tensors are therefore taken from the cylinder approximation of the same
#   ROS2 description (physical_parameters.yaml "tensor", = reference block
#   ros2_urdf_inertia_cylinder_approx), numbers written exactly as published there (they are the
#   doubles of m (3 r^2 + h^2) / 12 and m r^2 / 2, e.g. 0.014972358333333331 = 0.01497235833...).
#   They are given about the COM in the URDF link frames, diag(ixx, iyy, izz) in an inertial frame
#   rotated by the listed rpy, and had to be rotated into the DH frames: I_DH = R^T I_URDF R, where
#   R = R_{URDF<-DH} (x_URDF = R x_DH + t). R is read off the published COM mapping
#   (physical_parameters.yaml comments "y: -model.z" etc., "model" = the DH values) and agrees
#   with the URDF joint origins (default_kinematics.yaml / urdf/ur_macro.xacro):
#     link       URDF cog                    DH com                      R = R_{URDF<-DH}   inertial rpy
#     shoulder   [0, -0.00193, -0.02561]     [0, -0.02561, 0.00193]      Rx(pi/2)           0
#     upper_arm  [-0.2125, 0, 0.11336]       [0.2125, 0, 0.11336]        I (t = [a2, 0, 0])  (0, pi/2, 0)
#     forearm    [-0.24225, 0, 0.0265]       [0.15, 0, 0.0265]           I (t = [a3, 0, 0])  (0, pi/2, 0)
#     wrist_1    [0, -0.01634, -0.0018]      [0, -0.0018, 0.01634]       Rx(pi/2)           0
#     wrist_2    [0, 0.01634, -0.0018]       [0, 0.0018, 0.01634]        Rx(-pi/2)          0
#     wrist_3    [0, 0, -0.001159]           [0, 0, -0.001159]           I                  0
#   With the cylinder tensor diag(A, A, C) (C about the cylinder axis):
#     shoulder, wrist_1, wrist_2: Rx(+-pi/2) swaps y and z    -> DH diag(A, C, A)
#     upper_arm, forearm: Ry(pi/2) puts the cylinder axis on x -> DH diag(C, A, A)
#     wrist_3: unchanged                                      -> DH diag(A, A, C)
#   (each cylinder axis ends up on its link's physical axis: y1 = z0 for the shoulder, x2, x3
#   along the arm, y4 = z3 for wrist 1, y5 = z4 for wrist 2, z6 for wrist 3). All products are 0.
# Gravity [0, 0, -9.81]. No tool (the flange is the frame-6 origin). No motors, no friction:
#   UR publishes neither.
# Limits: UniversalRobots/Universal_Robots_ROS2_Description@8ef39b34648e476d39a14745e9b8101615d8db35
#   config/ur5/joint_limits.yaml, citing the UR5/CB3 user manual v3.13 and UR's "Max. joint
#   torques" article: +-360 deg = +-2*pi, 180 deg/s = pi rad/s, 150 N m (joints 1-3), 28 N m
#   (joints 4-6). The elbow's +-180 deg in that file is an artificial ROS/MoveIt restriction
#   ("half its actual joint position limit"); the manual's +-360 deg is used here.
name: ur5
gravity: [0, 0, -9.81]
joints:
  - name: shoulder_pan_joint
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.089159, theta: 0}
    link:
      mass: 3.7
      com: [0, -0.02561, 0.00193]
      inertia: {xx: 0.014972358333333331, yy: 0.01040625, zz: 0.014972358333333331}
    limits: {lower: -2*pi, upper: 2*pi, velocity: pi, effort: 150}
  - name: shoulder_lift_joint
    type: revolute
    dh: {a: -0.425, alpha: 0, d: 0, theta: 0}
    link:
      mass: 8.393
      com: [0.2125, 0, 0.11336]
      inertia: {xx: 0.0151074, yy: 0.13388583541666665, zz: 0.13388583541666665}
    limits: {lower: -2*pi, upper: 2*pi, velocity: pi, effort: 150}
  - name: elbow_joint
    type: revolute
    dh: {a: -0.39225, alpha: 0, d: 0, theta: 0}
    link:
      mass: 2.33
      com: [0.15, 0, 0.0265]
      inertia: {xx: 0.004095, yy: 0.031216803515624995, zz: 0.031216803515624995}
    limits: {lower: -2*pi, upper: 2*pi, velocity: pi, effort: 150}
  - name: wrist_1_joint
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.10915, theta: 0}
    link:
      mass: 1.219
      com: [0, -0.0018, 0.01634]
      inertia: {xx: 0.002013889583333333, yy: 0.0021942, zz: 0.002013889583333333}
    limits: {lower: -2*pi, upper: 2*pi, velocity: pi, effort: 28}
  - name: wrist_2_joint
    type: revolute
    dh: {a: 0, alpha: -pi/2, d: 0.09465, theta: 0}
    link:
      mass: 1.219
      com: [0, 0.0018, 0.01634]
      inertia: {xx: 0.0018310395833333333, yy: 0.0021942, zz: 0.0018310395833333333}
    limits: {lower: -2*pi, upper: 2*pi, velocity: pi, effort: 28}
  - name: wrist_3_joint
    type: revolute
    dh: {a: 0, alpha: 0, d: 0.0823, theta: 0}
    link:
      mass: 0.1879
      com: [0, 0, -0.001159]
      inertia: {xx: 8.062475833333332e-05, yy: 8.062475833333332e-05, zz: 0.0001321171875}
    limits: {lower: -2*pi, upper: 2*pi, velocity: pi, effort: 28}
