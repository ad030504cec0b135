# Planar two-link arm with motors: the two-link planar arm of Siciliano, Sciavicco, Villani,
# Oriolo, *Robotics: Modelling, Planning and Control* (Springer, 2009), Sec. 7.3.2:
#   - model:   Sec. 7.3.2 (Lagrange: Jacobians, B(q), C, g);
#              motors "p_{m_i} = p_{i-1}, z_{m_i} = z_{i-1}" (Sec. 7.1.1: the rotor of
#              motor i sits on link i-1 and spins at omega_{i-1} + k_ri qd_i z_{m_i});
#   - numbers: the numerical example of Sec. 7.3.2:
#              a1 = a2 = 1 m, l1 = l2 = 0.5 m, m_l1 = m_l2 = 50 kg, I_l1 = I_l2 = 10 kg m^2,
#              k_r1 = k_r2 = 100, m_m1 = m_m2 = 5 kg, I_m1 = I_m2 = 0.01 kg m^2.
# Choices made here (everything else is the book's):
#   - Frames: standard DH, a_i = 1, alpha_i = 0, d_i = 0, theta_i = 0 (offset), as in the book's
#     Newton-Euler example (Sec. 7.5.3, quantities in the current frame: r^i_{i-1,i} =
#     [a_i, 0, 0], R^{i-1}_i = Rz(q_i)). Frame i sits at the distal end of link i, so the COM of
#     link i (at l_i = 0.5 from joint i, i.e. mid-link) is at l_i - a_i = -0.5 along x_i:
#     com = [-0.5, 0, 0] (the book's l_{C_i} = l_i - a_i).
#   - Plane and gravity: the arm moves in the base x-y plane, q = 0 stretched along x0; gravity
#     g0 = [0, -9.81, 0] (Sec. 7.5.3, Newton-Euler initial conditions: pdd_0 - g_0 = [0, g, 0]),
#     so that the book's g_1 = (m_l1 l1 + m_m2 a1 + m_l2 a1) g c1 + m_l2 l2 g c12 and
#     g_2 = m_l2 l2 g c12 hold with g = 9.81 m/s^2 (the value of g is chosen here).
#   - Link inertia: the book gives only I_l = 10 kg m^2 about the COM and the joint axis (z).
#     The full tensor chosen here is diag(xx, yy, zz) = diag(1, 10, 10) (a thick-rod-like body
#     along x_i: principal moments 1, 10, 10 satisfy the triangle inequalities). In the planar
#     motion the angular velocity is always along z, so xx and yy never enter the dynamics.
#   - Motors: gear ratio k_r = 100 (positive), rotor inertia I_m = 0.01 about the spin axis,
#     rotor mass m_m = 5; position and axis left at their defaults (p_{i-1} and z_{i-1}, as in
#     the book). transverse_inertia is left at 0 (never enters: all rotations are about z).
#     Motor 1 sits on the base, so its mass does nothing; motor 2 sits on link 1 at p1 and adds
#     m_m2 a1^2 + I_m2 to b11, k_r2 I_m2 to b12 and m_m2 a1 g c1 to g1, exactly as in the book.
#   - No friction and no limits (the book's example gives none).
#   - a1 and a2 are marked as symbols: with --symbolic-params the generated code reads them from
#     the parameter array, and the report's entries read like the book's (a1 s2, ...).
name: planar2
gravity: [0, -9.81, 0]
joints:
  - name: joint1
    type: revolute
    dh: {a: {value: 1, symbol: a1}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 50
      com: [-0.5, 0, 0]
      inertia: {xx: 1, yy: 10, zz: 10}
    motor:
      gear_ratio: 100
      inertia: 0.01
      mass: 5
  - name: joint2
    type: revolute
    dh: {a: {value: 1, symbol: a2}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 50
      com: [-0.5, 0, 0]
      inertia: {xx: 1, yy: 10, zz: 10}
    motor:
      gear_ratio: 100
      inertia: 0.01
      mass: 5
