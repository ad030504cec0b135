// Symbolic joint-space dynamics with motor rotors (Siciliano et al., *Robotics*, Sec. 7.1,
// Lagrange formulation):
//   B(q) qdd + C(q, qd) qd + F_v qd + f_s(qd) + g(q) = tau
// B by the composite-rigid-body recursion in link frames (sparse there, reduced after each step),
// C from Christoffel symbols of the first kind of B, g from the composite first moments.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/composite_bodies.hpp"
#include "symbolic/coupled_coordinates.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/spatial_algebra.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

class JointSpaceDynamics {
 public:
  /// Derives g and U in closed form (cheap: composite masses and first moments only).
  /// The model's coordinates are `coupling`'s reduced ones (every joint's when nothing is
  /// coupled): B, g and U are derived on the tree and reduced (coupled_coordinates.hpp).
  JointSpaceDynamics(const model::RobotModel& robot, const CoupledCoordinates& coupling,
                     const DynamicParameters& parameters);

  int dof() const { return n_; }
  /// Derives B in closed form by the composite-rigid-body recursion, reduced after each step,
  /// unless its expressions grow past `max_terms` terms in all (the size budget: a candidate that
  /// large cannot beat a recursive formulation that costs fewer operations, and deriving it takes
  /// minutes past 10 joints). Returns whether B is available within the budget: once B is
  /// derived, a call with a budget answers as a derivation with that budget would have, whoever
  /// derived it first. `symbols` must outlive this object (the robot and the parameters are
  /// copied).
  bool derive_inertia(std::optional<std::size_t> max_terms = std::nullopt) const;
  bool has_inertia() const { return !b_.empty(); }
  /// b_ij in normal form (symmetric; rotors included); derives B without a budget if it is not
  /// derived yet.
  const GiNaC::ex& inertia(int i, int j) const {
    derive_inertia();
    return b_.at(index(i, j));
  }
  /// g_i = dU/dq_i in normal form.
  const GiNaC::ex& gravity(int i) const { return g_[static_cast<size_t>(i)]; }
  /// d b_ij / d q_k in normal form. Needs derive_inertia().
  const GiNaC::ex& inertia_derivative(int i, int j, int k) const;
  /// c_ijk = 1/2 (d b_ij/d q_k + d b_ik/d q_j - d b_jk/d q_i) (Christoffel symbols of the first
  /// kind, Siciliano et al., Sec. 7.1.3). Needs derive_inertia().
  GiNaC::ex christoffel(int i, int j, int k) const;
  /// c_ij = sum_k c_ijk qd_k, expanded. Needs derive_inertia().
  GiNaC::ex coriolis(int i, int j) const;
  /// The potential energy U (zero with every mass at the base origin).
  const GiNaC::ex& potential_energy() const { return potential_; }

  /// Outputs C row-major, with the distinct nonzero d b_ij / d q_k as named intermediates.
  /// Needs derive_inertia().
  StraightLineProgram coriolis_program() const;

 private:
  /// A^T B A of the tree's B (upper triangle used), in normal form.
  std::vector<GiNaC::ex> reduced_inertia(const std::vector<GiNaC::ex>& tree_upper) const;
  size_t index(int i, int j) const { return static_cast<size_t>(i <= j ? i * n_ + j : j * n_ + i); }

  // Copies: B is derived on demand, possibly after the caller's temporaries are gone.
  // A copy (its tree symbols must outlive this object); the model's coordinates are
  // coupling_.reduced(), every joint's coupling_.tree().
  CoupledCoordinates coupling_;
  DynamicParameters parameters_;
  int n_;
  ChainGeometry chain_;                 // link transforms A_i(q_i), joint axes and rotors
  mutable std::vector<GiNaC::ex> b_;    // n x n, upper triangle used; empty until derived
  mutable std::size_t peak_terms_ = 0;  // the largest size B's derivation checked a budget on
  mutable std::vector<GiNaC::ex> db_;   // (n x n) x n, upper triangle used; filled on first use
  std::vector<GiNaC::ex> g_;
  GiNaC::ex potential_;
};

}  // namespace dyngen::symbolic
