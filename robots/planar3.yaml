# Planar three-link arm: the three-link planar arm of Siciliano, Sciavicco, Villani, Oriolo,
# *Robotics: Modelling, Planning and Control* (Springer, 2009), Sec. 3.2.1 (its Jacobian; direct
# kinematics in Sec. 2.9.1): three revolute joints with parallel axes z0 = z1 = z2 = [0, 0, 1],
#   p1 = [a1 c1, a1 s1, 0], p2 = p1 + [a2 c12, a2 s12, 0], p = p2 + [a3 c123, a3 s123, 0],
# i.e. standard DH with a_i, alpha_i = 0, d_i = 0, theta_i = 0 (offset) and q = 0 stretched
# along x0. The tool is the tip of link 3 (origin of frame 3), as the book's p: no tool entry.
# The book's example is kinematics only. Every other number is an illustrative choice made here:
#   - lengths a1 = 1 m, a2 = 0.8 m, a3 = 0.5 m;
#   - each link a uniform solid cylinder of radius r = 0.05 m along its x_i axis, masses
#     m1 = 10 kg, m2 = 8 kg, m3 = 4 kg; COM at mid-link, i.e. com = [-a_i/2, 0, 0] in the distal
#     frame i; tensor about the COM: xx = m r^2 / 2, yy = zz = m (3 r^2 + a_i^2) / 12, written as
#     exact fractions (link 1: 1/80 and 403/480; link 2: 1/100 and 259/600; link 3: 1/200 and
#     103/1200);
#   - the arm moves in a vertical plane: gravity [0, -9.81, 0] (as planar2.yaml);
#   - joint friction (to exercise the symmetric form F_v qd + F_s sgn(qd)): viscous 0.5 N m s/rad,
#     Coulomb 0.2 N m on every joint;
#   - no motors, no limits.
name: planar3
gravity: [0, -9.81, 0]
joints:
  - name: joint1
    type: revolute
    dh: {a: 1, alpha: 0, d: 0, theta: 0}
    link:
      mass: 10
      com: [-0.5, 0, 0]
      inertia: {xx: 1/80, yy: 403/480, zz: 403/480}
    friction: {viscous: 0.5, coulomb: 0.2}
  - name: joint2
    type: revolute
    dh: {a: 0.8, alpha: 0, d: 0, theta: 0}
    link:
      mass: 8
      com: [-0.4, 0, 0]
      inertia: {xx: 1/100, yy: 259/600, zz: 259/600}
    friction: {viscous: 0.5, coulomb: 0.2}
  - name: joint3
    type: revolute
    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}
    link:
      mass: 4
      com: [-0.25, 0, 0]
      inertia: {xx: 1/200, yy: 103/1200, zz: 103/1200}
    friction: {viscous: 0.5, coulomb: 0.2}
