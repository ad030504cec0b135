#include "dyngen/closed_chain.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "dyngen/kinematics.hpp"
#include "dyngen/rnea.hpp"
#include "dyngen/simulation.hpp"

// Closed chains as an opened tree plus constraints (Siciliano et al., *Robotics*, Sec. 7.3.3):
// everything below is the tree's kinematics and Newton-Euler (kinematics.hpp, rnea.hpp) with the
// closure added as equations, so the runtime's tree algorithms need no change.

namespace dyngen {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using VectorRef = Eigen::Ref<const VectorXd>;

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

/// "'name'" or, for an unnamed frame, "#index".
std::string frame_label(const Chain& chain, int frame) {
  const std::string& name = chain.frames[static_cast<size_t>(frame)].name;
  return name.empty() ? "#" + std::to_string(frame) : "'" + name + "'";
}

std::string joint_label(const Chain& chain, int joint) {
  const std::string& name = chain.joints[static_cast<size_t>(joint)].name;
  return name.empty() ? "#" + std::to_string(joint) : "'" + name + "'";
}

/// The rows of a 6-row quantity of frame_a minus frame_b (position or velocity rows 0-2, then
/// angular rows 3-5) that a loop of this kind constrains (LoopConstraint).
std::vector<int> loop_rows(const LoopClosure& loop) {
  switch (loop.kind) {
    case LoopConstraint::kPlanarPoint: {
      std::vector<int> rows;
      for (int axis = 0; axis < 3; ++axis)
        if (axis != loop.normal_axis) rows.push_back(axis);
      return rows;
    }
    case LoopConstraint::kPoint:
      return {0, 1, 2};
    case LoopConstraint::kFrame:
      return {0, 1, 2, 3, 4, 5};
  }
  return {};
}

/// 2 sgn(eta) epsilon of the unit quaternion (eta, epsilon) of R_a R_b^T (LoopConstraint::kFrame):
/// the sign makes it vanish only at R_a = R_b (the quaternions q and -q are the same rotation),
/// the factor 2 makes its rate at coincidence omega_a - omega_b (d/dt R = [omega_a - omega_b]x R
/// at R = I, and epsilon' = omega / 2 there).
Eigen::Vector3d orientation_residual(const Eigen::Matrix3d& r_a, const Eigen::Matrix3d& r_b) {
  const Eigen::Quaterniond relative(r_a * r_b.transpose());
  return (relative.w() < 0 ? -2.0 : 2.0) * relative.vec();
}

/// The columns `columns` of A.
MatrixXd select_columns(const MatrixXd& A, const std::vector<int>& columns) {
  MatrixXd out(A.rows(), static_cast<Eigen::Index>(columns.size()));
  for (size_t k = 0; k < columns.size(); ++k)
    out.col(static_cast<Eigen::Index>(k)) = A.col(columns[k]);
  return out;
}

/// The joints of 0..n-1 not in `joints` (ascending).
std::vector<int> complement(int n, const std::vector<int>& joints) {
  std::vector<int> rest;
  for (int i = 0; i < n; ++i)
    if (std::find(joints.begin(), joints.end(), i) == joints.end()) rest.push_back(i);
  return rest;
}

/// The singular values of A, descending (none for an empty A, which JacobiSVD need not take).
VectorXd singular_values(const MatrixXd& A) {
  if (A.rows() == 0 || A.cols() == 0) return VectorXd();
  return Eigen::JacobiSVD<MatrixXd>(A).singularValues();
}

/// The k-th largest singular value of A (1-based): the distance, in the 2-norm, from A to the
/// matrices of rank < k. 0 if A has fewer than k singular values, +infinity for k = 0.
double kth_singular_value(const MatrixXd& A, int k) {
  if (k == 0) return std::numeric_limits<double>::infinity();
  const VectorXd sigma = singular_values(A);
  return k <= sigma.size() ? sigma[k - 1] : 0.0;
}

/// Singular values above tolerance * sigma_max.
int numerical_rank(const MatrixXd& A, double tolerance) {
  const VectorXd sigma = singular_values(A);
  if (sigma.size() == 0) return 0;
  return static_cast<int>((sigma.array() > tolerance * sigma[0]).count());
}

void check_length(const VectorRef& v, Eigen::Index expected, const char* what) {
  if (v.size() != expected)
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(v.size()) +
                                " entries; expected " + std::to_string(expected));
}

/// Throws unless `joints` are distinct joint indices of a chain with n joints.
void check_joint_list(const std::vector<int>& joints, int n, const char* what) {
  for (size_t k = 0; k < joints.size(); ++k) {
    if (joints[k] < 0 || joints[k] >= n)
      throw std::invalid_argument(std::string(what) + " joint " + std::to_string(joints[k]) +
                                  " is not a joint of the chain (0.." + std::to_string(n - 1) +
                                  ")");
    if (std::find(joints.begin(), joints.begin() + static_cast<long>(k), joints[k]) !=
        joints.begin() + static_cast<long>(k))
      throw std::invalid_argument(std::string(what) + " joint " + std::to_string(joints[k]) +
                                  " is listed twice");
  }
}

/// Throws unless loop k is well formed and closes something: some joint moves one of its frames
/// and not the other (else phi is constant and J_c's rows are zero).
void check_loop(const Chain& chain, const LoopClosure& loop, int k) {
  const std::string where = "loop " + std::to_string(k) + ": ";
  const int frames = static_cast<int>(chain.frames.size());
  for (const int frame : {loop.frame_a, loop.frame_b})
    if (frame < 0 || frame >= frames)
      throw std::invalid_argument(where + "frame index " + std::to_string(frame) +
                                  " is not a frame of the chain (it has " + std::to_string(frames) +
                                  " frames)");
  if (loop.kind == LoopConstraint::kPlanarPoint && (loop.normal_axis < 0 || loop.normal_axis > 2))
    throw std::invalid_argument(where + "normal_axis " + std::to_string(loop.normal_axis) +
                                " is not a world axis (0, 1 or 2)");
  const int link_a = detail::checked_frame(chain, loop.frame_a).link;
  const int link_b = detail::checked_frame(chain, loop.frame_b).link;
  if (detail::parent_path(chain, link_a + 1) == detail::parent_path(chain, link_b + 1))
    throw std::invalid_argument(where + "frames " + frame_label(chain, loop.frame_a) + " and " +
                                frame_label(chain, loop.frame_b) +
                                " are moved by the same joints, so the loop closes nothing (put "
                                "them on the two sides of the cut)");
}

void check_coupling(const Chain& chain, const JointCoupling& coupling, int k) {
  const std::string where = "coupling " + std::to_string(k) + ": ";
  const auto in_range = [&](int j) { return j >= 0 && j < chain.dof(); };
  if (!in_range(coupling.joint))
    throw std::invalid_argument(where + "joint " + std::to_string(coupling.joint) +
                                " is not a joint of the chain");
  for (const auto& term : coupling.terms) {
    if (!in_range(term.first))
      throw std::invalid_argument(where + "term joint " + std::to_string(term.first) +
                                  " is not a joint of the chain");
    if (term.first == coupling.joint)
      throw std::invalid_argument(where + "a term names the coupled joint itself");
  }
}

}  // namespace

LoopClosureError::LoopClosureError(const std::string& message, std::vector<int> open_constraints,
                                   double residual_norm)
    : std::runtime_error(message),
      open_(std::move(open_constraints)),
      residual_norm_(residual_norm) {}

// ---- ClosedChain ------------------------------------------------------------------------------

ClosedChain::ClosedChain(Chain chain, std::vector<LoopClosure> loops,
                         std::vector<JointCoupling> couplings, std::vector<int> actuated,
                         const std::optional<Eigen::VectorXd>& reference)
    : chain_(std::move(chain)),
      loops_(std::move(loops)),
      couplings_(std::move(couplings)),
      actuated_(std::move(actuated)) {
  detail::check_tree(chain_);
  const int n = chain_.dof();
  for (size_t k = 0; k < loops_.size(); ++k) {
    check_loop(chain_, loops_[k], static_cast<int>(k));
    offsets_.push_back(rows_);
    rows_ += static_cast<int>(loop_rows(loops_[k]).size());
  }
  for (size_t k = 0; k < couplings_.size(); ++k) {
    check_coupling(chain_, couplings_[k], static_cast<int>(k));
    offsets_.push_back(rows_++);
  }
  if (rows_ > n)
    throw std::invalid_argument("ClosedChain: " + std::to_string(rows_) + " constraint rows for " +
                                std::to_string(n) +
                                " joints; a closed chain has at most as many rows as joints");
  check_joint_list(actuated_, n, "actuated");
  std::sort(actuated_.begin(), actuated_.end());
  passive_ = complement(n, actuated_);

  // The mobility the actuation must match (see the header).
  int rank = rows_;
  if (reference) {
    check_length(*reference, n, "ClosedChain: the reference configuration");
    rank = numerical_rank(constraint_jacobian(*reference), kRankTolerance);
  }
  const int mobility = n - rank;
  const int a = static_cast<int>(actuated_.size());
  if (a != mobility)
    throw std::invalid_argument(
        std::string("ClosedChain: ") + (a > mobility ? "over" : "under") + "-actuated: " +
        std::to_string(a) + " actuated joints for a mobility of " + std::to_string(mobility) +
        " (" + std::to_string(n) + " joints minus " + std::to_string(rank) +
        (reference ? " independent constraint rows at the reference configuration)"
                   : " constraint rows; give a reference configuration if some are redundant)"));
}

std::string ClosedChain::describe_constraint(int k) const {
  const int loops = static_cast<int>(loops_.size());
  if (k < loops) {
    const LoopClosure& loop = loops_[static_cast<size_t>(k)];
    return "loop " + std::to_string(k) + " (frames " + frame_label(chain_, loop.frame_a) + " and " +
           frame_label(chain_, loop.frame_b) + ")";
  }
  const JointCoupling& coupling = couplings_.at(static_cast<size_t>(k - loops));
  return "coupling " + std::to_string(k - loops) + " (joint " +
         joint_label(chain_, coupling.joint) + ")";
}

Eigen::VectorXd ClosedChain::residual(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  detail::check_size(chain_, q, "q");
  VectorXd phi(rows_);
  for (size_t k = 0; k < loops_.size(); ++k) {
    const LoopClosure& loop = loops_[k];
    const Eigen::Isometry3d a = frame_pose(chain_, q, loop.frame_a);
    const Eigen::Isometry3d b = frame_pose(chain_, q, loop.frame_b);
    Vector6 difference;
    difference.head<3>() = a.translation() - b.translation();
    difference.tail<3>() = loop.kind == LoopConstraint::kFrame
                               ? orientation_residual(a.linear(), b.linear())
                               : Eigen::Vector3d::Zero();
    const std::vector<int> rows = loop_rows(loop);
    for (size_t r = 0; r < rows.size(); ++r)
      phi[offsets_[k] + static_cast<int>(r)] = difference[rows[r]];
  }
  for (size_t c = 0; c < couplings_.size(); ++c) {
    const JointCoupling& coupling = couplings_[c];
    double value = q[coupling.joint] - coupling.offset;
    for (const auto& term : coupling.terms) value -= term.second * q[term.first];
    phi[offsets_[loops_.size() + c]] = value;
  }
  return phi;
}

void ClosedChain::add_loop_rows(const Eigen::Ref<const Eigen::VectorXd>& q,
                                Eigen::MatrixXd& J) const {
  for (size_t k = 0; k < loops_.size(); ++k) {
    const LoopClosure& loop = loops_[k];
    // The velocity-level closure: the twist of frame_a relative to frame_b vanishes.
    const Eigen::Matrix<double, 6, Eigen::Dynamic> relative =
        frame_jacobian(chain_, q, loop.frame_a) - frame_jacobian(chain_, q, loop.frame_b);
    const std::vector<int> rows = loop_rows(loop);
    for (size_t r = 0; r < rows.size(); ++r)
      J.row(offsets_[k] + static_cast<int>(r)) = relative.row(rows[r]);
  }
}

Eigen::MatrixXd ClosedChain::constraint_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  detail::check_size(chain_, q, "q");
  MatrixXd J = MatrixXd::Zero(rows_, chain_.dof());
  add_loop_rows(q, J);
  for (size_t c = 0; c < couplings_.size(); ++c) {
    const JointCoupling& coupling = couplings_[c];
    const int row = offsets_[loops_.size() + c];
    J(row, coupling.joint) += 1.0;
    for (const auto& term : coupling.terms) J(row, term.first) -= term.second;
  }
  return J;
}

Eigen::VectorXd ClosedChain::constraint_jacobian_dot_qd(
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd) const {
  detail::check_size(chain_, q, "q");
  detail::check_size(chain_, qd, "qd");
  VectorXd out = VectorXd::Zero(rows_);  // the couplings' rows are constant: zero
  for (size_t k = 0; k < loops_.size(); ++k) {
    const LoopClosure& loop = loops_[k];
    const Vector6 relative = frame_jacobian_dot_qd(chain_, q, qd, loop.frame_a) -
                             frame_jacobian_dot_qd(chain_, q, qd, loop.frame_b);
    const std::vector<int> rows = loop_rows(loop);
    for (size_t r = 0; r < rows.size(); ++r)
      out[offsets_[k] + static_cast<int>(r)] = relative[rows[r]];
  }
  return out;
}

Eigen::VectorXd ClosedChain::actuation(
    const Eigen::Ref<const Eigen::VectorXd>& tau_actuated) const {
  check_length(tau_actuated, static_cast<Eigen::Index>(actuated_.size()), "tau_actuated");
  VectorXd tau = VectorXd::Zero(chain_.dof());
  for (size_t k = 0; k < actuated_.size(); ++k)
    tau[actuated_[k]] = tau_actuated[static_cast<Eigen::Index>(k)];
  return tau;
}

// ---- Position closure -------------------------------------------------------------------------

namespace {

/// The damped Gauss-Newton step of Levenberg-Marquardt, dx = -(J^T J + mu I)^-1 J^T phi, through
/// the smaller of its two equal forms (J^T (J J^T + mu I)^-1 phi when J is wide), so that the
/// matrix factored is at most min(m, f) square. mu > 0 keeps it regular at a rank loss.
VectorXd damped_step(const MatrixXd& J, const VectorXd& phi, double mu) {
  if (J.cols() > J.rows()) {
    MatrixXd JJt = J * J.transpose();
    JJt.diagonal().array() += mu;
    return -J.transpose() * JJt.ldlt().solve(phi);
  }
  MatrixXd JtJ = J.transpose() * J;
  JtJ.diagonal().array() += mu;
  return -JtJ.ldlt().solve(J.transpose() * phi);
}

/// The LoopClosureError for the last iterate q: the constraints with a row above tolerance.
LoopClosureError closure_error(const ClosedChain& mechanism, const VectorXd& phi, double tolerance,
                               int iterations) {
  std::vector<int> open;
  std::string names;
  const int constraints = static_cast<int>(mechanism.loops().size() + mechanism.couplings().size());
  int row = 0;  // the constraints' rows follow each other in residual order
  for (int k = 0; k < constraints; ++k) {
    const int size =
        k < static_cast<int>(mechanism.loops().size())
            ? static_cast<int>(loop_rows(mechanism.loops()[static_cast<size_t>(k)]).size())
            : 1;
    if (phi.segment(row, size).lpNorm<Eigen::Infinity>() > tolerance) {
      open.push_back(k);
      names += (names.empty() ? "" : ", ") + mechanism.describe_constraint(k);
    }
    row += size;
  }
  const double norm = phi.norm();
  return LoopClosureError("close_loops: the loop cannot close: " + names +
                              " still open, residual " + "norm " + format_number(norm) + " after " +
                              std::to_string(iterations) +
                              " iterations (e.g. links too short for the fixed joints' positions)",
                          std::move(open), norm);
}

}  // namespace

Eigen::VectorXd close_loops(const ClosedChain& mechanism,
                            const Eigen::Ref<const Eigen::VectorXd>& q_guess,
                            const std::vector<int>& fixed, const LoopClosureOptions& options) {
  const int n = mechanism.dof();
  check_length(q_guess, n, "close_loops: q_guess");
  check_joint_list(fixed, n, "close_loops: fixed");
  const std::vector<int> free = complement(n, fixed);
  VectorXd q = q_guess;
  VectorXd phi = mechanism.residual(q);
  MatrixXd J;          // of the free joints at q, recomputed only when q moves
  double scale = 0.0;  // max |column|^2 of the first Jacobian: the unit of mu
  double mu = 0.0;
  int iteration = 0;
  for (;; ++iteration) {
    if (phi.lpNorm<Eigen::Infinity>() <= options.tolerance) return q;
    if (iteration >= options.max_iterations || free.empty()) break;
    if (J.size() == 0) J = select_columns(mechanism.constraint_jacobian(q), free);
    if (scale == 0.0) {
      scale = std::max(J.colwise().squaredNorm().maxCoeff(), 1e-300);
      mu = options.initial_damping * scale;
    }
    const VectorXd step = damped_step(J, phi, mu);
    VectorXd q_try = q;
    for (size_t k = 0; k < free.size(); ++k) q_try[free[k]] += step[static_cast<Eigen::Index>(k)];
    const VectorXd phi_try = mechanism.residual(q_try);
    if (phi_try.squaredNorm() < phi.squaredNorm()) {  // accept: trust the linear model more
      q = q_try;
      phi = phi_try;
      J.resize(0, 0);
      // A relative floor that cannot slow Newton's convergence but keeps J^T J + mu I regular
      // where J loses rank (redundant constraints, every joint free).
      mu = std::max(mu / 3.0, 1e-14 * scale);
    } else {  // reject: shorten the step towards steepest descent
      mu *= 10.0;
      if (mu > 1e10 * scale) break;  // no descent left: a stationary point of |phi|^2, not a zero
    }
  }
  throw closure_error(mechanism, phi, options.tolerance, iteration);
}

Eigen::VectorXd close_loops(const ClosedChain& mechanism,
                            const Eigen::Ref<const Eigen::VectorXd>& q_guess,
                            const LoopClosureOptions& options) {
  return close_loops(mechanism, q_guess, mechanism.actuated(), options);
}

// ---- Velocities and accelerations ------------------------------------------------------------

namespace {

/// x_p with J_p x_p = rhs (least squares for a tall J_p); throws std::domain_error if J_p has not
/// full column rank: then the actuated joints do not determine the passive ones.
VectorXd solve_passive(const MatrixXd& Jp, const VectorXd& rhs) {
  if (Jp.cols() == 0) return VectorXd();
  Eigen::JacobiSVD<MatrixXd> svd(Jp, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(ClosedChain::kRankTolerance);
  if (svd.rank() < Jp.cols())
    throw std::domain_error("the passive joints' Jacobian J_p has rank " +
                            std::to_string(svd.rank()) + " < " + std::to_string(Jp.cols()) +
                            ": a passive (type-2) singularity, where the actuated joints do not "
                            "determine the passive ones");
  return svd.solve(rhs);
}

/// The full joint vector with `actuated_values` on the actuated joints and `passive_values` on the
/// passive ones.
VectorXd scatter(const ClosedChain& mechanism, const VectorRef& actuated_values,
                 const VectorXd& passive_values) {
  VectorXd v(mechanism.dof());
  for (size_t k = 0; k < mechanism.actuated().size(); ++k)
    v[mechanism.actuated()[k]] = actuated_values[static_cast<Eigen::Index>(k)];
  for (size_t k = 0; k < mechanism.passive().size(); ++k)
    v[mechanism.passive()[k]] = passive_values[static_cast<Eigen::Index>(k)];
  return v;
}

/// The passive entries of J_p x_p = -J_a x_a - bias, as the full vector (complete_velocity,
/// complete_acceleration).
VectorXd complete(const ClosedChain& mechanism, const MatrixXd& J, const VectorRef& x_actuated,
                  const VectorXd& bias) {
  const MatrixXd Ja = select_columns(J, mechanism.actuated());
  const MatrixXd Jp = select_columns(J, mechanism.passive());
  return scatter(mechanism, x_actuated, solve_passive(Jp, -Ja * x_actuated - bias));
}

}  // namespace

Eigen::VectorXd complete_velocity(const ClosedChain& mechanism,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd_actuated) {
  check_length(qd_actuated, static_cast<Eigen::Index>(mechanism.actuated().size()),
               "complete_velocity: qd_actuated");
  return complete(mechanism, mechanism.constraint_jacobian(q), qd_actuated,
                  VectorXd::Zero(mechanism.rows()));
}

Eigen::VectorXd complete_acceleration(const ClosedChain& mechanism,
                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                                      const Eigen::Ref<const Eigen::VectorXd>& qdd_actuated) {
  check_length(qdd_actuated, static_cast<Eigen::Index>(mechanism.actuated().size()),
               "complete_acceleration: qdd_actuated");
  return complete(mechanism, mechanism.constraint_jacobian(q), qdd_actuated,
                  mechanism.constraint_jacobian_dot_qd(q, qd));
}

Eigen::VectorXd project_velocity(const ClosedChain& mechanism,
                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd) {
  return project_velocity(mechanism, q, qd, MatrixXd::Identity(mechanism.dof(), mechanism.dof()));
}

Eigen::VectorXd project_velocity(const ClosedChain& mechanism,
                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::MatrixXd>& weight) {
  const int n = mechanism.dof();
  check_length(qd, n, "project_velocity: qd");
  if (weight.rows() != n || weight.cols() != n)
    throw std::invalid_argument("project_velocity: the weight must be n x n");
  const Eigen::LLT<MatrixXd> llt(weight);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("project_velocity: the weight is not positive definite");
  if (mechanism.rows() == 0) return qd;
  // In y = L^T qd (W = L L^T) the W-norm is the Euclidean one and the constraint is
  // (J L^-T) y = 0: remove y's component in the row space of J L^-T, the minimum-norm
  // least-squares solution x of (J L^-T) x = (J L^-T) y.
  const MatrixXd JLt =
      llt.matrixL().solve(mechanism.constraint_jacobian(q).transpose()).transpose();
  VectorXd y = llt.matrixU() * qd;
  y -= Eigen::CompleteOrthogonalDecomposition<MatrixXd>(JLt).solve(JLt * y);
  return llt.matrixU().solve(y);
}

// ---- Dynamics -------------------------------------------------------------------------------

namespace {

/// [qdd; lambda] of B qdd - J^T lambda = r, J qdd = gamma from the whole KKT matrix, for a B
/// that Cholesky rejects (massless bodies can make B singular while the constrained system is
/// still determined).
ConstrainedDynamics solve_kkt(const MatrixXd& B, const MatrixXd& J, const VectorXd& r,
                              const VectorXd& gamma) {
  const Eigen::Index n = B.rows(), m = J.rows();
  MatrixXd K = MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = B;
  K.topRightCorner(n, m) = -J.transpose();
  K.bottomLeftCorner(m, n) = J;
  VectorXd rhs(n + m);
  rhs << r, gamma;
  const VectorXd x = Eigen::CompleteOrthogonalDecomposition<MatrixXd>(K).solve(rhs);
  return {x.head(n), x.tail(m)};
}

/// [S_a J_c^T] (n x (a + m)): the generalised forces the actuators and the constraint forces can
/// exert on the tree.
MatrixXd actuation_and_constraint_matrix(const ClosedChain& mechanism, const MatrixXd& J) {
  const int a = static_cast<int>(mechanism.actuated().size());
  MatrixXd M = MatrixXd::Zero(mechanism.dof(), a + mechanism.rows());
  for (int k = 0; k < a; ++k) M(mechanism.actuated()[static_cast<size_t>(k)], k) = 1.0;
  M.rightCols(mechanism.rows()) = J.transpose();
  return M;
}

/// The same by the Schur complement with B = L L^T (see constrained_forward_dynamics()).
ConstrainedDynamics solve_schur(const Eigen::LLT<MatrixXd>& llt, const MatrixXd& J,
                                const VectorXd& r, const VectorXd& gamma) {
  const MatrixXd Binv_Jt = llt.solve(J.transpose());
  const VectorXd qdd_free = llt.solve(r);  // the open tree's acceleration
  const MatrixXd schur = J * Binv_Jt;      // J B^-1 J^T, SPD unless constraints are redundant
  ConstrainedDynamics out;
  out.lambda = Eigen::CompleteOrthogonalDecomposition<MatrixXd>(schur).solve(gamma - J * qdd_free);
  out.qdd = qdd_free + Binv_Jt * out.lambda;
  return out;
}

}  // namespace

ConstrainedDynamics constrained_forward_dynamics(const ClosedChain& mechanism,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                 const Eigen::Ref<const Eigen::VectorXd>& tau,
                                                 const ConstrainedDynamicsOptions& options) {
  const Chain& chain = mechanism.chain();
  detail::check_size(chain, tau, "tau");
  const VectorXd zero = VectorXd::Zero(chain.dof());
  // h = C qd + F_v qd + f_s(qd) + g: the tree's inverse dynamics at qdd = 0.
  const VectorXd h = inverse_dynamics(chain, q, qd, zero);
  const MatrixXd B = mass_matrix(chain, q);
  const MatrixXd J = mechanism.constraint_jacobian(q);
  const VectorXd gamma = -mechanism.constraint_jacobian_dot_qd(q, qd) -
                         2.0 * options.alpha * (J * qd) -
                         options.beta * options.beta * mechanism.residual(q);
  const Eigen::LLT<MatrixXd> llt(B);
  if (llt.info() == Eigen::Success) return solve_schur(llt, J, tau - h, gamma);
  return solve_kkt(B, J, tau - h, gamma);
}

ActuatedInverseDynamics actuated_inverse_dynamics(const ClosedChain& mechanism,
                                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                  const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  const VectorXd tau_tree = inverse_dynamics(mechanism.chain(), q, qd, qdd);
  const int a = static_cast<int>(mechanism.actuated().size());
  const MatrixXd M = actuation_and_constraint_matrix(mechanism, mechanism.constraint_jacobian(q));
  Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(M);
  cod.setThreshold(ClosedChain::kRankTolerance);
  const VectorXd x = cod.solve(tau_tree);
  ActuatedInverseDynamics out;
  out.tau = x.head(a);
  out.lambda = x.tail(mechanism.rows());
  out.rank = static_cast<int>(cod.rank());
  out.residual = (M * x - tau_tree).norm();
  return out;
}

// ---- Simulation ---------------------------------------------------------------------------

namespace {

/// qdd at a stage of the RK4 step, with the torque callback's size checked.
VectorXd stage_acceleration(const ClosedChain& mechanism, const ClosedChainTorque& torque,
                            const ConstrainedDynamicsOptions& options, double t, const VectorXd& q,
                            const VectorXd& qd) {
  const VectorXd tau = torque(t, q, qd);
  check_length(tau, mechanism.dof(), "simulate_closed: the torque");
  return constrained_forward_dynamics(mechanism, q, qd, tau, options).qdd;
}

/// One classical RK4 step of x' = (qd, qdd(t, q, qd)), as detail::rk4_step of simulation.hpp.
ClosedChainSample rk4_step(const ClosedChain& mechanism, const ClosedChainTorque& torque,
                           const ConstrainedDynamicsOptions& options, const ClosedChainSample& s,
                           double h) {
  const auto f = [&](double t, const VectorXd& q, const VectorXd& qd) {
    return stage_acceleration(mechanism, torque, options, t, q, qd);
  };
  const VectorXd dq1 = s.qd, dqd1 = f(s.t, s.q, s.qd);
  const VectorXd q2 = s.q + 0.5 * h * dq1, dq2 = s.qd + 0.5 * h * dqd1;
  const VectorXd dqd2 = f(s.t + 0.5 * h, q2, dq2);
  const VectorXd q3 = s.q + 0.5 * h * dq2, dq3 = s.qd + 0.5 * h * dqd2;
  const VectorXd dqd3 = f(s.t + 0.5 * h, q3, dq3);
  const VectorXd q4 = s.q + h * dq3, dq4 = s.qd + h * dqd3;
  const VectorXd dqd4 = f(s.t + h, q4, dq4);
  ClosedChainSample next;
  next.q = s.q + (h / 6.0) * (dq1 + 2.0 * dq2 + 2.0 * dq3 + dq4);
  next.qd = s.qd + (h / 6.0) * (dqd1 + 2.0 * dqd2 + 2.0 * dqd3 + dqd4);
  return next;
}

/// The optional corrections between steps (ClosedSimulationOptions).
void correct(const ClosedChain& mechanism, const ClosedSimulationOptions& options,
             ClosedChainSample& s) {
  if (options.reclose_positions) s.q = close_loops(mechanism, s.q, {}, options.closure);
  if (options.project_velocities)
    s.qd = project_velocity(mechanism, s.q, s.qd, mass_matrix(mechanism.chain(), s.q));
}

}  // namespace

std::vector<ClosedChainSample> simulate_closed(const ClosedChain& mechanism,
                                               const Eigen::Ref<const Eigen::VectorXd>& q0,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd0,
                                               double t0, double t1, double h,
                                               const ClosedChainTorque& torque,
                                               const ClosedSimulationOptions& options) {
  if (!(std::isfinite(t0) && std::isfinite(t1) && t1 > t0) || !(std::isfinite(h) && h > 0))
    throw std::invalid_argument("simulate_closed: needs finite t0 < t1 and a step h > 0");
  check_length(q0, mechanism.dof(), "simulate_closed: q0");
  check_length(qd0, mechanism.dof(), "simulate_closed: qd0");
  const long steps = simulation_steps(t0, t1, h);
  const double step = (t1 - t0) / static_cast<double>(steps);
  std::vector<ClosedChainSample> samples;
  samples.reserve(static_cast<size_t>(steps) + 1);
  samples.push_back({t0, q0, qd0});
  for (long k = 1; k <= steps; ++k) {
    ClosedChainSample next = rk4_step(mechanism, torque, options.dynamics, samples.back(), step);
    // From k, not by accumulation (simulate()'s convention): the last sample is at t1 exactly.
    next.t = k == steps ? t1 : t0 + static_cast<double>(k) * step;
    correct(mechanism, options, next);
    samples.push_back(std::move(next));
  }
  return samples;
}

// ---- Singularities --------------------------------------------------------------------------

ClosedChainSingularityAnalysis analyze_closed_chain_singularity(
    const ClosedChain& mechanism, const Eigen::Ref<const Eigen::VectorXd>& q, double threshold) {
  if (!(threshold > 0))
    throw std::invalid_argument("analyze_closed_chain_singularity: the threshold must be > 0");
  const int m = mechanism.rows();
  const int a = static_cast<int>(mechanism.actuated().size());
  const int p = static_cast<int>(mechanism.passive().size());
  const MatrixXd J = mechanism.constraint_jacobian(q);

  ClosedChainSingularityAnalysis out;
  const VectorXd sigma = singular_values(J);
  out.scale = sigma.size() > 0 ? sigma[0] : 0.0;
  out.sigma_constraint = kth_singular_value(J, m);
  out.sigma_passive = kth_singular_value(select_columns(J, mechanism.passive()), p);
  out.sigma_actuation = kth_singular_value(actuation_and_constraint_matrix(mechanism, J), a + m);
  const double limit = threshold * out.scale;
  if (m == 0) {
    out.kind = ClosedChainSingularity::kRegular;  // a plain tree: nothing to lose
  } else if (out.sigma_constraint <= limit) {
    out.kind = ClosedChainSingularity::kConstraintSingular;
  } else if (out.sigma_passive <= limit) {
    out.kind = ClosedChainSingularity::kPassiveSingular;
  } else {
    out.kind = ClosedChainSingularity::kRegular;
  }
  return out;
}

}  // namespace dyngen
