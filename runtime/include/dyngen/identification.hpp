// Identification of the dynamic parameters (Siciliano et al., *Robotics*, Sec. 7.4): with the
// torques tau of N samples and the stacked (base) regressor W (N n x p), the least-squares
// estimate pi_hat = argmin |W pi - tau| (the book's pi = (W^T W)^-1 W^T tau), computed by a
// rank-revealing QR of W itself, never through the normal equations (whose condition number is
// cond(W)^2).
// Exciting trajectories are finite Fourier series per joint (Swevers, Ganseman, Tukel, De
// Schutter and Van Brussel, IEEE T-RA 13(5), 1997), kept inside the joint limits, with the
// coefficients chosen to lower cond(W).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace dyngen {

struct IdentificationResult {
  Eigen::VectorXd parameters;          ///< least-squares estimate
  Eigen::VectorXd standard_deviation;  ///< per parameter, from sigma^2 (W^T W)^-1
  double condition_number = 0.0;       ///< of W (ratio of extreme singular values)
  double residual_norm = 0.0;          ///< |W pi_hat - tau|
  double sigma = 0.0;                  ///< residual standard deviation, |r| / sqrt(m - p)
};

/// Solves min |W pi - tau|. Throws std::invalid_argument on mismatched sizes, fewer rows than
/// columns, or a rank-deficient W (the message says how many columns are independent).
IdentificationResult identify(const Eigen::MatrixXd& w, const Eigen::VectorXd& tau);

/// cond(W) = sigma_max / sigma_min (infinite for a rank-deficient or empty W, NaN for a W with a
/// NaN or infinite entry).
double condition_number(const Eigen::MatrixXd& w);

/// q_i(t) = q0_i + sum_l (a_il / (l wf)) sin(l wf t) - (b_il / (l wf)) cos(l wf t), periodic with
/// period 2 pi / wf; qd and qdd are its exact derivatives.
struct FourierTrajectory {
  double base_frequency = 0.0;  ///< wf, rad/s
  Eigen::VectorXd offset;       ///< q0 (n)
  Eigen::MatrixXd a, b;         ///< n x harmonics

  int dof() const { return static_cast<int>(offset.size()); }
  void evaluate(double t, double* q, double* qd, double* qdd) const;
  /// The largest |q_i - q0_i| and |qd_i| the series can reach (sum of the amplitudes).
  double position_bound(int joint) const;
  double velocity_bound(int joint) const;
};

/// Where the trajectory may go: q in [lower + margin, upper - margin], |qd| <= velocity (use
/// HUGE_VAL for "no limit": then +-default_range around 0).
struct JointRange {
  std::vector<double> lower, upper, velocity;
  double margin = 0.05;
  double default_range = 1.5;
};

/// Y(q, qd, qdd) of a generated model (row-major, rows x columns), e.g. a generated
/// base_regressor.
using RegressorFunction =
    std::function<void(const double* q, const double* qd, const double* qdd, double* y)>;

/// W stacked over `samples` instants evenly spread over one period.
Eigen::MatrixXd stack_regressor(const RegressorFunction& regressor, int columns,
                                const FourierTrajectory& trajectory, int samples);

struct ExcitationOptions {
  double base_frequency = 0.5;  ///< rad/s
  int harmonics = 5;
  int samples = 200;     ///< instants per period used to measure cond(W)
  int iterations = 200;  ///< random-search steps
  unsigned seed = 1;
};

/// A Fourier trajectory inside `range` whose stacked regressor has a low condition number:
/// random search from a random start, accepting a perturbation of the coefficients when it
/// lowers cond(W) (deterministic for a given seed). Throws std::invalid_argument unless
/// harmonics >= 1, samples >= 1, iterations >= 0 and base_frequency is finite and > 0.
FourierTrajectory optimize_excitation(const RegressorFunction& regressor, int columns,
                                      const JointRange& range, const ExcitationOptions& options);

/// Scales each joint's coefficients so the trajectory stays within `range` (offset at the middle
/// of the allowed interval).
void fit_into_range(FourierTrajectory& trajectory, const JointRange& range);

}  // namespace dyngen
