// The symbols a derivation is written in (the notation of Siciliano et al., *Robotics*). For
// joint i (1-based in names):
//   revolute:  s_i = sin q_i, c_i = cos q_i  (q_i itself never appears: every rotation is
//              polynomial in s_i, c_i, reduced modulo s_i^2 + c_i^2 - 1)
//   prismatic: q_i
//   all:       qd_i, qdd_i
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/robot_model.hpp"

namespace dyngen::symbolic {

struct JointSymbols {
  bool revolute = true;
  GiNaC::symbol q, qd, qdd;  ///< q is used only for prismatic joints
  GiNaC::symbol s, c;        ///< used only for revolute joints
  /// 1 when qd > 0 (resp. qd < 0), else 0: the Coulomb columns of the regressor.
  GiNaC::symbol moving_positive, moving_negative;
  /// The smooth Coulomb shape sigma(qd) of a joint with one (model::SmoothCoulomb; the torque is
  /// amplitude sigma(qd)): its regressor column. Made only for such joints, so that the other
  /// symbols of every model are created as before.
  std::optional<GiNaC::symbol> smooth_coulomb;
  /// Its rate dsigma/dqd (the derivatives of the dynamics).
  std::optional<GiNaC::symbol> smooth_coulomb_rate;
};

/// A revolute joint coupled to independent ones with a coefficient that is not a small integer
/// (a mimic finger at 0.5, a distal phalanx at 2/3): its sine and cosine are not polynomials in
/// theirs, so they are symbols of their own, computed from the angle sum terms + offset, with
/// d s = c d(angle) and d c = -s d(angle) (coupled_coordinates.hpp).
struct AngleFollower {
  GiNaC::symbol s, c;
  std::vector<std::pair<int, GiNaC::ex>> terms;  ///< (joint of this table, exact coefficient)
  GiNaC::ex offset = 0;
};

class SymbolTable {
 public:
  explicit SymbolTable(const model::RobotModel& robot);
  /// The symbols of `joints` of `from` (the same symbols, renumbered): a coupled robot's
  /// independent joints (coupled_coordinates.hpp).
  SymbolTable(const SymbolTable& from, const std::vector<int>& joints);

  int dof() const { return static_cast<int>(joints_.size()); }
  const JointSymbols& joint(int i) const { return joints_.at(static_cast<size_t>(i)); }

  /// d expr / d q_i, using d s_i = c_i dq_i and d c_i = -s_i dq_i for a revolute joint (and the
  /// same, times the coefficient, for the angle followers of joint i).
  GiNaC::ex diff_q(const GiNaC::ex& expr, int i) const;

  /// Every revolute joint's (s_i, c_i), then every angle follower's, for trigonometric reduction.
  std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>> sin_cos_pairs() const;

  void add_follower(AngleFollower follower) { followers_.push_back(std::move(follower)); }
  const std::vector<AngleFollower>& followers() const { return followers_; }

 private:
  std::vector<JointSymbols> joints_;
  std::vector<AngleFollower> followers_;
};

}  // namespace dyngen::symbolic
