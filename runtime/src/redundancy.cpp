// The model-independent parts of dyngen/redundancy.hpp: the row-mask check and the joint-limit
// objective of Siciliano et al., *Robotics*, Sec. 3.5.1 on a KinematicsView (the templates and the
// compiled inverse kinematics both use these).
#include "dyngen/redundancy.hpp"

#include <cmath>
#include <stdexcept>

namespace dyngen {

void check_row_mask(RowMask rows) {
  if (rows == 0 || (rows & ~kAllRows) != 0)
    throw std::invalid_argument(
        "dyngen: a row mask must be a non-empty subset of the 6 twist rows");
}

namespace {

/// q_iM - q_im and qbar_i of joint i, false for a joint without (finite, non-empty) limits.
bool joint_range(const KinematicsView& model, int i, double& middle, double& range) {
  const double lo = model.position_lower(model.model, i);
  const double hi = model.position_upper(model.model, i);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return false;
  middle = 0.5 * (lo + hi);
  range = hi - lo;
  return true;
}

}  // namespace

double joint_limit_objective(const KinematicsView& model, const linalg::VectorRef& q) {
  const int n = model.dof;
  double sum = 0.0, middle = 0.0, range = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!joint_range(model, i, middle, range)) continue;
    const double r = (q(i) - middle) / range;
    sum += r * r;
  }
  return -sum / (2.0 * n);
}

linalg::Vector joint_limit_gradient(const KinematicsView& model, const linalg::VectorRef& q) {
  const int n = model.dof;
  linalg::check_bounds(n, 1, "the joint vector");
  linalg::Vector grad = linalg::Vector::Zero(n);
  double middle = 0.0, range = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!joint_range(model, i, middle, range)) continue;
    grad(i) = -(q(i) - middle) / (n * range * range);
  }
  return grad;
}

}  // namespace dyngen
