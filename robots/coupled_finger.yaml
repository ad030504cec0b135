# A planar robotic finger whose distal joint is driven by a linkage from the middle one, as in
# many prosthetic and underactuated hands: the distal (DIP) angle is 2/3 of the middle (PIP)
# angle, the ratio measured for human fingers in free flexion. A coupling with a coefficient that
# is not an integer: the DIP joint's sine and cosine are computed from its angle (2/3 q_pip), not
# expanded, and the model is reduced to the two actuated joints (docs/robot-format.md, "Coupled
# joints"; the reduction is that of Siciliano et al., *Robotics*, Sec. 7.3.3). Illustrative
# numbers, chosen here:
#   - phalanges 45, 25 and 20 mm, uniform rods of 30, 15 and 8 g (moments m L^2 / 12 about the
#     centre, a small moment about the rod's axis);
#   - the MCP and PIP joints driven by motors through gears of 50 (rotor inertia 1e-7 kg m^2);
#   - viscous friction on all three joints and a Coulomb friction on the linkage of the DIP joint
#     (its sign follows the PIP joint's velocity, the coefficient being positive);
#   - the finger flexes in a vertical plane: gravity [0, -9.81, 0]; the tool is the fingertip.
name: coupled_finger
gravity: [0, -9.81, 0]
joints:
  - name: mcp
    type: revolute
    origin: {}
    axis: [0, 0, 1]
    link: {mass: 0.03, com: [0.0225, 0, 0], inertia: {xx: 0.00000001, yy: 0.0000050625, zz: 0.0000050625}}
    motor: {gear_ratio: 50, inertia: 0.0000001}
    friction: {viscous: 0.0005}
    limits: {lower: -pi/6, upper: pi/2, velocity: 6, effort: 0.5}
  - name: pip
    type: revolute
    origin: {xyz: [0.045, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.015, com: [0.0125, 0, 0], inertia: {xx: 0.000000005, yy: 0.00000078125, zz: 0.00000078125}}
    motor: {gear_ratio: 50, inertia: 0.0000001}
    friction: {viscous: 0.0003}
    limits: {lower: 0, upper: 3*pi/5, velocity: 6, effort: 0.3}
  - name: dip
    type: revolute
    origin: {xyz: [0.025, 0, 0]}
    axis: [0, 0, 1]
    coupling: 2/3*pip
    link: {mass: 0.008, com: [0.01, 0, 0], inertia: {xx: 0.000000002, yy: 0.00000026667, zz: 0.00000026667}}
    friction: {viscous: 0.0001, coulomb: 0.0002}
tool: {xyz: [0.02, 0, 0]}
