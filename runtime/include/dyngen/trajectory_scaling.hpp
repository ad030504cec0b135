// Dynamic scaling of trajectories over any Model (dyngen/model.hpp): the uniform time scaling that
// makes a joint trajectory meet the torque limits, with one joint exactly at its limit.
//
// Siciliano et al., *Robotics*, Sec. 7.7: with q(t) = qbar(r(t)), r(0) = 0, r(t_f) = tbar_f,
//   tau = rdot^2 (B(qbar) qbar'' + Gamma(qbar)[qbar' qbar']) + rddot B(qbar) qbar' + g(qbar)
//       = tau_s(t) + g(qbar(r))
// and for the simple choice r(t) = c t
//   tau_s(t) = c^2 taubar_s(c t),
// gravity not scaling: c < 1 slows the trajectory down, c > 1 speeds it up, and the joint with the
// largest violation fixes c through |taubar_s,i| c^2 = |tau_max,i - g_i| (the book's formula).
//
// Friction (not in the book's model of Sec. 7.7): the model's torque is
//   tau = B qdd + C qd + F_v qd + f_s(qd) + g
// (the joint space dynamic model, Sec. 7.1.3); under r = c t the viscous term scales
// with c (qd = c qbar') and the Coulomb term f_s, which depends only on sgn(qd), not at all. So by
// default each sample's torque is the exact quadratic in c
//   tau_i(c) = a_i c^2 + b_i c + d_i,   a = B qbar'' + C(qbar, qbar') qbar',
//                                        b = F_v qbar',   d = g(qbar) + f_s(qbar')
// and the limits are applied to the torque the motors really deliver. With include_friction =
// false (the book's model), b = 0 and d = g: the limits are then on the rigid-body torque only.
//
// The feasible set of c > 0, {c : |tau_i(c)| <= tau_max,i for every sample and joint}, is found
// exactly: it is an intersection of sets whose boundaries are the positive roots of
// a c^2 + b c + d = +-tau_max, so its supremum (the fastest feasible scaling, with one constraint
// active) is the largest root at which every constraint holds. Without viscous friction each
// constraint is an interval in c^2, so the feasible set is one interval [c_min, c]; c_min = 0 when
// gravity (plus Coulomb friction) alone is within the limits at every sample, and the book's
// formula is recovered. When gravity alone exceeds a limit at a sample where the trajectory is at
// rest (qbar' = qbar'' = 0, e.g. its ends), no c helps: the result says so (feasible = false,
// gravity_within_limits = false, and where). With viscous friction the set can, in rare cases
// (viscous and inertial torque of opposite signs while braking), have gaps: c is still the
// largest feasible scaling, but not every smaller one need be feasible.
//
// Samples: the nominal trajectory is given at times r_k in [0, tbar_f]; the limits are checked at
// the samples only (sample densely enough to see the peaks). Offline tool: allocates.
//
// The templates here evaluate the model at the samples; the search over the constraints is
// model-independent and compiled once in the runtime library (scale_constraints).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dyngen/model.hpp"

namespace dyngen {

/// One sample of a nominal joint trajectory qbar(r): time r (s), position, velocity qbar'(r) and
/// acceleration qbar''(r).
template <class Model>
struct TrajectorySample {
  double t = 0.0;
  JointVector<Model> q, qd, qdd;
};

struct TrajectoryScalingOptions {
  /// Limit the model's full torque, friction included (viscous ~ c, Coulomb constant); false:
  /// the book's frictionless model B qdd + C qd + g.
  bool include_friction = true;
};

/// What scale_trajectory() found. Joint and sample indices are 0-based, -1 where not applicable.
struct TrajectoryScaling {
  /// Some c > 0 meets every limit at every sample.
  bool feasible = false;
  /// The largest feasible c (the fastest scaling), with |tau_i| = limit_i at limiting_joint,
  /// limiting_sample. HUGE_VAL if no torque depends on c (the trajectory does not move) and the
  /// limits hold. 0 if infeasible.
  double c = 0.0;
  /// The smallest feasible c: 0 (any slower scaling is feasible too) when gravity is within the
  /// limits and there is no viscous friction; > 0 when gravity alone exceeds a limit somewhere and
  /// only a fast enough motion helps there.
  double c_min = 0.0;
  /// The nominal duration tbar_f and the shortest feasible one, tbar_f / c.
  double duration = 0.0;
  double min_duration = 0.0;
  int limiting_joint = -1;
  int limiting_sample = -1;
  /// The quasi-static torque g (+ Coulomb friction), the c -> 0 limit, is within the limits at
  /// every sample; if not, the largest violation (|d_i| / limit_i) is at gravity_joint,
  /// gravity_sample.
  bool gravity_within_limits = true;
  int gravity_joint = -1;
  int gravity_sample = -1;
};

/// The model's effort limits (HUGE_VAL where it has none).
template <class Model>
JointVector<Model> effort_limits(const Model& model) {
  JointVector<Model> limits = zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i) limits[i] = model.effort_limit(i);
  return limits;
}

/// The sample of the scaled trajectory q(t) = qbar(c t) that corresponds to `nominal`:
/// t = r / c, q = qbar(r), qd = c qbar'(r), qdd = c^2 qbar''(r).
template <class Model>
TrajectorySample<Model> scale_sample(const TrajectorySample<Model>& nominal, double c) {
  TrajectorySample<Model> s;
  s.t = nominal.t / c;
  s.q = nominal.q;
  s.qd = c * nominal.qd;
  s.qdd = (c * c) * nominal.qdd;
  return s;
}

/// tau_i(c) = a c^2 + b c + d of one joint at one sample, with its limit (|tau_i(c)| <= limit).
struct ScalingConstraint {
  double a, b, d, limit;
  int joint, sample;
  double torque(double c) const { return (a * c + b) * c + d; }
};

/// The fastest uniform scaling c that meets every constraint, for a nominal trajectory of the
/// given duration (see the top of this file): the model-independent half of scale_trajectory,
/// compiled in the runtime library.
TrajectoryScaling scale_constraints(const std::vector<ScalingConstraint>& constraints,
                                    double duration);

/// The uniform time scaling r = c t of the sampled trajectory (samples at increasing r in [0,
/// duration]) that meets |tau_i| <= limits_i at every sample, the fastest such (see the top of
/// this file). A limit of HUGE_VAL leaves that joint free. Throws std::invalid_argument for no
/// samples, duration <= 0, a limit <= 0 or a sample of the wrong size.
template <class Model>
TrajectoryScaling scale_trajectory(const Model& model,
                                   const std::vector<TrajectorySample<Model>>& samples,
                                   double duration, const JointVector<Model>& limits,
                                   const TrajectoryScalingOptions& options = {}) {
  const int n = model.dof();
  if (samples.empty()) throw std::invalid_argument("scale_trajectory: no samples");
  if (!(duration > 0.0)) throw std::invalid_argument("scale_trajectory: duration must be > 0");
  if (limits.size() != n || !(limits.array() > 0.0).all())
    throw std::invalid_argument("scale_trajectory: one limit > 0 per joint");

  // The quadratic tau(c) = a c^2 + b c + d of every (sample, joint) with a finite limit.
  std::vector<ScalingConstraint> constraints;
  for (size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySample<Model>& s = samples[k];
    if (s.q.size() != n || s.qd.size() != n || s.qdd.size() != n)
      throw std::invalid_argument("scale_trajectory: sample of the wrong size");
    const JointVector<Model> a =
        mass_matrix(model, s.q) * s.qdd + coriolis_vector(model, s.q, s.qd);
    JointVector<Model> b = zero_joint_vector(model);
    JointVector<Model> d = gravity(model, s.q);
    if (options.include_friction) {
      // friction(qd) = F_v qd + f_s(sgn qd): two evaluations separate the parts without knowing
      // F_v (f_s is the same for qbar' and 2 qbar').
      const JointVector<Model> f1 = friction(model, s.qd);
      const JointVector<Model> f2 = friction(model, (2.0 * s.qd).eval());
      b = f2 - f1;
      d += 2.0 * f1 - f2;
      // A friction that is not of this form (a smooth Coulomb model: friction.smooth) would make
      // the quadratic wrong: a third rate tells.
      const JointVector<Model> f3 = friction(model, (3.0 * s.qd).eval());
      const JointVector<Model> predicted = 3.0 * b + (2.0 * f1 - f2);
      for (int i = 0; i < n; ++i)
        if (std::abs(f3[i] - predicted[i]) > 1e-9 * (1.0 + std::abs(f3[i])))
          throw std::invalid_argument(
              "scale_trajectory: the friction is not F_v qd + a Coulomb torque constant in "
              "|qd| (a smooth Coulomb friction?); use include_friction = false");
    }
    for (int i = 0; i < n; ++i) {
      if (std::isinf(limits[i])) continue;
      constraints.push_back({a[i], b[i], d[i], limits[i], i, static_cast<int>(k)});
    }
  }
  return scale_constraints(constraints, duration);
}

/// As above with the model's effort limits.
template <class Model>
TrajectoryScaling scale_trajectory(const Model& model,
                                   const std::vector<TrajectorySample<Model>>& samples,
                                   double duration, const TrajectoryScalingOptions& options = {}) {
  return scale_trajectory(model, samples, duration, effort_limits(model), options);
}

/// `num_samples` (>= 2) uniform samples r_k = k duration / (num_samples - 1) of a trajectory given
/// as a callable trajectory(r, q, qd, qdd) filling qbar(r), qbar'(r), qbar''(r).
template <class Model, class TrajectoryFn>
std::vector<TrajectorySample<Model>> sample_trajectory(const Model& model,
                                                       TrajectoryFn&& trajectory, double duration,
                                                       int num_samples) {
  if (num_samples < 2) throw std::invalid_argument("sample_trajectory: needs >= 2 samples");
  std::vector<TrajectorySample<Model>> samples(static_cast<size_t>(num_samples));
  for (int k = 0; k < num_samples; ++k) {
    TrajectorySample<Model>& s = samples[static_cast<size_t>(k)];
    s.t = k == num_samples - 1 ? duration : duration * k / (num_samples - 1);
    s.q = s.qd = s.qdd = zero_joint_vector(model);
    trajectory(s.t, s.q, s.qd, s.qdd);
  }
  return samples;
}

}  // namespace dyngen
