# The anthropomorphic arm (robots/anthropomorphic3.yaml) with smooth Coulomb friction on every
# joint: the sigmoid of Gaz et al., RA-L 2019 (the Panda's identified joints 1 and 3, from
# ../shared/reference/panda_gaz2019.yaml: phi1, phi2, phi3 as amplitude, slope, shift), and tanh
# with viscous friction and a motor on joint 2; constant offsets on joints 2 and 3 (so every joint
# has an Fo parameter, joint 1's zero). The numeric suite checks every generated
# function of it against the runtime (the friction, the regressor's amplitude columns, the
# derivatives against dual numbers through exp and tanh), in both header variants.
name: smooth_friction_arm
gravity: [0, 0, -9.81]
joints:
  - name: joint1
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 8
      com: [0, -0.15, 0]
      inertia: {xx: 2/25, yy: 1/25, zz: 2/25}
    friction:    # Gaz et al.'s joint 1 (sigmoid, phi1, phi2, phi3)
      smooth: {form: sigmoid, amplitude: 0.54615, slope: 5.1181, shift: 0.039533}
  - name: joint2
    type: revolute
    dh: {a: {value: 0.5, symbol: a2}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 10
      com: [-0.25, 0, 0]
      inertia: {xx: 1/80, yy: 103/480, zz: 103/480}
    motor: {gear_ratio: 100, inertia: 1e-4}
    friction: {viscous: 0.2, smooth: {form: tanh, amplitude: 0.8, slope: 20}, offset: -0.05}
  - name: joint3
    type: revolute
    dh: {a: {value: 0.4, symbol: a3}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 6
      com: [-0.2, 0, 0]
      inertia: {xx: 3/400, yy: 67/800, zz: 67/800}
    friction:    # Gaz et al.'s joint 3: a negative shift
      viscous: 0.05
      offset: 0.02
      smooth: {form: sigmoid, amplitude: 0.64068, slope: 10.136, shift: -0.04607}
