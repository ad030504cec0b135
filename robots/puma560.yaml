# Unimation PUMA 560, standard DH, with motor inertias, gear ratios and friction.
# Source: ../shared/reference/puma560_rtb.yaml, i.e. Peter Corke's Robotics Toolbox model
#   petercorke/robotics-toolbox-python@a9ed8d45e92aa221f85955406825e6a272151ece
#   src/roboticstoolbox/models/DH/Puma560.py (same dynamics as robotics-toolbox-matlab@bd7a9d75
#   models/mdl_puma560.m), whose numbers come from P. Corke, B. Armstrong-Helouvry, "A search for
#   consensus among model parameters reported for the PUMA 560 robot", ICRA 1994, pp. 1608-1613
#   (joint limits: Wang & Chen, IEEE Trans. RA 7(4), 1991).
# Taken as published (Puma560.py): a, alpha, d (theta offsets 0), m, r (COM in the distal frame j),
#   I (about the COM, frame-j axes; RTB order [Ixx, Iyy, Izz, Ixy, Iyz, Ixz], all products 0),
#   Jm, G (signed), qlim.
# Choices and conversions:
#   - d1 = 26.45 inch = 26.45 * 0.0254 m = 0.67183 m exactly (Puma560.py: "base = 26.45 * inch",
#     the pedestal, mounting surface to shoulder axis; the reference file shows the double
#     0.6718299999999999). MATLAB's mdl_puma560 has d1 = 0: the dynamics are identical, only
#     forward kinematics moves by 0.67183 m in z.
#   - Gravity [0, 0, -9.81] (world z up, Python RTB's value).
#   - a2, a3, d3, d4 are marked as symbols ({value, symbol}): with --symbolic-params the
#     generated code reads them from the parameter array (the classic PUMA closed forms).
#   - Motors: gear_ratio = G (sign kept as published: -62.6111 and -53.7063 on joints 1 and 3),
#     inertia = Jm (at the motor side), no rotor mass, no transverse inertia, rotor at the default
#     place (p_{j-1}, spinning about z_{j-1}). NOTE: dyngen's motor model (Siciliano et al.,
#     *Robotics*, Sec. 7.1.1) keeps the whole rotor kinetic energy,
#     1/2 Jm (z_m . omega_{j-1} + G qd_j)^2, while RTB's rne only adds G^2 Jm qdd_j. The extra
#     terms vanish for joints 1 (omega_0 = 0) and 2 (z1 is orthogonal to z0) but not from joint 3
#     on (e.g. z2 . omega_2 = qd2 adds Jm3 to M22 and G3 Jm3 = -0.01074126 to M23): dyngen's M(q)
#     differs from RTB's inertia() by such terms
#     (|G_j Jm_j| <= 0.0108 kg m^2 for j >= 3); this is where the sign of G matters.
#   - Friction converted from the motor side (RTB B, Tc) to the joint side, as RTB's rne applies it
#     (tau_f = G^2 B qd + |G| Tc):  viscous = G^2 * B,  coulomb = [|G| * Tc+, |G| * Tc-]
#     (Tc+ for qd > 0, Tc- for qd < 0; Puma560.py comments "[-,+]" but the code uses [+, -]).
#     The products are exact decimals (computed with Python's decimal module, no rounding):
#       j  G          B          Tc+      Tc-       G^2 B              |G| Tc+     |G| Tc-
#       1  -62.6111   0.00148    0.395    -0.435    5.8018217679508    24.7313845  -27.2358285
#       2  107.815    0.000817   0.126    -0.071    9.496868641825     13.58469    -7.654865
#       3  -53.7063   0.00138    0.132    -0.105    3.9804259903722    7.0892316   -5.6391615
#       4  76.0364    0.0000712  0.0112   -0.0169   0.411645229697152  0.85160768  -1.28501516
#       5  71.923     0.0000826  0.00926  -0.0145   0.4272830209354    0.66600698  -1.0428835
#       6  76.686     0.0000367  0.00396  -0.0105   0.2158232532732    0.30367656  -0.805203
#   - Limits: Python qlim in degrees as exact fractions of pi: 160 deg = 8*pi/9, 110 deg = 11*pi/18,
#     135 deg = 3*pi/4, 266 deg = 133*pi/90, 100 deg = 5*pi/9. RTB publishes no velocity or
#     effort limits.
#   - Link 1 as RTB publishes it: m1 = 0 and I1 = [0, 0.35, 0, 0, 0, 0]. A massless link may carry
#     a lumped inertia that no rigid body has (0 + 0 < 0.35 breaks the triangle inequality), and
#     dyngen accepts it (docs/robot-format.md, "link"). Link 1 only ever rotates about z0, which
#     is y1 (alpha1 = pi/2), so omega_1 = qd1 y1 and only I1yy enters its kinetic energy; its COM
#     (r1 = [0, 0, 0], the frame-1 origin [0, 0, d1]) lies on the z0 axis, so it never moves.
#   - PITFALL, link 3 (not flagged in the reference file): RTB's I3 = diag(0.066, 0.086, 0.0125)
#     violates the triangle inequality (0.066 + 0.0125 = 0.0785 < 0.086), so it is no rigid body,
#     which dyngen rejects unless the link says physical_consistency: false (keeping the set as
#     published, with a warning). Fixed here instead WITHOUT changing the joint torques, by moving a
#     non-identifiable amount delta = 0.01 kg m^2 between links 2 and 3 (Khalil's regrouping):
#     add delta (E - u u^T) to I3, u = z2 in frame 3 = [0, -1, 0] (alpha3 = -pi/2), i.e.
#     +delta on I3xx and I3zz; subtract delta (E - z z^T) from I2, z = z2 in frame 2 = [0, 0, 1],
#     i.e. -delta on I2xx and I2yy. Since omega_3 = omega_2 + qd3 z2,
#     |omega_3|^2 - (z2 . omega_3)^2 = |omega_2|^2 - (z2 . omega_2)^2, the two changes of kinetic
#     energy cancel for every motion: M(q), C(q, qd), g(q) are unchanged. Result:
#       I2 = diag(0.13 - 0.01, 0.524 - 0.01, 0.539) = diag(0.12, 0.514, 0.539)   (valid)
#       I3 = diag(0.066 + 0.01, 0.086, 0.0125 + 0.01) = diag(0.076, 0.086, 0.0225) (valid)
#     (any delta in [0.00375, 0.0575] works; 0.01 keeps the numbers short).
name: puma560
gravity: [0, 0, -9.81]
joints:
  - name: joint1
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.67183, theta: 0}
    link:
      mass: 0                    # as RTB (see "Link 1" above)
      com: [0, 0, 0]
      inertia: {xx: 0, yy: 0.35, zz: 0}
    motor: {gear_ratio: -62.6111, inertia: 0.0002}
    friction: {viscous: 5.8018217679508, coulomb: [24.7313845, -27.2358285]}
    limits: {lower: -8*pi/9, upper: 8*pi/9}
  - name: joint2
    type: revolute
    dh: {a: {value: 0.4318, symbol: a2}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 17.4
      com: [-0.3638, 0.006, 0.2275]
      inertia: {xx: 0.12, yy: 0.514, zz: 0.539}  # RTB: [0.13, 0.524, 0.539] (see PITFALL, link 3)
    motor: {gear_ratio: 107.815, inertia: 0.0002}
    friction: {viscous: 9.496868641825, coulomb: [13.58469, -7.654865]}
    limits: {lower: -11*pi/18, upper: 11*pi/18}
  - name: joint3
    type: revolute
    dh: {a: {value: 0.0203, symbol: a3}, alpha: -pi/2, d: {value: 0.15005, symbol: d3}, theta: 0}
    link:
      mass: 4.8
      com: [-0.0203, -0.0141, 0.07]
      inertia: {xx: 0.076, yy: 0.086, zz: 0.0225}  # RTB: [0.066, 0.086, 0.0125] (see PITFALL, link 3)
    motor: {gear_ratio: -53.7063, inertia: 0.0002}
    friction: {viscous: 3.9804259903722, coulomb: [7.0892316, -5.6391615]}
    limits: {lower: -3*pi/4, upper: 3*pi/4}
  - name: joint4
    type: revolute
    dh: {a: 0, alpha: pi/2, d: {value: 0.4318, symbol: d4}, theta: 0}
    link:
      mass: 0.82
      com: [0, 0.019, 0]
      inertia: {xx: 0.0018, yy: 0.0013, zz: 0.0018}
    motor: {gear_ratio: 76.0364, inertia: 0.000033}
    friction: {viscous: 0.411645229697152, coulomb: [0.85160768, -1.28501516]}
    limits: {lower: -133*pi/90, upper: 133*pi/90}
  - name: joint5
    type: revolute
    dh: {a: 0, alpha: -pi/2, d: 0, theta: 0}
    link:
      mass: 0.34
      com: [0, 0, 0]
      inertia: {xx: 0.0003, yy: 0.0004, zz: 0.0003}
    motor: {gear_ratio: 71.923, inertia: 0.000033}
    friction: {viscous: 0.4272830209354, coulomb: [0.66600698, -1.0428835]}
    limits: {lower: -5*pi/9, upper: 5*pi/9}
  - name: joint6
    type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link:
      mass: 0.09
      com: [0, 0, 0.032]
      inertia: {xx: 0.00015, yy: 0.00015, zz: 0.00004}
    motor: {gear_ratio: 76.686, inertia: 0.000033}
    friction: {viscous: 0.2158232532732, coulomb: [0.30367656, -0.805203]}
    limits: {lower: -133*pi/90, upper: 133*pi/90}
