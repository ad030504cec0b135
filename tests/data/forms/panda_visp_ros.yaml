# The Panda's identified parameters of Gaz et al., RA-L 2019 (robots/panda.yaml: masses, centres
# of mass and the Table IX tensors), read as visp_ros v2.0 reads them: the tensors about the
# link-frame origin, not about the centre of mass (../shared/reference/panda_gaz2019.yaml,
# "pitfalls"). A parameter set that exists only in this form: link 2's tensor about its centre of
# mass, I_C = I_O - m (c^T c E - c c^T), breaks the triangle inequality (0.00223 + 0.0281 <
# 0.0306), so no centre-of-mass robot.yaml can hold it; physical_consistency: false keeps it as
# written. tests/numeric/published_parameters_test.cpp checks that its header equals the
# --symbolic-params header evaluated at the vector [m, m c, I_O] taken from this file.
name: panda_visp_ros
physical_consistency: false  # published as written: see above
gravity: [0, 0, -9.80665]
joints:
  - name: panda_joint1
    type: revolute
    mdh: {a: 0, alpha: 0, d: 0.333, theta: 0}
    link:
      mass: 4.970684
      com: [0.003875, 0.002081, 0]
      inertia_about: link_frame
      inertia: {xx: 0.70337, xy: -0.000139, xz: 0.006772, yy: 0.70661, yz: 0.019169, zz: 0.009117}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint2
    type: revolute
    mdh: {a: 0, alpha: -pi/2, d: 0, theta: 0}
    link:
      mass: 0.646926
      com: [-0.003141, -0.02872, 0.003495]
      inertia_about: link_frame
      inertia: {xx: 0.007962, xy: -0.003925, xz: 0.010254, yy: 0.02811, yz: 0.000704, zz: 0.025995}
    limits: {lower: -1.7628, upper: 1.7628, velocity: 2.1750, effort: 87}
  - name: panda_joint3
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0.316, theta: 0}
    link:
      mass: 3.228604
      com: [0.027518, 0.039252, -0.066502]
      inertia_about: link_frame
      inertia: {xx: 0.037242, xy: -0.004761, xz: -0.011396, yy: 0.036155, yz: -0.012805, zz: 0.01083}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint4
    type: revolute
    mdh: {a: 0.0825, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 3.587895
      com: [-0.05317, 0.104419, 0.027454]
      inertia_about: link_frame
      inertia: {xx: 0.025853, xy: 0.007796, xz: -0.001332, yy: 0.019552, yz: 0.008641, zz: 0.028323}
    limits: {lower: -3.0718, upper: -0.0698, velocity: 2.1750, effort: 87}
  - name: panda_joint5
    type: revolute
    mdh: {a: -0.0825, alpha: -pi/2, d: 0.384, theta: 0}
    link:
      mass: 1.225946
      com: [-0.011953, 0.041065, -0.038437]
      inertia_about: link_frame
      inertia: {xx: 0.035549, xy: -0.002117, xz: -0.004037, yy: 0.029474, yz: 0.000229, zz: 0.008627}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
  - name: panda_joint6
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 1.666555
      com: [0.060149, -0.014117, -0.010517]
      inertia_about: link_frame
      inertia: {xx: 0.001964, xy: 0.000109, xz: -0.001158, yy: 0.004354, yz: 0.000341, zz: 0.005433}
    limits: {lower: -0.0175, upper: 3.7525, velocity: 2.6100, effort: 12}
  - name: panda_joint7
    type: revolute
    mdh: {a: 0.088, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 0.735522
      com: [0.010517, -0.004252, 0.061597]
      inertia_about: link_frame
      inertia: {xx: 0.012516, xy: -0.000428, xz: -0.001196, yy: 0.010027, yz: -0.000741, zz: 0.004815}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
tool: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
