#include <cmath>
#include <stdexcept>
#include <utility>

#include "dyngen/kinematics.hpp"
#include "dyngen/model.hpp"
#include "dyngen/rnea.hpp"

namespace dyngen {

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

JointLimits JointLimits::none(int n) {
  const std::vector<double> lower(static_cast<size_t>(n), -HUGE_VAL),
      upper(static_cast<size_t>(n), HUGE_VAL);
  return {lower, upper, upper, upper};
}

ChainModel::ChainModel(Chain chain) : chain_(std::move(chain)), limits_(JointLimits::none(dof())) {
  detail::check_tree(chain_);
}

ChainModel::ChainModel(Chain chain, JointLimits limits)
    : chain_(std::move(chain)), limits_(std::move(limits)) {
  detail::check_tree(chain_);
  const size_t n = static_cast<size_t>(dof());
  if (limits_.position_lower.size() != n || limits_.position_upper.size() != n ||
      limits_.velocity.size() != n || limits_.effort.size() != n)
    throw std::invalid_argument(
        "ChainModel: every vector of the joint limits needs one entry per joint");
}

bool ChainModel::is_prismatic(int i) const {
  return chain_.joints.at(static_cast<size_t>(i)).kind == JointKind::kPrismatic;
}

void ChainModel::forward_kinematics(const double* q, double* pose) const {
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> result(pose);
  result = dyngen::forward_kinematics(chain_, Eigen::Map<const Eigen::VectorXd>(q, dof())).matrix();
}

void ChainModel::jacobian(const double* q, double* J) const {
  Eigen::Map<RowMajorMatrix>(J, 6, dof()) =
      geometric_jacobian(chain_, Eigen::Map<const Eigen::VectorXd>(q, dof()));
}

void ChainModel::jacobian_dot_qd(const double* q, const double* qd, double* out) const {
  // Jdot qd is the tool frame's acceleration at qdd = 0 with the base at rest (no gravity): the
  // forward Newton-Euler recursion (7.107)-(7.109) gives that of the last joint's link, along its
  // parent path, carried to the tool origin r by a_tool = a_n + omegadot x r + omega x (omega x r)
  // and rotated into the world frame.
  Eigen::Map<Vector6> result(out);
  const int n = dof();
  if (n == 0) {
    result.setZero();
    return;
  }
  std::vector<detail::NewtonEulerLink> links;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  detail::newton_euler_forward(chain_, Eigen::Map<const Eigen::VectorXd>(q, n),
                               Eigen::Map<const Eigen::VectorXd>(qd, n), zero,
                               Eigen::Vector3d::Zero(), links);
  Eigen::Matrix3d rotation = chain_.base.linear();  // R_world^n
  for (const int j : detail::parent_path(chain_, n)) rotation = rotation * links[j].rotation;
  const detail::NewtonEulerLink& last = links.back();
  const Eigen::Vector3d r = chain_.tool.translation();
  const Eigen::Vector3d linear =
      last.acceleration + last.omega_dot.cross(r) + last.omega.cross(last.omega.cross(r));
  result.head<3>() = rotation * linear;
  result.tail<3>() = rotation * last.omega_dot;
}

void ChainModel::mass_matrix(const double* q, double* B) const {
  Eigen::Map<RowMajorMatrix>(B, dof(), dof()) =
      dyngen::mass_matrix(chain_, Eigen::Map<const Eigen::VectorXd>(q, dof()));
}

void ChainModel::nonlinear_effects(const double* q, const double* qd, double* h) const {
  const Eigen::Map<const Eigen::VectorXd> qd_map(qd, dof());
  Eigen::Map<Eigen::VectorXd>(h, dof()) =
      dyngen::nonlinear_effects(chain_, Eigen::Map<const Eigen::VectorXd>(q, dof()), qd_map) +
      friction_torque(chain_, qd_map);
}

void ChainModel::coriolis_vector(const double* q, const double* qd, double* c) const {
  InverseDynamicsOptions options;
  options.include_gravity = false;
  options.include_friction = false;
  const Eigen::Map<const Eigen::VectorXd> q_map(q, dof()), qd_map(qd, dof());
  Eigen::Map<Eigen::VectorXd>(c, dof()) =
      dyngen::inverse_dynamics(chain_, q_map, qd_map, Eigen::VectorXd::Zero(dof()), options);
}

void ChainModel::gravity(const double* q, double* g) const {
  Eigen::Map<Eigen::VectorXd>(g, dof()) =
      gravity_torque(chain_, Eigen::Map<const Eigen::VectorXd>(q, dof()));
}

void ChainModel::friction(const double* qd, double* tau_f) const {
  Eigen::Map<Eigen::VectorXd>(tau_f, dof()) =
      friction_torque(chain_, Eigen::Map<const Eigen::VectorXd>(qd, dof()));
}

void ChainModel::inverse_dynamics(const double* q, const double* qd, const double* qdd,
                                  double* tau) const {
  Eigen::Map<Eigen::VectorXd>(tau, dof()) = dyngen::inverse_dynamics(
      chain_, Eigen::Map<const Eigen::VectorXd>(q, dof()),
      Eigen::Map<const Eigen::VectorXd>(qd, dof()), Eigen::Map<const Eigen::VectorXd>(qdd, dof()));
}

double ChainModel::kinetic_energy(const double* q, const double* qd) const {
  return dyngen::kinetic_energy(chain_, Eigen::Map<const Eigen::VectorXd>(q, dof()),
                                Eigen::Map<const Eigen::VectorXd>(qd, dof()));
}

double ChainModel::potential_energy(const double* q) const {
  return dyngen::potential_energy(chain_, Eigen::Map<const Eigen::VectorXd>(q, dof()));
}

}  // namespace dyngen
