// Symbolic joint-space dynamics with motor rotors (seed 000, Lagrange formulation):
//   B(q) qdd + C(q, qd) qd + F_v qd + f_s(qd) + g(q) = tau
// B by the composite-rigid-body recursion in link frames (sparse there, reduced after each step),
// C from Christoffel symbols of the first kind of B, g from the composite first moments.
#pragma once

#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/spatial_algebra.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

class JointSpaceDynamics {
 public:
  JointSpaceDynamics(const model::RobotModel& robot, const SymbolTable& symbols,
                     const DynamicParameters& parameters);

  int dof() const { return n_; }
  /// b_ij in normal form (symmetric; rotors included).
  const GiNaC::ex& inertia(int i, int j) const { return b_[index(i, j)]; }
  /// g_i = dU/dq_i in normal form.
  const GiNaC::ex& gravity(int i) const { return g_[static_cast<size_t>(i)]; }
  /// d b_ij / d q_k in normal form.
  const GiNaC::ex& inertia_derivative(int i, int j, int k) const;
  /// c_ijk = 1/2 (d b_ij/d q_k + d b_ik/d q_j - d b_jk/d q_i)  (seed 000, Christoffel symbols).
  GiNaC::ex christoffel(int i, int j, int k) const;
  /// c_ij = sum_k c_ijk qd_k, expanded.
  GiNaC::ex coriolis(int i, int j) const;
  /// The potential energy U (zero with every mass at the base origin).
  const GiNaC::ex& potential_energy() const { return potential_; }

  /// Outputs C row-major, with the distinct nonzero d b_ij / d q_k as named intermediates.
  StraightLineProgram coriolis_program() const;

 private:
  size_t index(int i, int j) const { return static_cast<size_t>(i <= j ? i * n_ + j : j * n_ + i); }

  const SymbolTable& symbols_;
  int n_;
  std::vector<GiNaC::ex> b_;           // n x n, upper triangle used
  mutable std::vector<GiNaC::ex> db_;  // (n x n) x n, upper triangle used; filled on first use
  std::vector<GiNaC::ex> g_;
  GiNaC::ex potential_;
};

}  // namespace dyngen::symbolic
