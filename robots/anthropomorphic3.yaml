# Anthropomorphic arm: the anthropomorphic arm of Siciliano, Sciavicco, Villani, Oriolo,
# *Robotics: Modelling, Planning and Control* (Springer, 2009): its Jacobian (Sec. 3.2.2) and its
# arm singularities (Sec. 3.3.3): det(J_P) = -a2 a3 s3 (a2 c2 + a3 c23).
# Kinematics as in the book (standard DH, the classic anthropomorphic arm table, Sec. 2.9):
#   link 1: a1 = 0, alpha1 = pi/2, d1 = 0, theta1 = q1
#   link 2: a2,     alpha2 = 0,    d2 = 0, theta2 = q2
#   link 3: a3,     alpha3 = 0,    d3 = 0, theta3 = q3
# which gives the book's p0 = p1 = 0, z0 = [0, 0, 1], z1 = z2 = [s1, -c1, 0],
# p2 = [a2 c1 c2, a2 s1 c2, a2 s2] and p = [c1 (a2 c2 + a3 c23), s1 (a2 c2 + a3 c23),
# a2 s2 + a3 s23]. The tool is the tip of link 3 (origin of frame 3): no tool entry.
# The book's example is kinematics only; no numbers are taken from it. Illustrative choices
# made here:
#   - a2 = 0.5 m, a3 = 0.4 m;
#   - link 1 (the vertical column turning about z0, hanging below the shoulder): uniform solid
#     cylinder, mass 8 kg, radius 0.1 m, length 0.3 m, axis along y1 (= z0, since alpha1 = pi/2),
#     COM 0.15 m below the shoulder on the z0 axis: com = [0, -0.15, 0] in frame 1;
#     tensor yy = m r^2 / 2 = 1/25, xx = zz = m (3 r^2 + L^2) / 12 = 2/25;
#   - links 2 and 3: uniform solid cylinders of radius 0.05 m along x_i, COM at mid-link
#     (com = [-a_i/2, 0, 0] in the distal frame i); link 2 mass 10 kg (xx = 1/80,
#     yy = zz = 103/480), link 3 mass 6 kg (xx = 3/400, yy = zz = 67/800);
#   - z0 vertical, gravity [0, 0, -9.81];
#   - no motors, no friction, no limits;
#   - a2, a3 marked as symbols: with --symbolic-params the code and the report keep them.
name: anthropomorphic3
gravity: [0, 0, -9.81]
joints:
  - name: joint1
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    link:
      mass: 8
      com: [0, -0.15, 0]
      inertia: {xx: 2/25, yy: 1/25, zz: 2/25}
  - name: joint2
    type: revolute
    dh: {a: {value: 0.5, symbol: a2}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 10
      com: [-0.25, 0, 0]
      inertia: {xx: 1/80, yy: 103/480, zz: 103/480}
  - name: joint3
    type: revolute
    dh: {a: {value: 0.4, symbol: a3}, alpha: 0, d: 0, theta: 0}
    link:
      mass: 6
      com: [-0.2, 0, 0]
      inertia: {xx: 3/400, yy: 67/800, zz: 67/800}
