# The parallelogram arm of Siciliano, Sciavicco, Villani, Oriolo, *Robotics: Modelling, Planning
# and Control* (Springer, 2009), Sec. 7.3.3: a closed chain, modelled as in the book by opening
# it into a tree of two virtual manipulators -- joints 1', 2', 3' (theta1p, theta2p, theta3p) and
# joint 1'' (theta1pp), both chains starting at the base -- and imposing the closure. Because of
# the parallelogram the dependent joint angles are linear in the two actuated ones:
#   theta2' = theta1'' - theta1',   theta3' = pi - theta2' = pi - theta1'' + theta1',
# written below as `coupling:`; the generated model is the book's reduced model in
# q_a = (theta1', theta1''): tau_a = B_a(q_a) qdd_a + C_a qd_a + g_a, B_a = A^T B A.
# The book's notation: a_i link lengths, l_i the distance of link i's centre of mass from its
# joint axis along the link, m_li and I_li its mass and moment of inertia about the joint axis
# direction through the centre of mass. The parallelogram makes a_2' = a_1'' (link 2' and link
# 1'' are opposite sides): both are the length `a1pp` here, so that the reduced model reads as
# the book's. Link 3' passes through the tip of link 1'' at distance a_1' from joint 3' (the
# other pair of opposite sides); its centre of mass lies lbar_3' = l_3' - a_1' beyond that point.
# Choices made here (the book gives no numbers):
#   - Frames: general (origin + axis), the link frame of each joint on its axis, x along the
#     link, so that a link's centre of mass is at [l_i, 0, 0] (the book's l_i directly).
#   - The arm moves in the x-y plane; gravity g0 = [0, -9.81, 0] (y up), as in Sec. 7.3.2.
#   - Lengths (m): a_1' = 0.4, a_2' = a_1'' = 0.25; the tool at a_3' = 0.7 along link 3'.
#     Centres of mass: l_1' = 0.2, l_2' = 0.125, l_3' = 0.45 (lbar_3' = 0.05), l_1'' = 0.125.
#   - Masses (kg) 4, 1.5, 3, 1.5 and moments of inertia about z through the centre of mass
#     (kg m^2) 0.06, 0.008, 0.15, 0.008; the x and y moments are those of thin rods along x
#     (xx small, yy = zz), which never enter the planar motion.
#   - No motors, no friction: the book's model has none.
#   - The closure point is a named frame on each side (closure_on_3p, closure_on_1pp): their
#     poses coincide at every q_a, which the tests check.
name: parallelogram
gravity: [0, -9.81, 0]
joints:
  - name: theta1p
    type: revolute
    parent: base
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 4, com: [0.2, 0, 0], inertia: {xx: 0.0005, yy: 0.06, zz: 0.06}}
  - name: theta1pp
    type: revolute
    parent: base
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 1.5, com: [0.125, 0, 0], inertia: {xx: 0.0001, yy: 0.008, zz: 0.008}}
  - name: theta2p
    type: revolute
    parent: theta1p
    origin: {xyz: [{value: 0.4, symbol: a1p}, 0, 0]}
    axis: [0, 0, 1]
    coupling: theta1pp - theta1p
    link: {mass: 1.5, com: [0.125, 0, 0], inertia: {xx: 0.0001, yy: 0.008, zz: 0.008}}
  - name: theta3p
    type: revolute
    parent: theta2p
    origin: {xyz: [{value: 0.25, symbol: a1pp}, 0, 0]}
    axis: [0, 0, 1]
    coupling: pi - theta2p
    link: {mass: 3, com: [0.45, 0, 0], inertia: {xx: 0.001, yy: 0.15, zz: 0.15}}
tool: {xyz: [{value: 0.7, symbol: a3p}, 0, 0]}
frames:
  - {name: closure_on_3p, parent: theta3p, origin: {xyz: [{value: 0.4, symbol: a1p}, 0, 0]}}
  - {name: closure_on_1pp, parent: theta1pp, origin: {xyz: [{value: 0.25, symbol: a1pp}, 0, 0]}}
