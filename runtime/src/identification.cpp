#include "dyngen/identification.hpp"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace dyngen {

IdentificationResult identify(const Eigen::MatrixXd& w, const Eigen::VectorXd& tau) {
  if (w.rows() != tau.size())
    throw std::invalid_argument("identify: W has " + std::to_string(w.rows()) +
                                " rows but tau has " + std::to_string(tau.size()) + " entries");
  if (w.rows() <= w.cols())
    throw std::invalid_argument("identify: need more samples (rows) than parameters: " +
                                std::to_string(w.rows()) + " x " + std::to_string(w.cols()));
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(w);
  if (qr.rank() < w.cols())
    throw std::invalid_argument("identify: W is rank deficient (" + std::to_string(qr.rank()) +
                                " of " + std::to_string(w.cols()) +
                                " columns independent): use the base regressor and a richer "
                                "trajectory");
  IdentificationResult r;
  r.parameters = qr.solve(tau);
  r.residual_norm = (w * r.parameters - tau).norm();
  r.sigma = r.residual_norm / std::sqrt(static_cast<double>(w.rows() - w.cols()));
  // (W^T W)^-1 = P R^-1 R^-T P^T: from the triangular factor, without forming W^T W.
  const Eigen::Index p = w.cols();
  const Eigen::MatrixXd r_inverse =
      qr.matrixQR().topLeftCorner(p, p).triangularView<Eigen::Upper>().solve(
          Eigen::MatrixXd::Identity(p, p));
  const Eigen::VectorXd variance_permuted = r_inverse.rowwise().squaredNorm();
  r.standard_deviation.resize(p);
  for (Eigen::Index k = 0; k < p; ++k)
    r.standard_deviation[qr.colsPermutation().indices()[k]] =
        r.sigma * std::sqrt(variance_permuted[k]);
  r.condition_number = condition_number(w);
  return r;
}

double condition_number(const Eigen::MatrixXd& w) {
  // An empty W has no singular values (and JacobiSVD must not be asked for them); one with a NaN
  // or infinity has none JacobiSVD computes (it stops and leaves them unset).
  if (w.size() == 0) return std::numeric_limits<double>::infinity();
  if (!w.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  // Singular values only, of a tall W: a QR first, then Jacobi on the p x p factor. (BDCSVD,
  // meant for large square problems, costs more to compile than all the rest of this file.)
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(w);
  const Eigen::VectorXd& s = svd.singularValues();
  if (s.size() == 0) return std::numeric_limits<double>::infinity();
  const double smallest = s[s.size() - 1];
  return smallest > 0 ? s[0] / smallest : std::numeric_limits<double>::infinity();
}

void FourierTrajectory::evaluate(double t, double* q, double* qd, double* qdd) const {
  for (int i = 0; i < dof(); ++i) {
    q[i] = offset[i];
    qd[i] = 0;
    qdd[i] = 0;
    for (Eigen::Index l = 0; l < a.cols(); ++l) {
      const double w = static_cast<double>(l + 1) * base_frequency;
      const double sine = std::sin(w * t), cosine = std::cos(w * t);
      q[i] += a(i, l) / w * sine - b(i, l) / w * cosine;
      qd[i] += a(i, l) * cosine + b(i, l) * sine;
      qdd[i] += -a(i, l) * w * sine + b(i, l) * w * cosine;
    }
  }
}

double FourierTrajectory::position_bound(int joint) const {
  double bound = 0;
  for (Eigen::Index l = 0; l < a.cols(); ++l)
    bound += (std::abs(a(joint, l)) + std::abs(b(joint, l))) /
             (static_cast<double>(l + 1) * base_frequency);
  return bound;
}

double FourierTrajectory::velocity_bound(int joint) const {
  return a.row(joint).cwiseAbs().sum() + b.row(joint).cwiseAbs().sum();
}

void fit_into_range(FourierTrajectory& trajectory, const JointRange& range) {
  for (int i = 0; i < trajectory.dof(); ++i) {
    double lo = i < static_cast<int>(range.lower.size()) ? range.lower[i] : -HUGE_VAL;
    double hi = i < static_cast<int>(range.upper.size()) ? range.upper[i] : HUGE_VAL;
    if (!std::isfinite(lo)) lo = -range.default_range;
    if (!std::isfinite(hi)) hi = range.default_range;
    lo += range.margin;
    hi -= range.margin;
    if (hi <= lo)
      throw std::invalid_argument("fit_into_range: empty range for joint " + std::to_string(i));
    trajectory.offset[i] = 0.5 * (lo + hi);
    double scale = 1.0;
    const double position = trajectory.position_bound(i);
    if (position > 0.5 * (hi - lo)) scale = 0.5 * (hi - lo) / position;
    const double velocity_limit =
        i < static_cast<int>(range.velocity.size()) ? range.velocity[i] : HUGE_VAL;
    const double velocity = scale * trajectory.velocity_bound(i);
    if (std::isfinite(velocity_limit) && velocity > velocity_limit)
      scale *= velocity_limit / velocity;
    trajectory.a.row(i) *= scale;
    trajectory.b.row(i) *= scale;
  }
}

Eigen::MatrixXd stack_regressor(const RegressorFunction& regressor, int columns,
                                const FourierTrajectory& trajectory, int samples) {
  const int n = trajectory.dof();
  Eigen::MatrixXd w(static_cast<Eigen::Index>(samples) * n, columns);
  std::vector<double> q(n), qd(n), qdd(n);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> y(n, columns);
  const double period = 2 * 3.14159265358979323846 / trajectory.base_frequency;
  for (int s = 0; s < samples; ++s) {
    trajectory.evaluate(period * s / samples, q.data(), qd.data(), qdd.data());
    regressor(q.data(), qd.data(), qdd.data(), y.data());
    w.middleRows(static_cast<Eigen::Index>(s) * n, n) = y;
  }
  return w;
}

FourierTrajectory optimize_excitation(const RegressorFunction& regressor, int columns,
                                      const JointRange& range, const ExcitationOptions& options) {
  if (options.harmonics < 1 || options.samples < 1 || options.iterations < 0 ||
      !(std::isfinite(options.base_frequency) && options.base_frequency > 0))
    throw std::invalid_argument(
        "optimize_excitation: needs harmonics >= 1, samples >= 1, iterations >= 0 and a finite "
        "base_frequency > 0, got " +
        std::to_string(options.harmonics) + ", " + std::to_string(options.samples) + ", " +
        std::to_string(options.iterations) + ", " + std::to_string(options.base_frequency));
  const int n = static_cast<int>(range.lower.size());
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  FourierTrajectory best;
  best.base_frequency = options.base_frequency;
  best.offset = Eigen::VectorXd::Zero(n);
  best.a = Eigen::MatrixXd(n, options.harmonics);
  best.b = Eigen::MatrixXd(n, options.harmonics);
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < options.harmonics; ++l) {
      best.a(i, l) = normal(rng);
      best.b(i, l) = normal(rng);
    }
  fit_into_range(best, range);
  double best_condition =
      condition_number(stack_regressor(regressor, columns, best, options.samples));
  double step = 0.3;
  for (int k = 0; k < options.iterations; ++k) {
    FourierTrajectory trial = best;
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < options.harmonics; ++l) {
        const double size = trial.velocity_bound(i) / (2 * options.harmonics) + 1e-3;
        trial.a(i, l) += step * size * normal(rng);
        trial.b(i, l) += step * size * normal(rng);
      }
    fit_into_range(trial, range);
    const double c = condition_number(stack_regressor(regressor, columns, trial, options.samples));
    if (c < best_condition) {
      best = trial;
      best_condition = c;
    } else {
      step = std::max(0.02, step * 0.97);
    }
  }
  return best;
}

}  // namespace dyngen
