# robots/panda.yaml (Gaz et al., RA-L 2019, the identified p_hat set) with every link's tensor
# moved to the link-frame origin by the parallel-axis theorem, I_O = I_C + m (c^T c E - c c^T),
# in exact decimals (written with Python's fractions): the same bodies in the link-frame form
# (inertia_about: link_frame). The golden test forms.* checks that its header is robots/panda.yaml's
# byte for byte (but for the banner's line naming the source file).
name: panda
gravity: [0, 0, -9.80665]
joints:
  - name: panda_joint1
    type: revolute
    mdh: {a: 0, alpha: 0, d: 0.333, theta: 0}
    link:
      mass: 4.970684
      com: [0.003875, 0.002081, 0]
      inertia_about: link_frame
      inertia: {xx: 0.703391525850273724, xy: -0.0001790829744405, xz: 0.006772, yy: 0.7066846379269375, yz: 0.019169, zz: 0.009213163777211224}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint2
    type: revolute
    mdh: {a: 0, alpha: -pi/2, d: 0, theta: 0}
    link:
      mass: 0.646926
      com: [-0.003141, -0.02872, 0.003495]
      inertia_about: link_frame
      inertia: {xx: 0.00850351162402155, xy: -0.00398335888393552, xz: 0.01026110182100817, yy: 0.028124284712194956, yz: 0.0007689361029464, zz: 0.026534991901690206}
    limits: {lower: -1.7628, upper: 1.7628, velocity: 2.1750, effort: 87}
  - name: panda_joint3
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0.316, theta: 0}
    link:
      mass: 3.228604
      com: [0.027518, 0.039252, -0.066502]
      inertia_about: link_frame
      inertia: {xx: 0.056494926014070832, xy: -0.008248333140675744, xz: -0.005487648106562256, yy: 0.052878381999606112, yz: -0.004377257121839584, zz: 0.018249202292520112}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint4
    type: revolute
    mdh: {a: 0.0825, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 3.587895
      com: [-0.05317, 0.104419, 0.027454]
      inertia_about: link_frame
      inertia: {xx: 0.067677270250859915, xy: 0.02771584317362585, xz: 0.0039053550262761, yy: 0.03239943042445132, yz: -0.00164448757736927, zz: 0.077586149052539595}
    limits: {lower: -3.0718, upper: -0.0698, velocity: 2.1750, effort: 87}
  - name: panda_joint5
    type: revolute
    mdh: {a: -0.0825, alpha: -pi/2, d: 0.384, theta: 0}
    link:
      mass: 1.225946
      com: [-0.011953, 0.041065, -0.038437]
      inertia_about: link_frame
      inertia: {xx: 0.039427570958035524, xy: -0.00151524447332703, xz: -0.004600245517563106, yy: 0.031460372325260388, yz: 0.00216405205209813, zz: 0.010869510762828564}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
  - name: panda_joint6
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 1.666555
      com: [0.060149, -0.014117, -0.010517]
      inertia_about: link_frame
      inertia: {xx: 0.00248046035817079, xy: 0.001524110902883315, xz: -0.000103758917218685, yy: 0.01056776613310695, yz: 0.000093569097314605, zz: 0.01179456023023895}
    limits: {lower: -0.0175, upper: 3.7525, velocity: 2.6100, effort: 12}
  - name: panda_joint7
    type: revolute
    mdh: {a: 0.088, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 0.735522
      com: [0.010517, -0.004252, 0.061597]
      inertia_about: link_frame
      inertia: {xx: 0.015320008390949586, xy: -0.000395108718315752, xz: -0.001672482661783778, yy: 0.012899064612428356, yz: -0.000548359106408232, zz: 0.004909651967360946}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
tool: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
