# The consumer tests' robot: the anthropomorphic arm of robots/anthropomorphic3.yaml with motors
# on joints 2 and 3 and joint friction, so that the build-time model has rotors and friction to
# get right. check_model.cpp builds the same arm by hand as a runtime Chain: keep them equal.
name: consumer_arm
gravity: [0, 0, -9.81]
joints:
  - name: shoulder_yaw
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 8
      com: [0, -0.15, 0]
      inertia: {xx: 2/25, yy: 1/25, zz: 2/25}
    friction: {viscous: 0.5, coulomb: 0.25}
  - name: shoulder_pitch
    type: revolute
    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}
    link:
      mass: 10
      com: [-0.25, 0, 0]
      inertia: {xx: 1/80, yy: 103/480, zz: 103/480}
    motor: {gear_ratio: 100, inertia: 1/10000, mass: 1.5, transverse_inertia: 1/20000}
    friction: {viscous: 0.75, coulomb: [0.3, -0.4]}
  - name: elbow
    type: revolute
    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}
    link:
      mass: 6
      com: [-0.2, 0, 0]
      inertia: {xx: 3/400, yy: 67/800, zz: 67/800}
    motor: {gear_ratio: -50, inertia: 1/5000, mass: 1, position: [0, 0, 0.05]}
