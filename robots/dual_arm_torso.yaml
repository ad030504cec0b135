# A torso with two planar two-link arms: the smallest kinematic tree with what a dual-arm cell
# has (two branches on one moving link, a motor on each joint, tool and camera frames, a base
# placed in the world). Illustrative numbers, chosen here; the kinematics of each arm is the
# two-link planar arm of Siciliano et al., *Robotics*, Sec. 2.9.1, and its rotors follow
# Sec. 7.1.1 (the rotor of joint i rides on the link that carries joint i: both shoulder rotors
# ride on the torso).
#   - base: the torso stands 0.8 m above the world origin on a table, turned 90 degrees about
#     the vertical (world z up, gravity -9.81 along it).
#   - torso: revolute about its vertical axis, 10 kg, COM 0.3 m up.
#   - arms: each shoulder sits 0.2 m to one side of the torso axis, 0.5 m up, its joint axis
#     horizontal (pointing sideways), so each arm swings in a vertical plane: a1 = 0.3 m,
#     a2 = 0.25 m, masses 2 and 1 kg at mid-link, rod-like tensors.
#   - frames: a tool at the end of each arm and a camera on the torso, tilted 30 degrees down;
#     their poses and Jacobians are generated (frame_poses, frame_jacobians, ...).
name: dual_arm_torso
gravity: [0, 0, -9.81]
base: {xyz: [0.5, 0, 0.8], rpy: [0, 0, pi/2]}
joints:
  - name: torso
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 10, com: [0, 0, 0.3], inertia: {xx: 0.4, yy: 0.4, zz: 0.2}}
    motor: {gear_ratio: 100, inertia: 0.0001}
    friction: {viscous: 0.5, coulomb: 1.5}
    limits: {lower: -pi, upper: pi, velocity: 2, effort: 100}
  - name: left_shoulder
    type: revolute
    origin: {xyz: [0, 0.2, 0.5], rpy: [-pi/2, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 2, com: [0.15, 0, 0], inertia: {xx: 0.002, yy: 0.015, zz: 0.015}}
    motor: {gear_ratio: 80, inertia: 0.00005, mass: 0.4}
    limits: {lower: -pi/2, upper: pi/2, velocity: 3, effort: 40}
  - name: left_elbow
    type: revolute
    origin: {xyz: [0.3, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 1, com: [0.125, 0, 0], inertia: {xx: 0.001, yy: 0.005, zz: 0.005}}
    motor: {gear_ratio: 50, inertia: 0.00002, mass: 0.2}
    limits: {lower: -2.5, upper: 2.5, velocity: 3, effort: 20}
  - name: right_shoulder
    parent: torso
    type: revolute
    origin: {xyz: [0, -0.2, 0.5], rpy: [-pi/2, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 2, com: [0.15, 0, 0], inertia: {xx: 0.002, yy: 0.015, zz: 0.015}}
    motor: {gear_ratio: 80, inertia: 0.00005, mass: 0.4}
    limits: {lower: -pi/2, upper: pi/2, velocity: 3, effort: 40}
  - name: right_elbow
    type: revolute
    origin: {xyz: [0.3, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 1, com: [0.125, 0, 0], inertia: {xx: 0.001, yy: 0.005, zz: 0.005}}
    motor: {gear_ratio: 50, inertia: 0.00002, mass: 0.2}
    limits: {lower: -2.5, upper: 2.5, velocity: 3, effort: 20}
frames:
  - {name: left_tool, parent: left_elbow, origin: {xyz: [0.25, 0, 0]}}
  - {name: right_tool, parent: right_elbow, origin: {xyz: [0.25, 0, 0]}}
  - {name: camera, parent: torso, origin: {xyz: [0.1, 0, 0.7], rpy: [0, pi/6, 0]}}
