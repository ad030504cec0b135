// Closed kinematic chains on an opened tree (dyngen/closed_chain.hpp; Siciliano et al.,
// *Robotics*, Sec. 7.3.3): a planar four-bar against its one-coordinate Lagrangian derived here
// from the planar link kinematics (not from the runtime's dynamics), a five-bar parallel robot
// with its type-2 singularity, a linear joint coupling against the reduced model, a welded
// spatial loop (kFrame) against finite differences, redundant constraints, and the located
// failures. The simulations check that the closure holds, that the energy is conserved to the
// order of RK4, and that the actuated inverse dynamics returns the torque the forward dynamics
// was driven with.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dyngen/closed_chain.hpp"
#include "dyngen/kinematics.hpp"
#include "dyngen/rnea.hpp"
#include "runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

constexpr double kGravity = 9.81;  // along -y: the plane of the mechanisms is vertical

// ---------------------------------------------------------------------------------------------
// Planar mechanisms in the xy plane, every joint a revolute joint about z

/// A link that turns about z at its pivot, its length along its own x axis.
struct PlanarLink {
  double length = 0.0;
  double mass = 0.0;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  ///< link frame
  double izz = 0.0;                               ///< about the COM
};

PlanarLink rod(double length, double mass, double com_offset_y = 0.0) {
  return {length, mass, Eigen::Vector2d(length / 2, com_offset_y), mass * length * length / 12};
}

/// A joint about z at (pivot_x, 0) of its parent's link frame, carrying `link`.
ChainJoint planar_joint(const std::string& name, int parent, double pivot_x,
                        const PlanarLink& link) {
  ChainJoint joint;
  joint.name = name;
  joint.parent = parent;
  joint.pre = translation(pivot_x, 0, 0);
  joint.axis = Eigen::Vector3d::UnitZ();
  joint.mass = link.mass;
  joint.com = Eigen::Vector3d(link.com.x(), link.com.y(), 0);
  // A thin plate in the xy plane: only izz enters a planar motion (every omega is along z).
  joint.inertia = Eigen::Vector3d(1e-5, link.izz, link.izz).asDiagonal();
  return joint;
}

Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
/// v turned by +90 degrees: d/dt (R(angle) v) = angle_dot perp(R(angle) v).
Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }
Eigen::Vector2d rotate(double angle, const Eigen::Vector2d& v) {
  return Eigen::Rotation2Dd(angle) * v;
}
double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

/// An intersection of the circles (c0, r0) and (c1, r1): the one to the left of c0 -> c1 for
/// branch = +1, to the right for -1.
Eigen::Vector2d circle_intersection(const Eigen::Vector2d& c0, double r0, const Eigen::Vector2d& c1,
                                    double r1, double branch) {
  const Eigen::Vector2d axis = c1 - c0;
  const double distance = axis.norm();
  const double along = (r0 * r0 - r1 * r1 + distance * distance) / (2 * distance);
  const double across = std::sqrt(std::max(0.0, r0 * r0 - along * along));  // 0 if tangent
  const Eigen::Vector2d u = axis / distance;
  return c0 + along * u + branch * across * perp(u);
}

double wrap(double angle) { return std::remainder(angle, 2 * kPi); }

// ---------------------------------------------------------------------------------------------
// The four-bar: crank (joint 0, on the base at O), coupler (joint 1, on the crank's end A),
// rocker (joint 2, on the base at D = (ground, 0)); opened at the coupler-rocker pin C.

struct FourBar {
  double ground = 0.3;
  // A Grashof crank-rocker (0.1 + 0.35 <= 0.3 + 0.3): the crank turns fully and the coupler
  // and rocker never align, so no passive singularity. The coupler's COM is off its line.
  PlanarLink crank = rod(0.1, 0.5);
  PlanarLink coupler = rod(0.35, 1.0, 0.03);
  PlanarLink rocker = rod(0.3, 0.8);
};

Chain four_bar_chain(const FourBar& g) {
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, -kGravity, 0);
  chain.joints = {planar_joint("crank", kBaseLink, 0, g.crank),
                  planar_joint("coupler", 0, g.crank.length, g.coupler),
                  planar_joint("rocker", kBaseLink, g.ground, g.rocker)};
  chain.frames = {Frame{"coupler_tip", 1, translation(g.coupler.length, 0, 0)},
                  Frame{"rocker_tip", 2, translation(g.rocker.length, 0, 0)}};
  return chain;
}

ClosedChain four_bar(const FourBar& g) {
  return ClosedChain(four_bar_chain(g), {LoopClosure{0, 1, LoopConstraint::kPlanarPoint}}, {}, {0});
}

/// The four-bar's one-coordinate Lagrangian model in the crank angle theta, from the planar
/// kinematics of its links (Sec. 7.3.3's approach for a closed chain: the generalised coordinate
/// of the mechanism, and the passive angles as functions of it).
struct FourBarLagrangian {
  FourBar g;
  double branch = 1.0;  ///< the assembly: C left (+1) or right (-1) of the line A -> D

  /// Absolute angles of the coupler (psi) and the rocker (theta3): C by circle intersection.
  void passive_angles(double theta, double& psi, double& theta3) const {
    const Eigen::Vector2d a = g.crank.length * unit(theta), d(g.ground, 0);
    const Eigen::Vector2d c = circle_intersection(a, g.coupler.length, d, g.rocker.length, branch);
    psi = angle_of(c - a);
    theta3 = angle_of(c - d);
  }
  /// The tree's joint values: crank, coupler relative to the crank, rocker.
  Eigen::VectorXd q(double theta) const {
    double psi, theta3;
    passive_angles(theta, psi, theta3);
    return Eigen::Vector3d(theta, wrap(psi - theta), theta3);
  }
  /// dpsi/dtheta and dtheta3/dtheta from the closure a e(theta) + b e(psi) = D + c e(theta3)
  /// differentiated, dotted with e(theta3) and with e(psi).
  void passive_rates(double theta, double& psi_rate, double& theta3_rate) const {
    double psi, theta3;
    passive_angles(theta, psi, theta3);
    psi_rate =
        -g.crank.length * std::sin(theta3 - theta) / (g.coupler.length * std::sin(theta3 - psi));
    theta3_rate =
        g.crank.length * std::sin(psi - theta) / (g.rocker.length * std::sin(psi - theta3));
  }
  /// dq/dtheta of the tree's joint values.
  Eigen::VectorXd dq_dtheta(double theta) const {
    double psi_rate, theta3_rate;
    passive_rates(theta, psi_rate, theta3_rate);
    return Eigen::Vector3d(1.0, psi_rate - 1.0, theta3_rate);
  }
  /// The COM velocities and angular velocities of the three links per unit crank speed.
  void unit_velocities(double theta, Eigen::Vector2d v[3], double w[3]) const {
    double psi, theta3, psi_rate, theta3_rate;
    passive_angles(theta, psi, theta3);
    passive_rates(theta, psi_rate, theta3_rate);
    v[0] = perp(rotate(theta, g.crank.com));
    v[1] = g.crank.length * perp(unit(theta)) + psi_rate * perp(rotate(psi, g.coupler.com));
    v[2] = theta3_rate * perp(rotate(theta3, g.rocker.com));
    w[0] = 1.0;
    w[1] = psi_rate;
    w[2] = theta3_rate;
  }
  /// m(theta): T = 1/2 m(theta) thetad^2.
  double inertia(double theta) const {
    Eigen::Vector2d v[3];
    double w[3];
    unit_velocities(theta, v, w);
    const PlanarLink* links[3] = {&g.crank, &g.coupler, &g.rocker};
    double m = 0;
    for (int i = 0; i < 3; ++i)
      m += links[i]->mass * v[i].squaredNorm() + links[i]->izz * w[i] * w[i];
    return m;
  }
  /// U'(theta) = sum_i m_i g dy_Ci/dtheta.
  double potential_gradient(double theta) const {
    Eigen::Vector2d v[3];
    double w[3];
    unit_velocities(theta, v, w);
    return kGravity *
           (g.crank.mass * v[0].y() + g.coupler.mass * v[1].y() + g.rocker.mass * v[2].y());
  }
  /// Lagrange: m thetadd + 1/2 m' thetad^2 + U' = tau, m' by central differences.
  double acceleration(double theta, double theta_dot, double tau) const {
    constexpr double kStep = 1e-5;
    const double m_prime = (inertia(theta + kStep) - inertia(theta - kStep)) / (2 * kStep);
    return (tau - 0.5 * m_prime * theta_dot * theta_dot - potential_gradient(theta)) /
           inertia(theta);
  }
};

// ---------------------------------------------------------------------------------------------
// The five-bar: left proximal (joint 0, actuated, on the base at O1 = 0), left distal (joint 1),
// right proximal (joint 2, actuated, on the base at O2 = (base, 0)), right distal (joint 3); the
// two distal tips meet at P.

struct FiveBar {
  double base = 0.25;
  PlanarLink left_proximal = rod(0.35, 0.6);
  PlanarLink left_distal = rod(0.3, 0.4, 0.02);
  PlanarLink right_proximal = rod(0.3, 0.5);
  PlanarLink right_distal = rod(0.25, 0.35);
};

ClosedChain five_bar(const FiveBar& g) {
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, -kGravity, 0);
  chain.joints = {planar_joint("left_proximal", kBaseLink, 0, g.left_proximal),
                  planar_joint("left_distal", 0, g.left_proximal.length, g.left_distal),
                  planar_joint("right_proximal", kBaseLink, g.base, g.right_proximal),
                  planar_joint("right_distal", 2, g.right_proximal.length, g.right_distal)};
  chain.frames = {Frame{"left_tip", 1, translation(g.left_distal.length, 0, 0)},
                  Frame{"right_tip", 3, translation(g.right_distal.length, 0, 0)}};
  return ClosedChain(chain, {LoopClosure{0, 1, LoopConstraint::kPlanarPoint}}, {}, {0, 2});
}

/// The closed configuration with the left proximal angle theta1 and the elbows B1, B2 at the
/// given distance, P left of B1 -> B2. At distance l2 + l4 the two distal links are aligned (P
/// between the elbows): the five-bar's type-2 singularity.
Eigen::VectorXd five_bar_configuration(const FiveBar& g, double theta1, double elbow_distance) {
  const Eigen::Vector2d b1 = g.left_proximal.length * unit(theta1), o2(g.base, 0);
  const Eigen::Vector2d b2 =
      circle_intersection(o2, g.right_proximal.length, b1, elbow_distance, 1.0);
  const Eigen::Vector2d p =
      circle_intersection(b1, g.left_distal.length, b2, g.right_distal.length, 1.0);
  const double theta2 = angle_of(b2 - o2);
  Eigen::VectorXd q(4);
  q << theta1, wrap(angle_of(p - b1) - theta1), theta2, wrap(angle_of(p - b2) - theta2);
  return q;
}

// ---------------------------------------------------------------------------------------------
// Simulation checks shared by the four-bar and the five-bar

double total_energy(const ClosedChain& mechanism, const ClosedChainSample& s) {
  return kinetic_energy(mechanism.chain(), s.q, s.qd) + potential_energy(mechanism.chain(), s.q);
}

/// max_k |phi(q_k)|_inf over the trajectory.
double max_drift(const ClosedChain& mechanism, const std::vector<ClosedChainSample>& samples) {
  double drift = 0;
  for (const ClosedChainSample& s : samples)
    drift = std::max(drift, mechanism.residual(s.q).lpNorm<Eigen::Infinity>());
  return drift;
}

/// max_k |E_k - E_0| over the trajectory.
double max_energy_error(const ClosedChain& mechanism,
                        const std::vector<ClosedChainSample>& samples) {
  const double e0 = total_energy(mechanism, samples.front());
  double error = 0;
  for (const ClosedChainSample& s : samples)
    error = std::max(error, std::abs(total_energy(mechanism, s) - e0));
  return error;
}

ClosedChainTorque no_torque(const ClosedChain& mechanism) {
  const int n = mechanism.dof();
  return [n](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    return Eigen::VectorXd::Zero(n).eval();
  };
}

/// The largest joint speed along the trajectory (rad/s) and the largest kinetic energy (J).
void motion_scales(const ClosedChain& mechanism, const std::vector<ClosedChainSample>& samples,
                   double& speed, double& kinetic) {
  speed = kinetic = 0;
  for (const ClosedChainSample& s : samples) {
    speed = std::max(speed, s.qd.lpNorm<Eigen::Infinity>());
    kinetic = std::max(kinetic, kinetic_energy(mechanism.chain(), s.q, s.qd));
  }
}

/// Free motion (no torque, no friction) for 5 s at h = 1e-3 and 2e-3: the closure holds, and
/// the energy error is that of a fourth-order method.
void check_free_motion(const ClosedChain& mechanism, const Eigen::VectorXd& q0,
                       const Eigen::VectorXd& qd0) {
  const auto torque = no_torque(mechanism);
  const auto fine = simulate_closed(mechanism, q0, qd0, 0.0, 5.0, 1e-3, torque);
  const auto coarse = simulate_closed(mechanism, q0, qd0, 0.0, 5.0, 2e-3, torque);
  // Baumgarte holds the drift at the size of RK4's local error (without it, ~1e-6 here).
  EXPECT_LT(max_drift(mechanism, fine), 1e-8);
  double speed, kinetic;
  motion_scales(mechanism, fine, speed, kinetic);
  // RK4's global error with the fastest joint at `speed`: of order (speed h)^4 of the energy
  // that moves back and forth (a missing term in h or in Jdot_c qd would show at the scale of
  // the energy itself, not at 1e-7 of it).
  const double e_fine = max_energy_error(mechanism, fine);
  EXPECT_LT(e_fine, std::pow(speed * 1e-3, 4) * kinetic) << speed << " rad/s, " << kinetic << " J";
  // Halving the step divides the error by 2^4 = 16 (measured 14-16 on both mechanisms; at
  // coarser steps the ratio is not yet asymptotic).
  const double ratio = max_energy_error(mechanism, coarse) / e_fine;
  EXPECT_GT(ratio, 12.0);
  EXPECT_LT(ratio, 20.0);
}

/// A driven motion: at samples along it, the actuated inverse dynamics of the forward
/// dynamics' qdd returns the actuator torques (and the constraint forces) it was driven with.
void check_inverse_dynamics(const ClosedChain& mechanism, const Eigen::VectorXd& q0,
                            const Eigen::VectorXd& qd0,
                            const std::function<Eigen::VectorXd(double)>& tau_actuated) {
  const ClosedChainTorque torque = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    return mechanism.actuation(tau_actuated(t));
  };
  const auto samples = simulate_closed(mechanism, q0, qd0, 0.0, 1.0, 2e-3, torque);
  for (size_t k = 0; k < samples.size(); k += 50) {
    const ClosedChainSample& s = samples[k];
    const ConstrainedDynamics fd =
        constrained_forward_dynamics(mechanism, s.q, s.qd, torque(s.t, s.q, s.qd));
    const ActuatedInverseDynamics id = actuated_inverse_dynamics(mechanism, s.q, s.qd, fd.qdd);
    EXPECT_EQ(id.rank, mechanism.dof());
    EXPECT_LT((id.tau - tau_actuated(s.t)).lpNorm<Eigen::Infinity>(), 1e-9) << "t = " << s.t;
    EXPECT_LT((id.lambda - fd.lambda).lpNorm<Eigen::Infinity>(), 1e-9) << "t = " << s.t;
    EXPECT_LT(id.residual, 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// The four-bar

TEST(RuntimeClosedChain, FourBarMatchesItsOneCoordinateLagrangian) {
  const FourBar g;
  const ClosedChain mechanism = four_bar(g);
  for (const double branch : {1.0, -1.0}) {
    const FourBarLagrangian lagrangian{g, branch};
    for (const double theta : {-2.5, -0.7, 0.0, 0.4, 1.3, 2.9}) {
      const Eigen::VectorXd q = lagrangian.q(theta);
      ASSERT_LT(mechanism.residual(q).norm(), 1e-14);
      for (const double theta_dot : {0.0, 3.0, -7.0}) {
        const Eigen::VectorXd qd = lagrangian.dq_dtheta(theta) * theta_dot;
        EXPECT_LT((mechanism.constraint_jacobian(q) * qd).norm(), 1e-13);
        // The runtime's passive velocities are the analytic closure derivative's.
        EXPECT_TRUE(
            near_relative(complete_velocity(mechanism, q, Eigen::VectorXd::Constant(1, theta_dot)),
                          qd, 1e-12, 1.0));
        const double tau = 0.8 * std::sin(3 * theta);
        const ConstrainedDynamics fd =
            constrained_forward_dynamics(mechanism, q, qd, Eigen::Vector3d(tau, 0, 0));
        EXPECT_TRUE(near_relative(fd.qdd[0], lagrangian.acceleration(theta, theta_dot, tau), 1e-7))
            << "theta " << theta << ", thetad " << theta_dot << ", branch " << branch;
      }
    }
  }
}

TEST(RuntimeClosedChain, FourBarKeepsItsClosureAndEnergy) {
  const FourBar g;
  const ClosedChain mechanism = four_bar(g);
  const Eigen::VectorXd q0 = close_loops(mechanism, Eigen::Vector3d(0.3, 1.2, 1.9));
  const Eigen::VectorXd qd0 = complete_velocity(mechanism, q0, Eigen::VectorXd::Constant(1, 6.0));
  check_free_motion(mechanism, q0, qd0);
}

TEST(RuntimeClosedChain, FourBarReclosureAndProjectionHoldTheClosureAtTheTolerance) {
  const ClosedChain mechanism = four_bar(FourBar{});
  const Eigen::VectorXd q0 = close_loops(mechanism, Eigen::Vector3d(0.3, 1.2, 1.9));
  const Eigen::VectorXd qd0 = complete_velocity(mechanism, q0, Eigen::VectorXd::Constant(1, 6.0));
  ClosedSimulationOptions options;
  options.dynamics.alpha = options.dynamics.beta = 0;  // the corrections alone
  options.reclose_positions = options.project_velocities = true;
  const auto samples =
      simulate_closed(mechanism, q0, qd0, 0.0, 1.0, 1e-3, no_torque(mechanism), options);
  EXPECT_LE(max_drift(mechanism, samples), options.closure.tolerance);
  for (const ClosedChainSample& s : samples)
    EXPECT_LT((mechanism.constraint_jacobian(s.q) * s.qd).norm(), 1e-12);
  double speed, kinetic;
  motion_scales(mechanism, samples, speed, kinetic);
  EXPECT_LT(max_energy_error(mechanism, samples), std::pow(speed * 1e-3, 4) * kinetic);
}

TEST(RuntimeClosedChain, FourBarCrankInverseDynamicsIsTheDrivingTorque) {
  const FourBar g;
  const ClosedChain mechanism = four_bar(g);
  const Eigen::VectorXd q0 = close_loops(mechanism, Eigen::Vector3d(-1.0, 1.5, 1.4));
  const Eigen::VectorXd qd0 = complete_velocity(mechanism, q0, Eigen::VectorXd::Constant(1, 2.0));
  check_inverse_dynamics(mechanism, q0, qd0, [](double t) {
    return Eigen::VectorXd::Constant(1, 0.4 * std::sin(3 * t) + 0.1);
  });
}

// ---------------------------------------------------------------------------------------------
// The five-bar

/// An elbow-down assembly of the five-bar, P below the base.
Eigen::VectorXd five_bar_start(const ClosedChain& mechanism) {
  return close_loops(mechanism, Eigen::Vector4d(-2.0, 1.0, -1.6, -0.6));
}

TEST(RuntimeClosedChain, FiveBarKeepsItsClosureAndEnergy) {
  const ClosedChain mechanism = five_bar(FiveBar{});
  const Eigen::VectorXd q0 = five_bar_start(mechanism);
  const Eigen::VectorXd qd0 = complete_velocity(mechanism, q0, Eigen::Vector2d(3.0, -2.0));
  check_free_motion(mechanism, q0, qd0);
}

TEST(RuntimeClosedChain, FiveBarActuatedInverseDynamicsIsTheDrivingTorque) {
  const ClosedChain mechanism = five_bar(FiveBar{});
  const Eigen::VectorXd q0 = five_bar_start(mechanism);
  const Eigen::VectorXd qd0 = complete_velocity(mechanism, q0, Eigen::Vector2d(-1.0, 0.5));
  check_inverse_dynamics(mechanism, q0, qd0, [](double t) {
    return Eigen::Vector2d(0.5 * std::sin(2 * t), -0.3 + 0.2 * std::cos(5 * t)).eval();
  });
}

TEST(RuntimeClosedChain, FiveBarWithAlignedDistalLinksIsPassiveSingular) {
  const FiveBar g;
  const ClosedChain mechanism = five_bar(g);
  const double aligned = g.left_distal.length + g.right_distal.length;
  const Eigen::VectorXd singular = five_bar_configuration(g, 2.0, aligned);
  ASSERT_LT(mechanism.residual(singular).norm(), 1e-14);
  const ClosedChainSingularityAnalysis s = analyze_closed_chain_singularity(mechanism, singular);
  EXPECT_EQ(s.kind, ClosedChainSingularity::kPassiveSingular);
  EXPECT_LT(s.sigma_passive, 1e-14);
  EXPECT_LT(s.sigma_actuation, 1e-14);  // the actuators cannot resist a load along the links
  EXPECT_GT(s.sigma_constraint, 0.1);   // but the constraints are independent
  EXPECT_THROW(complete_velocity(mechanism, singular, Eigen::Vector2d(1, 0)), std::domain_error);

  const ClosedChainSingularityAnalysis r =
      analyze_closed_chain_singularity(mechanism, five_bar_start(mechanism));
  EXPECT_EQ(r.kind, ClosedChainSingularity::kRegular);
  EXPECT_GT(r.sigma_passive, 0.05);
  EXPECT_GT(r.sigma_actuation, 0.05);
  // 1 um short of aligned: regular, with sigma_passive of the order of the angle between the
  // distal links, which grows as the square root of the distance (measured 7.4e-4).
  const Eigen::VectorXd near = five_bar_configuration(g, 2.0, aligned - 1e-6);
  ASSERT_LT(mechanism.residual(near).norm(), 1e-14);
  const ClosedChainSingularityAnalysis n = analyze_closed_chain_singularity(mechanism, near);
  EXPECT_EQ(n.kind, ClosedChainSingularity::kRegular);
  EXPECT_GT(n.sigma_passive, 3e-4);
  EXPECT_LT(n.sigma_passive, 3e-3);
}

// ---------------------------------------------------------------------------------------------
// A linear coupling: q1 = -q0 + 0.3 on a 3-joint chain, against the reduced model in (q0, q2)

TEST(RuntimeClosedChain, JointCouplingMatchesTheReducedModel) {
  Random rng(2024);
  for (int trial = 0; trial < 5; ++trial) {
    Chain chain = random_chain(rng, "RRR");
    const ClosedChain mechanism(chain, {}, {JointCoupling{1, {{0, -1.0}}, 0.3}}, {0, 2});
    Eigen::MatrixXd A(3, 2);  // dq/dq_a, q_a = (q0, q2)
    A << 1, 0, -1, 0, 0, 1;
    const Eigen::Vector3d b(0, 0.3, 0);
    const Eigen::VectorXd q_a = rng.vector(2, kPi), qd_a = rng.vector(2, 2.0);
    const Eigen::VectorXd q = A * q_a + b, qd = A * qd_a;
    ASSERT_LT(mechanism.residual(q).norm(), 1e-15);
    const Eigen::Vector3d tau(rng.uniform(-5, 5), 0, rng.uniform(-5, 5));  // none on joint 1

    // Reduced model: B_a qdd_a + h_a = A^T tau, B_a = A^T B A, h_a = A^T h.
    const Eigen::MatrixXd B_a = A.transpose() * mass_matrix(chain, q) * A;
    const Eigen::VectorXd h = inverse_dynamics(chain, q, qd, Eigen::VectorXd::Zero(3));
    const Eigen::VectorXd qdd_a = B_a.llt().solve(A.transpose() * (tau - h));

    const ConstrainedDynamics fd = constrained_forward_dynamics(mechanism, q, qd, tau);
    EXPECT_TRUE(near_relative(fd.qdd, (A * qdd_a).eval(), 1e-9));
    // The coupling's force is what joint 1 needs for its share of the motion.
    const Eigen::VectorXd tau_tree = inverse_dynamics(chain, q, qd, fd.qdd);
    EXPECT_NEAR(fd.lambda[0], tau_tree[1], 1e-9 * std::max(1.0, tau_tree.norm()));
    const ActuatedInverseDynamics id = actuated_inverse_dynamics(mechanism, q, qd, fd.qdd);
    EXPECT_TRUE(near_relative(id.tau, Eigen::Vector2d(tau[0], tau[2]), 1e-9, 1.0));
  }
}

// ---------------------------------------------------------------------------------------------
// A welded spatial loop (kFrame): two 4-joint branches whose tips coincide as frames

struct WeldedLoop {
  Chain chain;
  Eigen::VectorXd q0;
};

/// Random branches 0-3 and 4-7 on the base; frame 1 on the last link of the second branch is
/// placed where frame 0 (the first branch's last link frame) is at q0.
WeldedLoop welded_loop(Random& rng) {
  WeldedLoop w;
  w.chain = random_chain(rng, "RRRRRRRR");
  w.chain.joints[4].parent = kBaseLink;
  w.q0 = random_q(w.chain, rng);
  w.chain.frames = {Frame{"tip_a", 3, Eigen::Isometry3d::Identity()},
                    Frame{"tip_b", 7, Eigen::Isometry3d::Identity()}};
  w.chain.frames[1].placement =
      frame_pose(w.chain, w.q0, 1).inverse() * frame_pose(w.chain, w.q0, 0);
  return w;
}

ClosedChain welded(const Chain& chain) {
  return ClosedChain(chain, {LoopClosure{0, 1, LoopConstraint::kFrame}}, {}, {0, 4});
}

TEST(RuntimeClosedChain, FrameLoopResidualJacobianAndJdotAgreeWithFiniteDifferences) {
  Random rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const WeldedLoop w = welded_loop(rng);
    const ClosedChain mechanism = welded(w.chain);
    ASSERT_LT(mechanism.residual(w.q0).norm(), 1e-13);
    const int n = mechanism.dof();
    const double h = 1e-5;
    Eigen::MatrixXd numeric(6, n);
    for (int i = 0; i < n; ++i) {
      const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(n, i);
      numeric.col(i) = (mechanism.residual(w.q0 + e) - mechanism.residual(w.q0 - e)) / (2 * h);
    }
    const Eigen::MatrixXd J = mechanism.constraint_jacobian(w.q0);
    EXPECT_TRUE(near_relative(J, numeric, 1e-8));
    // Jdot qd = d/dt (J(q + t qd) qd) at t = 0, anywhere (the velocity-level constraint).
    const Eigen::VectorXd q = random_q(w.chain, rng), qd = rng.vector(n, 2.0);
    const Eigen::VectorXd jdot_numeric = (mechanism.constraint_jacobian(q + h * qd) * qd -
                                          mechanism.constraint_jacobian(q - h * qd) * qd) /
                                         (2 * h);
    EXPECT_TRUE(near_relative(mechanism.constraint_jacobian_dot_qd(q, qd), jdot_numeric, 1e-7));
  }
}

TEST(RuntimeClosedChain, FrameLoopOrientationResidualVanishesOnlyAtCoincidence) {
  Random rng(8);
  WeldedLoop w = welded_loop(rng);
  const Eigen::Vector3d axis = rng.unit_vector();
  const Eigen::Isometry3d placement = w.chain.frames[1].placement;
  for (const double angle : {1e-3, 0.5, kPi}) {
    // Turn frame b about an axis of its own: R_a R_b^T is a turn by -angle.
    w.chain.frames[1].placement = placement * Eigen::AngleAxisd(angle, axis);
    const Eigen::VectorXd phi = welded(w.chain).residual(w.q0);
    EXPECT_LT(phi.head<3>().norm(), 1e-13);
    EXPECT_NEAR(phi.tail<3>().norm(), 2 * std::sin(angle / 2), 1e-12) << angle;
  }
}

TEST(RuntimeClosedChain, FrameLoopClosesAndProjectsAndSplitsTheTorques) {
  Random rng(9);
  const WeldedLoop w = welded_loop(rng);
  const ClosedChain mechanism = welded(w.chain);
  const int n = mechanism.dof();
  // Closure from a perturbed guess keeps the actuated joints and closes to the tolerance.
  const Eigen::VectorXd guess = w.q0 + 0.05 * rng.vector(n, 1.0);
  const Eigen::VectorXd q = close_loops(mechanism, guess);
  EXPECT_LT(mechanism.residual(q).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(q[0], guess[0]);
  EXPECT_EQ(q[4], guess[4]);
  const Eigen::MatrixXd J = mechanism.constraint_jacobian(q);

  const Eigen::VectorXd qd = complete_velocity(mechanism, q, Eigen::Vector2d(0.7, -1.1));
  EXPECT_LT((J * qd).norm(), 1e-12);
  const Eigen::VectorXd qdd = complete_acceleration(mechanism, q, qd, Eigen::Vector2d(2.0, 0.3));
  EXPECT_LT((J * qdd + mechanism.constraint_jacobian_dot_qd(q, qd)).norm(), 1e-10);

  // Projection: the result is tangent, a tangent velocity is left alone, and the correction is
  // W^-1 J^T mu (the W-smallest one).
  const Eigen::MatrixXd B = mass_matrix(w.chain, q);
  const Eigen::VectorXd arbitrary = rng.vector(n, 1.0);
  for (const bool weighted : {false, true}) {
    const Eigen::MatrixXd W = weighted ? B : Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd projected = project_velocity(mechanism, q, arbitrary, W);
    EXPECT_LT((J * projected).norm(), 1e-12);
    EXPECT_TRUE(near_relative(project_velocity(mechanism, q, qd, W), qd, 1e-12));
    const Eigen::VectorXd multipliers =
        (J * J.transpose()).ldlt().solve(J * W * (arbitrary - projected));
    EXPECT_TRUE(near_relative((W * (arbitrary - projected)).eval(),
                              (J.transpose() * multipliers).eval(), 1e-9));
  }

  // Forward then inverse dynamics with the Baumgarte terms inactive on the manifold.
  const Eigen::VectorXd tau = mechanism.actuation(Eigen::Vector2d(3.0, -2.0));
  const ConstrainedDynamics fd = constrained_forward_dynamics(mechanism, q, qd, tau);
  EXPECT_LT((J * fd.qdd + mechanism.constraint_jacobian_dot_qd(q, qd)).norm(), 1e-9);
  const ActuatedInverseDynamics id = actuated_inverse_dynamics(mechanism, q, qd, fd.qdd);
  EXPECT_TRUE(near_relative(id.tau, Eigen::Vector2d(3.0, -2.0), 1e-9));
  EXPECT_TRUE(near_relative(id.lambda, fd.lambda, 1e-9));
}

// ---------------------------------------------------------------------------------------------
// Redundant constraints: the planar four-bar closed with kPoint (its z row is identically zero)

TEST(RuntimeClosedChain, RedundantConstraintsNeedAReferenceAndGiveTheSameMotion) {
  const FourBar g;
  const Chain chain = four_bar_chain(g);
  const std::vector<LoopClosure> spatial = {LoopClosure{0, 1, LoopConstraint::kPoint}};
  // By the count, 3 joints - 3 rows leave nothing to actuate.
  EXPECT_THROW(ClosedChain(chain, spatial, {}, {0}), std::invalid_argument);
  const Eigen::VectorXd q = FourBarLagrangian{g}.q(0.7);
  const ClosedChain redundant(chain, spatial, {}, {0}, q);
  const ClosedChain planar = four_bar(g);
  EXPECT_EQ(analyze_closed_chain_singularity(redundant, q).kind,
            ClosedChainSingularity::kConstraintSingular);
  const Eigen::VectorXd qd = FourBarLagrangian{g}.dq_dtheta(0.7) * 2.5;
  const Eigen::Vector3d tau(0.3, 0, 0);
  const ConstrainedDynamics a = constrained_forward_dynamics(redundant, q, qd, tau);
  const ConstrainedDynamics b = constrained_forward_dynamics(planar, q, qd, tau);
  EXPECT_TRUE(near_relative(a.qdd, b.qdd, 1e-9));
  EXPECT_TRUE(near_relative(actuated_inverse_dynamics(redundant, q, qd, a.qdd).tau,
                            Eigen::VectorXd::Constant(1, 0.3), 1e-9));
  EXPECT_NO_THROW(close_loops(redundant, q + Eigen::Vector3d(0, 0.01, -0.02)));
}

// ---------------------------------------------------------------------------------------------
// Located failures

TEST(RuntimeClosedChain, LinksTooShortToCloseNameTheOpenLoop) {
  FourBar g;
  g.ground = 1.0;  // 0.1 + 0.35 + 0.3 < 1: the chain cannot reach across the ground link
  const ClosedChain mechanism = four_bar(g);
  try {
    close_loops(mechanism, Eigen::Vector3d(0.0, 0.0, 3.0));
    FAIL() << "closed an impossible loop";
  } catch (const LoopClosureError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("loop 0 (frames 'coupler_tip' and 'rocker_tip')"), std::string::npos)
        << message;
    EXPECT_NE(message.find("cannot close"), std::string::npos) << message;
    EXPECT_EQ(e.open_constraints(), std::vector<int>{0});
    // The best the chain can do: stretched towards D, 1 - 0.75 short.
    EXPECT_NEAR(e.residual_norm(), 0.25, 1e-6);
  }
}

TEST(RuntimeClosedChain, RejectsMalformedMechanisms) {
  const FourBar g;
  Chain chain = four_bar_chain(g);
  const auto expect_invalid = [](const auto& make, const std::string& fragment) {
    try {
      make();
      ADD_FAILURE() << "accepted; expected a message with '" << fragment << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const LoopClosure pin{0, 1, LoopConstraint::kPlanarPoint};
  // A loop between two frames on the coupler: the same joints move both.
  chain.frames.push_back(Frame{"coupler_middle", 1, translation(0.1, 0, 0)});
  expect_invalid(
      [&] {
        ClosedChain(chain, {LoopClosure{0, 2, LoopConstraint::kPoint}}, {}, {0});
      },
      "closes nothing");
  expect_invalid(
      [&] {
        ClosedChain(chain, {LoopClosure{0, 7, LoopConstraint::kPoint}}, {}, {0});
      },
      "frame index 7");
  expect_invalid(
      [&] {
        ClosedChain(chain, {LoopClosure{0, 1, LoopConstraint::kPlanarPoint, 3}}, {}, {0});
      },
      "normal_axis");
  // 6 rows on 3 joints.
  expect_invalid(
      [&] {
        ClosedChain(chain, {LoopClosure{0, 1, LoopConstraint::kFrame}}, {}, {});
      },
      "6 constraint rows for 3 joints");
  expect_invalid([&] { ClosedChain(chain, {pin}, {}, {0, 0}); }, "listed twice");
  expect_invalid([&] { ClosedChain(chain, {pin}, {}, {3}); }, "actuated joint 3");
  expect_invalid([&] { ClosedChain(chain, {pin}, {}, {0, 2}); }, "over-actuated");
  expect_invalid([&] { ClosedChain(chain, {pin}, {}, {}); }, "under-actuated");
  expect_invalid(
      [&] {
        ClosedChain(chain, {pin}, {JointCoupling{2, {{2, 1.0}}, 0.0}}, {});
      },
      "coupled joint itself");
}

}  // namespace
}  // namespace dyngen::test
