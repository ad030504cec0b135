# robots/panda.yaml (Gaz et al., RA-L 2019, the identified p_hat set) with every link as its
# standard parameter vector [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz] (first moments m c and
# the tensor about the link-frame origin, in exact decimals written with Python's fractions): the
# same bodies in the parameters form. The golden test forms.* checks that its header is
# robots/panda.yaml's byte for byte (but for the banner's line naming the source file).
name: panda
gravity: [0, 0, -9.80665]
joints:
  - name: panda_joint1
    type: revolute
    mdh: {a: 0, alpha: 0, d: 0.333, theta: 0}
    link:
      parameters: [4.970684, 0.0192614005, 0.010343993404, 0, 0.703391525850273724, -0.0001790829744405, 0.006772, 0.7066846379269375, 0.019169, 0.009213163777211224]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint2
    type: revolute
    mdh: {a: 0, alpha: -pi/2, d: 0, theta: 0}
    link:
      parameters: [0.646926, -0.002031994566, -0.01857971472, 0.00226100637, 0.00850351162402155, -0.00398335888393552, 0.01026110182100817, 0.028124284712194956, 0.0007689361029464, 0.026534991901690206]
    limits: {lower: -1.7628, upper: 1.7628, velocity: 2.1750, effort: 87}
  - name: panda_joint3
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0.316, theta: 0}
    link:
      parameters: [3.228604, 0.088844724872, 0.126729164208, -0.214708623208, 0.056494926014070832, -0.008248333140675744, -0.005487648106562256, 0.052878381999606112, -0.004377257121839584, 0.018249202292520112]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint4
    type: revolute
    mdh: {a: 0.0825, alpha: pi/2, d: 0, theta: 0}
    link:
      parameters: [3.587895, -0.19076837715, 0.374644408005, 0.09850206933, 0.067677270250859915, 0.02771584317362585, 0.0039053550262761, 0.03239943042445132, -0.00164448757736927, 0.077586149052539595]
    limits: {lower: -3.0718, upper: -0.0698, velocity: 2.1750, effort: 87}
  - name: panda_joint5
    type: revolute
    mdh: {a: -0.0825, alpha: -pi/2, d: 0.384, theta: 0}
    link:
      parameters: [1.225946, -0.014653732538, 0.05034347249, -0.047121686402, 0.039427570958035524, -0.00151524447332703, -0.004600245517563106, 0.031460372325260388, 0.00216405205209813, 0.010869510762828564]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
  - name: panda_joint6
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    link:
      parameters: [1.666555, 0.100241616695, -0.023526756935, -0.017527158935, 0.00248046035817079, 0.001524110902883315, -0.000103758917218685, 0.01056776613310695, 0.000093569097314605, 0.01179456023023895]
    limits: {lower: -0.0175, upper: 3.7525, velocity: 2.6100, effort: 12}
  - name: panda_joint7
    type: revolute
    mdh: {a: 0.088, alpha: pi/2, d: 0, theta: 0}
    link:
      parameters: [0.735522, 0.007735484874, -0.003127439544, 0.045305948634, 0.015320008390949586, -0.000395108718315752, -0.001672482661783778, 0.012899064612428356, -0.000548359106408232, 0.004909651967360946]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
tool: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
