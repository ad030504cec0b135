// The model-independent half of dynamic trajectory scaling (dyngen/trajectory_scaling.hpp;
// Siciliano et al., *Robotics*, Sec. 7.7): given the quadratics tau_i(c) = a c^2 + b c + d of
// every sample and joint, the largest c > 0 at which every |tau_i(c)| <= limit_i.
#include "dyngen/trajectory_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dyngen {

namespace {

/// Positive real roots of a c^2 + b c + e = 0 appended to `roots` (stable formula; linear if
/// a = 0).
void append_positive_roots(double a, double b, double e, std::vector<double>& roots) {
  if (a == 0.0) {
    if (b != 0.0 && -e / b > 0.0) roots.push_back(-e / b);
    return;
  }
  const double discriminant = b * b - 4.0 * a * e;
  if (discriminant < 0.0) return;
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  const double r1 = q / a;
  if (r1 > 0.0) roots.push_back(r1);
  if (q != 0.0) {
    const double r2 = e / q;
    if (r2 > 0.0) roots.push_back(r2);
  }
}

/// |tau(c)| <= limit for every constraint, to rounding (the roots make one hold with equality).
bool scaling_feasible(const std::vector<ScalingConstraint>& constraints, double c) {
  for (const ScalingConstraint& k : constraints) {
    const double size = std::abs(k.a) * c * c + std::abs(k.b) * c + std::abs(k.d) + k.limit;
    if (std::abs(k.torque(c)) > k.limit + 1e-12 * size) return false;
  }
  return true;
}

}  // namespace

TrajectoryScaling scale_constraints(const std::vector<ScalingConstraint>& constraints,
                                    double duration) {
  TrajectoryScaling result;
  result.duration = duration;

  // The quasi-static torque d (the c -> 0 limit) against the limits, largest violation first
  // seen in (sample, joint) order.
  double worst_static = 0.0;
  for (const ScalingConstraint& k : constraints) {
    const double ratio = std::abs(k.d) / k.limit;
    if (ratio > 1.0 && ratio > worst_static) {
      worst_static = ratio;
      result.gravity_within_limits = false;
      result.gravity_joint = k.joint;
      result.gravity_sample = k.sample;
    }
  }

  // The supremum of each constraint's feasible set bounds the answer: for c above the smallest
  // of them, some constraint fails. Constraints that do not depend on c bound nothing.
  double upper = HUGE_VAL;
  double lower = 0.0;
  std::vector<double> breakpoints;
  for (const ScalingConstraint& k : constraints) {
    if (k.a == 0.0 && k.b == 0.0) {
      if (std::abs(k.d) > k.limit) return result;  // at rest and over the limit: no c helps
      continue;
    }
    const size_t first = breakpoints.size();
    append_positive_roots(k.a, k.b, k.d - k.limit, breakpoints);
    append_positive_roots(k.a, k.b, k.d + k.limit, breakpoints);
    // |tau(c)| grows without bound, so the constraint fails beyond its largest root (and
    // everywhere if it has none).
    if (breakpoints.size() == first) return result;
    upper = std::min(upper, *std::max_element(breakpoints.begin() + first, breakpoints.end()));
    if (std::abs(k.d) > k.limit)  // fails as c -> 0: feasible only from its smallest root on
      lower = std::max(lower, *std::min_element(breakpoints.begin() + first, breakpoints.end()));
  }
  if (upper == HUGE_VAL) {  // nothing depends on c, and the limits hold
    result.feasible = true;
    result.c = HUGE_VAL;
    result.min_duration = 0.0;
    return result;
  }
  if (lower > upper) return result;

  // Every boundary of the feasible set is a breakpoint: the largest feasible one in [lower,
  // upper] is the supremum, the smallest the infimum.
  std::sort(breakpoints.begin(), breakpoints.end());
  breakpoints.erase(std::upper_bound(breakpoints.begin(), breakpoints.end(), upper),
                    breakpoints.end());
  breakpoints.erase(breakpoints.begin(),
                    std::lower_bound(breakpoints.begin(), breakpoints.end(), lower));
  const auto largest = std::find_if(breakpoints.rbegin(), breakpoints.rend(),
                                    [&](double c) { return scaling_feasible(constraints, c); });
  if (largest == breakpoints.rend()) return result;
  result.feasible = true;
  result.c = *largest;
  result.min_duration = duration / result.c;
  if (lower > 0.0)
    result.c_min = *std::find_if(breakpoints.begin(), breakpoints.end(),
                                 [&](double c) { return scaling_feasible(constraints, c); });

  double worst = -1.0;
  for (const ScalingConstraint& k : constraints) {
    const double ratio = std::abs(k.torque(result.c)) / k.limit;
    if (ratio > worst) {
      worst = ratio;
      result.limiting_joint = k.joint;
      result.limiting_sample = k.sample;
    }
  }
  return result;
}

}  // namespace dyngen
