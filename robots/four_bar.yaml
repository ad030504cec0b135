# A planar four-bar linkage (crank-rocker), the simplest closed chain: a loop of four links and
# four revolute joints, one of them actuated. Modelled as Siciliano et al., *Robotics*, Sec. 7.3.3
# model the parallelogram arm: the loop is cut open at the coupler-rocker pin into a tree of two
# branches from the base (crank + coupler, and rocker), and a loop closure makes the coupler's tip
# and the rocker's tip coincide in the plane (`loops:`). The generated header gives the tree's
# model plus phi(q), J_c and Jdot_c qd; the runtime closes the loop, projects and simulates
# (docs/guide.md, "Closed chains"). Illustrative numbers, chosen here:
#   - ground link d = 0.4 m (the rocker's pivot at x = 0.4), crank a = 0.1 m, coupler b = 0.35 m,
#     rocker c = 0.3 m: s + l = 0.5 <= p + q = 0.65 (Grashof), so the crank turns fully.
#   - uniform rods: masses 0.5, 1.0, 0.8 kg, centres of mass mid-link, moments m L^2 / 12 about
#     the centre (z and y), a small x moment (thin rods along x).
#   - vertical plane (x-y), gravity [0, -9.81, 0]; no motors, no friction.
name: four_bar
gravity: [0, -9.81, 0]
joints:
  - name: crank
    type: revolute
    parent: base
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 0.5, com: [0.05, 0, 0], inertia: {xx: 0.00001, yy: 0.000417, zz: 0.000417}}
    limits: {effort: 5}
  - name: coupler
    type: revolute
    parent: crank
    origin: {xyz: [0.1, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 1.0, com: [0.175, 0, 0], inertia: {xx: 0.00002, yy: 0.0102, zz: 0.0102}}
  - name: rocker
    type: revolute
    parent: base
    origin: {xyz: [0.4, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.8, com: [0.15, 0, 0], inertia: {xx: 0.00002, yy: 0.006, zz: 0.006}}
frames:
  - {name: coupler_tip, parent: coupler, origin: {xyz: [0.35, 0, 0]}}
  - {name: rocker_tip, parent: rocker, origin: {xyz: [0.3, 0, 0]}}
loops:
  - {name: pin, frames: [coupler_tip, rocker_tip], constraint: planar_point, plane: xy}
actuated: [crank]
