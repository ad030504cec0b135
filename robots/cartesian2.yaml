# Cartesian two-link arm with motors: the two-link Cartesian arm of Siciliano, Sciavicco,
# Villani, Oriolo, *Robotics: Modelling, Planning and Control* (Springer, 2009), Sec. 7.3.1.
# What the book fixes (and this file reproduces):
#   - two prismatic joints; joint 1 along the vertical z0 (J_P^(l1) = [0 0; 0 0; 1 0]), joint 2
#     horizontal along x0 (J_P^(l2) = [0 1; 0 0; 1 0]);
#   - motors "p_{m_i} = p_{i-1}, z_{m_i} = z_{i-1}": motor 1 on the base spinning about z0,
#     motor 2 carried by link 1 at p1, spinning about z1 = x0 (J_O^(m2) = [0 k_r2; 0 0; 0 0]);
#   - B = diag(m_l1 + m_m2 + k_r1^2 I_m1 + m_l2, m_l2 + k_r2^2 I_m2), g1 = (m_l1 + m_m2 + m_l2) g,
#     g2 = 0, i.e. gravity along -z0: gravity [0, 0, -9.81] (g = 9.81 m/s^2 chosen here).
# NO numbers for this arm are taken from the book. All numbers below are illustrative choices,
# exact and physically valid, picked here:
#   m_l1 = 20 kg, m_l2 = 10 kg; motors m_m1 = m_m2 = 2 kg, I_m1 = I_m2 = 0.0002 kg m^2,
#   k_r1 = k_r2 = 500 rad/m (a rotary motor driving the slide through a screw: the rotor turns
#   500 rad per metre of travel, so k_r^2 I_m = 50 kg of reflected mass).
#   Hence B = diag(20 + 2 + 50 + 10, 10 + 50) = diag(82, 60) kg and g1 = 32 * 9.81 = 313.92 N.
# Frames (standard DH, chosen here so that z0 is vertical and z1 = x0):
#   joint 1: theta = pi/2, alpha = pi/2, a = 0, d = 0 (+ q1):  A1 = Rz(pi/2) Tz(q1) Rx(pi/2), so
#            frame 1 has x1 = y0, y1 = z0, z1 = x0 and its origin at [0, 0, q1];
#   joint 2: all zero (+ q2): A2 = Tz(q2), frame 2 = frame 1 shifted by q2 along z1 = x0.
#   q = 0 puts both frame origins at the base origin.
# Link COMs and inertias (illustrative): link 1 (vertical carriage) COM 0.25 m below its frame
# origin (along -y1 = -z0); link 2 (horizontal slide) COM 0.25 m behind its tip (along -z2 = -x0).
# The links only translate, so neither their COM positions nor their inertia tensors enter the
# dynamics; the tensors are diagonal, positive and satisfy the triangle inequalities.
# Limits: illustrative strokes [0, 1] m and [0, 0.8] m, velocity 0.5 m/s, force 1000 N / 500 N.
# No friction (the book's equations of motion for this arm have none).
name: cartesian2
gravity: [0, 0, -9.81]
joints:
  - name: joint1
    type: prismatic
    dh: {a: 0, alpha: pi/2, d: 0, theta: pi/2}
    link:
      mass: 20
      com: [0, -0.25, 0]
      inertia: {xx: 0.5, yy: 0.1, zz: 0.5}
    motor:
      gear_ratio: 500
      inertia: 0.0002
      mass: 2
    limits: {lower: 0, upper: 1, velocity: 0.5, effort: 1000}
  - name: joint2
    type: prismatic
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    link:
      mass: 10
      com: [0, 0, -0.25]
      inertia: {xx: 0.2, yy: 0.2, zz: 0.05}
    motor:
      gear_ratio: 500
      inertia: 0.0002
      mass: 2
    limits: {lower: 0, upper: 0.8, velocity: 0.5, effort: 500}
