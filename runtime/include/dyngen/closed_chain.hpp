// Closed kinematic chains on the runtime's numeric Chain (Eigen only, no GiNaC): a four-bar, a
// parallelogram arm, a five-bar parallel robot, a coupled (mimic) joint.
//
// Formulation (Siciliano et al., *Robotics*, Sec. 7.3.3, the parallelogram arm: the closed chain
// is studied on the open chain obtained by cutting the loop, with the closure written as
// constraints on its joint variables). A closed mechanism is a Chain tree, the loops cut open at
// one joint each, with n joint variables q, plus m constraint equations phi(q) = 0:
//  * LoopClosure: two frames of Chain::frames, one on each side of the cut, must coincide (in a
//    plane, in space, or as frames);
//  * JointCoupling: a linear relation between joint variables, the form an explicit coupling
//    (the parallelogram's theta_2' = theta_1'' - theta_1' of Sec. 7.3.3, a URDF mimic joint)
//    takes as a constraint on the opened tree.
// Differentiated, phi = 0 gives J_c(q) qd = 0 and J_c qdd + Jdot_c qd = 0, J_c = dphi/dq (m x n).
// The joints split into the actuated ones (the motors, S_a selects them) and the passive ones;
// J_a and J_p are the columns of J_c of each.
//
// Dynamics: the tree's joint-space model (rnea.hpp) plus the constraint forces,
//   B(q) qdd + h(q, qd) = tau + J_c^T lambda,   h = C qd + F_v qd + f_s(qd) + g,
// with lambda the constraint forces (see constrained_forward_dynamics for the sign). The
// forward dynamics solves it together with the closure at acceleration level (a KKT system);
// the inverse dynamics of the actuated joints splits the tree's torques into motor torques and
// constraint forces. All vectors are in world axes, as everywhere in the runtime.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dyngen/chain.hpp"

namespace dyngen {

/// What a LoopClosure makes coincide. The residual is always "frame_a minus frame_b".
enum class LoopConstraint {
  /// The two frame origins coincide in the world plane orthogonal to world axis `normal_axis`:
  /// 2 rows, the world components of p_a - p_b other than normal_axis (a planar mechanism's
  /// revolute pin; the components along the normal are left free, as a planar model does).
  kPlanarPoint,
  /// The two origins coincide in space: 3 rows, p_a - p_b (a spherical joint).
  kPoint,
  /// The two frames coincide: 6 rows, p_a - p_b then the orientation residual
  /// 2 sgn(eta) epsilon, (eta, epsilon) the unit quaternion of R_a R_b^T (Sec. 2.7): zero exactly
  /// when R_a = R_b (eta = +-1; a half-turn gives |residual| = 2), and its time derivative at
  /// coincidence is omega_a - omega_b, the relative angular velocity, so that its Jacobian there
  /// is the angular rows of J_a - J_b (a welded cut).
  kFrame,
};

/// Closure of a loop between chain.frames[frame_a] and chain.frames[frame_b] (indices into
/// Chain::frames), carried by the two sides of the cut.
struct LoopClosure {
  int frame_a = 0;
  int frame_b = 0;
  LoopConstraint kind = LoopConstraint::kPoint;
  int normal_axis = 2;  ///< kPlanarPoint only: the world axis (0, 1, 2) normal to the plane
};

/// A linear joint coupling q_joint = sum_k c_k q_{j_k} + offset (terms: (j_k, c_k)), one row
/// phi = q_joint - sum_k c_k q_{j_k} - offset; its Jacobian row is constant and Jdot qd = 0.
struct JointCoupling {
  int joint = 0;
  std::vector<std::pair<int, double>> terms;
  double offset = 0.0;
};

/// A closure that close_loops() could not reach: the message names the constraints still open
/// and the residual norm reached (e.g. links too short for the fixed joints' positions).
class LoopClosureError : public std::runtime_error {
 public:
  LoopClosureError(const std::string& message, std::vector<int> open_constraints,
                   double residual_norm);
  /// Indices of the open constraints: loops 0..L-1, then couplings L..L+C-1.
  const std::vector<int>& open_constraints() const noexcept { return open_; }
  /// The Euclidean norm of the residual phi at the last iterate.
  double residual_norm() const noexcept { return residual_norm_; }

 private:
  std::vector<int> open_;
  double residual_norm_;
};

/// The opened tree, its closure constraints and its actuated joints (see the top of the file).
class ClosedChain {
 public:
  /// Throws std::invalid_argument (the message says what is wrong) if the joints are not in
  /// topological order, a loop's frame index is not one of chain.frames or its normal_axis is not
  /// 0, 1 or 2, a loop closes nothing (the same joints move its two frames), a coupling names a
  /// joint out of range or its own joint, there are more constraint rows than joints, an actuated
  /// joint is out of range or repeated, or the actuation does not match the mobility. Mobility:
  /// n - rank(J_c(reference)) when a reference configuration is given (rank with
  /// kRankTolerance), else the count n - m, which is the mobility when the constraints are
  /// independent; give a reference for a mechanism with redundant constraints (a planar loop
  /// closed with kPoint).
  ClosedChain(Chain chain, std::vector<LoopClosure> loops, std::vector<JointCoupling> couplings,
              std::vector<int> actuated,
              const std::optional<Eigen::VectorXd>& reference = std::nullopt);

  /// Relative tolerance of every rank decision: sigma_i <= kRankTolerance * sigma_max.
  static constexpr double kRankTolerance = 1e-10;

  const Chain& chain() const { return chain_; }
  const std::vector<LoopClosure>& loops() const { return loops_; }
  const std::vector<JointCoupling>& couplings() const { return couplings_; }
  /// The actuated joints (ascending) and the others (ascending).
  const std::vector<int>& actuated() const { return actuated_; }
  const std::vector<int>& passive() const { return passive_; }
  int dof() const { return chain_.dof(); }
  /// m, the number of constraint rows.
  int rows() const { return rows_; }
  /// "loop k (frames 'a' and 'b')" or "coupling k (joint 'j')"; k counts loops then couplings.
  std::string describe_constraint(int k) const;

  /// phi(q) (m): the loops' rows in order, then one row per coupling.
  Eigen::VectorXd residual(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// J_c(q) (m x n): rows of J_a - J_b, the world-aligned frame Jacobians (kinematics.hpp), and the
  /// couplings' constant rows.
  Eigen::MatrixXd constraint_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Jdot_c qd (m), from frame_jacobian_dot_qd(); zero on the couplings' rows.
  Eigen::VectorXd constraint_jacobian_dot_qd(const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& qd) const;
  /// S_a tau_a: the tree's generalised forces (n) of the actuator torques tau_a (one per actuated
  /// joint, in actuated() order), zero on the passive joints.
  Eigen::VectorXd actuation(const Eigen::Ref<const Eigen::VectorXd>& tau_actuated) const;

 private:
  int constraint_offset(int k) const { return offsets_[static_cast<size_t>(k)]; }
  void add_loop_rows(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::MatrixXd& J) const;

  Chain chain_;
  std::vector<LoopClosure> loops_;
  std::vector<JointCoupling> couplings_;
  std::vector<int> actuated_;
  std::vector<int> passive_;
  std::vector<int> offsets_;  ///< first row of each constraint, loops then couplings
  int rows_ = 0;
};

// ---- Position closure ---------------------------------------------------------------------

struct LoopClosureOptions {
  double tolerance = 1e-12;       ///< converged when max |phi_i| <= tolerance
  int max_iterations = 100;       ///< Levenberg-Marquardt iterations
  double initial_damping = 1e-6;  ///< mu of the first step (relative to max diag J^T J)
};

/// q with the loops closed: Levenberg-Marquardt (damped Gauss-Newton) on the joints not in
/// `fixed`, the others kept at q_guess. Throws LoopClosureError when max |phi_i| stays above the
/// tolerance (no convergence within max_iterations, or a stationary point of |phi|^2 that is not
/// a closure), std::invalid_argument for a fixed joint out of range or q_guess of the wrong size.
Eigen::VectorXd close_loops(const ClosedChain& mechanism,
                            const Eigen::Ref<const Eigen::VectorXd>& q_guess,
                            const std::vector<int>& fixed, const LoopClosureOptions& options = {});
/// close_loops with the actuated joints fixed: the passive joints for the actuated positions.
Eigen::VectorXd close_loops(const ClosedChain& mechanism,
                            const Eigen::Ref<const Eigen::VectorXd>& q_guess,
                            const LoopClosureOptions& options = {});

// ---- Velocities and accelerations ------------------------------------------------------------

/// The joint velocities (n) of the actuated velocities qd_a (in actuated() order): the passive
/// ones from J_p qd_p = -J_a qd_a (least squares when m > p, exact when consistent). Throws
/// std::domain_error if J_p has rank < p (a passive singularity: the actuated joints do not
/// determine the passive ones), std::invalid_argument for wrong sizes.
Eigen::VectorXd complete_velocity(const ClosedChain& mechanism,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd_actuated);

/// The joint accelerations (n) of the actuated accelerations qdd_a at (q, qd):
/// J_p qdd_p = -J_a qdd_a - Jdot_c qd. Throws as complete_velocity().
Eigen::VectorXd complete_acceleration(const ClosedChain& mechanism,
                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                                      const Eigen::Ref<const Eigen::VectorXd>& qdd_actuated);

/// qd projected on the tangent of the constraint manifold, N(J_c): the smallest correction in
/// the W-norm, qd - W^-1 J_c^T (J_c W^-1 J_c^T)^+ J_c qd, with W = I (the Euclidean minimum-norm
/// correction) or the given symmetric positive definite W (n x n; W = B(q) removes the velocity
/// the constraints would stop by an impulse). Redundant constraints are handled by the
/// pseudo-inverse. Throws std::invalid_argument for wrong sizes or a W that is not positive
/// definite.
Eigen::VectorXd project_velocity(const ClosedChain& mechanism,
                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd);
Eigen::VectorXd project_velocity(const ClosedChain& mechanism,
                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::MatrixXd>& weight);

// ---- Dynamics -------------------------------------------------------------------------------

/// Baumgarte stabilisation of the acceleration-level closure: the constraint error obeys
/// phidd + 2 alpha phid + beta^2 phi = 0 instead of phidd = 0, whose drift grows with time. The
/// defaults alpha = beta (critical damping) = 10 1/s pull a drifted closure back with a time
/// constant of 0.1 s, fast against a mechanism's motion and slow against the integrator's step
/// (RK4 is stable for alpha h < ~2.8). On the manifold (phi = 0, J_c qd = 0) they change nothing.
/// alpha = beta = 0 is the unstabilised index-1 formulation.
struct ConstrainedDynamicsOptions {
  double alpha = 10.0;  ///< 1/s, damping of the velocity error J_c qd
  double beta = 10.0;   ///< 1/s, stiffness (as beta^2) of the position error phi
};

/// Joint accelerations and constraint forces.
struct ConstrainedDynamics {
  Eigen::VectorXd qdd;     ///< n
  Eigen::VectorXd lambda;  ///< m, see constrained_forward_dynamics()
};

/// Forward dynamics of the closed mechanism for the tree's generalised forces tau (n: motor
/// torques on the actuated joints, ClosedChain::actuation(), and anything else, e.g. springs, on
/// the passive ones), at (q, qd):
///   B qdd + h = tau + J_c^T lambda,  J_c qdd = -Jdot_c qd - 2 alpha J_c qd - beta^2 phi
/// with h = C qd + F_v qd + f_s(qd) + g (rnea.hpp, friction included). lambda is the force the
/// constraints exert on the tree: for a loop, lambda's rows are the force (N, and for kFrame then
/// the moment, N m, world axes) that the body of frame_b applies to the body of frame_a at
/// frame_a's origin (frame_b's body receives -lambda); for a coupling, the generalised force on
/// its joint (-c_k lambda on joint j_k). Solved by the Schur complement of the KKT system with B's
/// Cholesky factorisation: (J_c B^-1 J_c^T) lambda = gamma - J_c B^-1 (tau - h), then
/// qdd = B^-1 (tau - h + J_c^T lambda); J_c B^-1 J_c^T is factored by a complete orthogonal
/// decomposition, so that redundant constraints (a singular Schur complement) still give the
/// unique qdd (and the minimum-norm lambda). Throws std::invalid_argument for wrong sizes.
ConstrainedDynamics constrained_forward_dynamics(const ClosedChain& mechanism,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                 const Eigen::Ref<const Eigen::VectorXd>& tau,
                                                 const ConstrainedDynamicsOptions& options = {});

/// Motor torques and constraint forces of a motion.
struct ActuatedInverseDynamics {
  Eigen::VectorXd tau;     ///< actuator torques/forces, in actuated() order
  Eigen::VectorXd lambda;  ///< m, the constraint forces (constrained_forward_dynamics()'s sign)
  /// rank of [S_a J_c^T]; a + m when tau and lambda are unique.
  int rank = 0;
  /// |[S_a J_c^T] [tau; lambda] - tau_tree|: zero to rounding when the motion is consistent with
  /// the constraints and the actuation can produce it.
  double residual = 0.0;
};

/// The actuator torques for the motion (q, qd, qdd) (consistent with the constraints: phi = 0,
/// J_c qd = 0, J_c qdd = -Jdot_c qd): the tree's torques tau_tree = inverse_dynamics(q, qd, qdd)
/// (rnea.hpp: gravity and friction included) split as tau_tree = S_a tau + J_c^T lambda, solved
/// by a complete orthogonal decomposition of [S_a J_c^T] (n x (a + m)): exact when it is square
/// and regular, least squares (then residual reports what the actuation cannot produce) or
/// minimum norm (at a singularity, with rank < a + m, or with redundant constraints: lambda is
/// then not unique). Throws std::invalid_argument for wrong sizes.
ActuatedInverseDynamics actuated_inverse_dynamics(const ClosedChain& mechanism,
                                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                  const Eigen::Ref<const Eigen::VectorXd>& qdd);

// ---- Simulation ---------------------------------------------------------------------------

/// A sample of a closed-chain trajectory.
struct ClosedChainSample {
  double t = 0.0;
  Eigen::VectorXd q, qd;
};

/// tau(t, q, qd): the tree's generalised forces (n), e.g. mechanism.actuation(tau_a).
using ClosedChainTorque =
    std::function<Eigen::VectorXd(double, const Eigen::VectorXd&, const Eigen::VectorXd&)>;

struct ClosedSimulationOptions {
  ConstrainedDynamicsOptions dynamics;
  /// After each step: close the loops again with every joint free (the damped Gauss-Newton step
  /// is the minimum-norm position correction), to closure.tolerance. Off by default: Baumgarte
  /// alone keeps the drift of the order of RK4's local error (1e-9 m on the guide's four-bar at
  /// h = 1e-3 s over 5 s), and the corrections cost a closure and a mass matrix per step.
  bool reclose_positions = false;
  /// After each step: project qd on N(J_c) in the kinetic-energy metric (W = B(q)), the velocity
  /// an impulse of the constraints would leave.
  bool project_velocities = false;
  LoopClosureOptions closure;
};

/// Classical RK4 (simulation.hpp's method; the Model concept of model.hpp has no place for
/// constraints, hence this loop) of the constrained forward dynamics from (q0, qd0) at t0 to t1,
/// with uniform steps (t1 - t0) / N, N = simulation_steps(t0, t1, h); `torque` is called at the
/// four stages. Returns the N + 1 samples, t0 first and t1 last. (q0, qd0) should satisfy the
/// constraints (close_loops(), complete_velocity()); Baumgarte pulls a small violation back.
/// Throws std::invalid_argument unless t0 < t1 and h > 0 (finite) and for wrong sizes (the
/// torque's too), LoopClosureError if a re-closure fails.
std::vector<ClosedChainSample> simulate_closed(const ClosedChain& mechanism,
                                               const Eigen::Ref<const Eigen::VectorXd>& q0,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd0,
                                               double t0, double t1, double h,
                                               const ClosedChainTorque& torque,
                                               const ClosedSimulationOptions& options = {});

// ---- Singularities --------------------------------------------------------------------------

enum class ClosedChainSingularity {
  kRegular,
  /// J_c loses rank: the constraints are redundant here (their forces are not determined), e.g.
  /// a loop whose two sides are both stretched along the same line.
  kConstraintSingular,
  /// J_c has full rank but J_p does not: the actuated joints no longer determine the passive
  /// ones, and the actuators cannot resist some load (the parallel robot's type-2, "forward
  /// kinematic" singularity, e.g. a five-bar with its two distal links aligned).
  kPassiveSingular,
};

struct ClosedChainSingularityAnalysis {
  /// The m-th singular value of J_c (0 if m > n), the p-th of J_p (0 if p > m), the (a + m)-th
  /// of [S_a J_c^T] (0 if a + m > n): each the distance to the rank its role needs (+infinity
  /// when that rank is 0: no constraints, no passive joints).
  double sigma_constraint = 0.0;
  double sigma_passive = 0.0;
  double sigma_actuation = 0.0;
  double scale = 0.0;  ///< the largest singular value of J_c, the unit of the threshold
  ClosedChainSingularity kind = ClosedChainSingularity::kRegular;
};

/// The singular values above and the classification at q: kConstraintSingular if
/// sigma_constraint <= threshold * scale, else kPassiveSingular if sigma_passive <= threshold *
/// scale, else kRegular. Relative to the largest singular value of J_c, so that the decision does
/// not depend on the units of the links. At a singular configuration the singular value is
/// rounding (~1e-16 relative); it grows with the distance from it (like the square root of the
/// distance for a five-bar's aligned distal links: 7e-4 at 1e-6 m short of aligned), so the
/// default 1e-8 flags the singular configurations reached to rounding and no practically regular
/// one. Throws std::invalid_argument for a wrong size or threshold <= 0.
ClosedChainSingularityAnalysis analyze_closed_chain_singularity(
    const ClosedChain& mechanism, const Eigen::Ref<const Eigen::VectorXd>& q,
    double threshold = 1e-8);

}  // namespace dyngen
