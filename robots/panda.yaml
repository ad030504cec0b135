# Franka Emika Panda, modified (Craig) DH, with the identified inertial parameters of
#   C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic Identification of the
#   Franka Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based
#   Optimization", IEEE RA-L 4(4):4147-4154, 2019, doi:10.1109/LRA.2019.2931248,
# as collected in ../shared/reference/panda_gaz2019.yaml from
#   marcocognetti/FrankaEmikaPandaDynModel@24d85ce4e648e2e894c832bfeee9b16711eb1a1a:
#   kinematics  matlab/utils/Load_Franka_DH.m (table [type d theta a alpha], "Convention = modified");
#   parameters  pdf/RA-L_2019_PandaDynIdent_SUPPLEMENTARY_MATERIAL.pdf (rev. Oct 15 2019),
#               Tables VIII (masses, COM) and IX (inertia) = the p_hat set; the same numbers are in
#               matlab/ConvertDynPars2VREP/DynPars2VREP.m.
# Mapping and choices:
#   - mdh rows as published: a = a_{i-1}, alpha = alpha_{i-1}, d_i, theta_i = q_i (offsets 0):
#     A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i).
#   - The 8th row of Load_Franka_DH.m (fixed, d = 0.107: the flange) is the tool frame:
#     tool xyz [0, 0, 0.107], rpy 0. The Franka hand (RTB's extra Tz(0.103) Rz(-pi/4)) is NOT
#     included, nor its mass.
#   - COM c_i in link frame i (metres). c1z is published as "*": z1 = z0 is joint 1's axis, so c1z
#     changes neither the COM velocity (omega_1 x c, omega_1 along z1) nor the gravity torque
#     (gravity is along z0 too; it only shifts the potential energy by a constant); it does not
#     enter the dynamics. DynPars2VREP.m uses 0, so c1z = 0 here.
#   - Inertia: Table IX gives the BARYCENTRIC tensor (about the COM, axes parallel to frame i),
#     per DynPars2VREP.m ("Barycentral Inertia tensor ... in link frame") and per the paper's own
#     Table III pi(p_hat) values. Table order is [xx, xy, xz, yy, yz, zz]; DynPars2VREP.m turns it
#     into the symmetric matrix [xx xy xz; xy yy yz; xz yz zz] (vec2sm), so the off-diagonal
#     numbers are tensor ELEMENTS (dyngen's xy = -int x y dm convention) and map one to one:
#     xx <- 1st, xy <- 2nd, xz <- 3rd, yy <- 4th, yz <- 5th, zz <- 6th.
#     (Not the visp_ros v2.0 reading, which treats them as tensors about the link origin.)
#     All seven tensors are positive definite and satisfy the triangle inequalities (checked).
#   - PITFALL (from the reference file): the repository's generated C++/MATLAB model is NOT the
#     rigid-body model of these p_hat numbers (its coefficients are the least-squares pi_R-E of
#     Table III); the model generated from this file differs from it by up to ~0.13 N m in g.
#   - Gravity g0 = 9.80665 m/s^2 along -z0 (get_GravityVector.m): [0, 0, -9.80665].
#   - Friction OMITTED here, so that this sample stays the rigid-body model the benchmarks and the
#     peer cross-checks compare: Gaz et al. identify the sigmoid model
#     tau_f = phi1 / (1 + exp(-phi2 (qd + phi3))) - phi1 / (1 + exp(-phi2 phi3)) (Table I), which
#     a joint's friction: {smooth: {form: sigmoid, amplitude: phi1, slope: phi2, shift: phi3}}
#     expresses as written (docs/robot-format.md, "friction"; tests/data/friction/ checks it on
#     joints 1 and 3). The linear classical-identification values of Table III (pi_CLS: fv, fc,
#     fo; expressible as viscous, coulomb and offset) are not used: they have a negative fv on
#     joint 6, and are not the paper's final model.
#   - No motors: Gaz et al. identify link-side parameters only (rotor inertias are absorbed).
#   - Limits: Franka Emika's published Panda joint limits (position, velocity, torque), datasheet
#     https://frankaemika.github.io/docs/control_parameters.html ("Limits for Panda"), identical to
#     the <limit> tags of ../shared/urdf/panda.urdf (Gepetto/example-robot-data@39aa9437,
#     robots/panda_description/urdf/panda.urdf). Joint 4 range [-3.0718, -0.0698] excludes q = 0.
name: panda
gravity: [0, 0, -9.80665]
joints:
  - name: panda_joint1
    type: revolute
    mdh: {a: 0, alpha: 0, d: 0.333, theta: 0}
    link:
      mass: 4.970684
      com: [0.003875, 0.002081, 0]
      inertia: {xx: 0.70337, xy: -0.000139, xz: 0.006772, yy: 0.70661, yz: 0.019169, zz: 0.009117}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint2
    type: revolute
    mdh: {a: 0, alpha: -pi/2, d: 0, theta: 0}
    link:
      mass: 0.646926
      com: [-0.003141, -0.02872, 0.003495]
      inertia: {xx: 0.007962, xy: -0.003925, xz: 0.010254, yy: 0.02811, yz: 0.000704, zz: 0.025995}
    limits: {lower: -1.7628, upper: 1.7628, velocity: 2.1750, effort: 87}
  - name: panda_joint3
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0.316, theta: 0}
    link:
      mass: 3.228604
      com: [0.027518, 0.039252, -0.066502]
      inertia: {xx: 0.037242, xy: -0.004761, xz: -0.011396, yy: 0.036155, yz: -0.012805, zz: 0.01083}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint4
    type: revolute
    mdh: {a: 0.0825, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 3.587895
      com: [-0.05317, 0.104419, 0.027454]
      inertia: {xx: 0.025853, xy: 0.007796, xz: -0.001332, yy: 0.019552, yz: 0.008641, zz: 0.028323}
    limits: {lower: -3.0718, upper: -0.0698, velocity: 2.1750, effort: 87}
  - name: panda_joint5
    type: revolute
    mdh: {a: -0.0825, alpha: -pi/2, d: 0.384, theta: 0}
    link:
      mass: 1.225946
      com: [-0.011953, 0.041065, -0.038437]
      inertia: {xx: 0.035549, xy: -0.002117, xz: -0.004037, yy: 0.029474, yz: 0.000229, zz: 0.008627}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
  - name: panda_joint6
    type: revolute
    mdh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 1.666555
      com: [0.060149, -0.014117, -0.010517]
      inertia: {xx: 0.001964, xy: 0.000109, xz: -0.001158, yy: 0.004354, yz: 0.000341, zz: 0.005433}
    limits: {lower: -0.0175, upper: 3.7525, velocity: 2.6100, effort: 12}
  - name: panda_joint7
    type: revolute
    mdh: {a: 0.088, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 0.735522
      com: [0.010517, -0.004252, 0.061597]
      inertia: {xx: 0.012516, xy: -0.000428, xz: -0.001196, yy: 0.010027, yz: -0.000741, zz: 0.004815}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
tool: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
