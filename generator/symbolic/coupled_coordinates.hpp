// A robot with coupled joints (model::JointCoupling: the parallelogram arm's closure, Siciliano et
// al., *Robotics*, Sec. 7.3.3; URDF <mimic>) is derived as the open tree of all its joints and
// then reduced to the independent coordinates q_a. The couplings are affine with a constant
// A = dq/dq_a, q = A q_a + b, so qd = A qd_a, qdd = A qdd_a, and (the Lagrangian of the tree at
// q(q_a), as in Sec. 7.3.3):
//   B_a = A^T B A,   C_a = A^T C A (Christoffel symbols of B_a, Adot = 0),   g_a = A^T g,
//   tau_a = A^T tau,   Y_a = A^T Y,   J_a = J A,   Jdot_a qd_a = Jdot qd.
// A dependent revolute joint's sine and cosine are polynomials in the independent joints' where
// the coefficients are small integers (the parallelogram's +-1), so the reduced closed forms keep
// the trigonometric normal form and its exact zeros; otherwise (a mimic at 0.5) they are symbols
// of their own, an AngleFollower of the reduced SymbolTable, computed from the affine angle.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

class CoupledCoordinates {
 public:
  /// `tree` holds the symbols of every joint of `robot`; both must outlive this object.
  CoupledCoordinates(const model::RobotModel& robot, const SymbolTable& tree);

  /// Whether nothing is coupled (then every reduction is the identity).
  bool trivial() const { return independent_.size() == static_cast<size_t>(tree_.dof()); }
  /// The independent joints' symbols (the reduced model's), in joint order.
  const SymbolTable& reduced() const { return reduced_; }
  const SymbolTable& tree() const { return tree_; }
  /// The tree index of reduced joint i.
  int tree_joint(int i) const { return independent_[static_cast<size_t>(i)]; }
  /// dq_j / dq_a,i: joint j of the tree, reduced joint i (exact rational).
  const GiNaC::ex& a(int j, int i) const {
    return a_[static_cast<size_t>(j) * independent_.size() + static_cast<size_t>(i)];
  }
  /// Every dependent joint symbol (s, c, q, qd, qdd, the Coulomb indicators) -> its value in the
  /// independent joints' symbols.
  const GiNaC::exmap& substitution() const { return substitution_; }

  /// `tree` in the independent coordinates, with outputs `outputs` (over the tree's symbols and
  /// temporaries): the dependent joints' values are named once at the start (symbols and their
  /// negatives are substituted instead).
  StraightLineProgram reduced_program(const StraightLineProgram& tree,
                                      const std::vector<GiNaC::ex>& outputs) const;
  /// The closed form `tree_expression` in the independent coordinates, in normal form.
  GiNaC::ex reduced_expression(const GiNaC::ex& tree_expression) const;

  /// M A for M rows x n (row-major): Jacobian columns.
  std::vector<GiNaC::ex> times_a(const std::vector<GiNaC::ex>& m, size_t rows) const;
  /// A^T M for M n x columns (row-major): torques, regressor rows.
  std::vector<GiNaC::ex> a_transpose_times(const std::vector<GiNaC::ex>& m, size_t columns) const;
  /// A^T M A for M n x n: B, C.
  std::vector<GiNaC::ex> congruence(const std::vector<GiNaC::ex>& m) const;
  /// c_a,ijk = sum A_li A_mj A_pk c_lmp for Christoffel symbols at [(l n + m) n + p].
  std::vector<GiNaC::ex> christoffel(const std::vector<GiNaC::ex>& gamma) const;

 private:
  void define_dependent(const model::RobotModel& robot, int j);

  const SymbolTable& tree_;
  std::vector<int> independent_;
  SymbolTable reduced_;
  std::vector<GiNaC::ex> a_;  // tree n x reduced n
  GiNaC::exmap substitution_;
  std::vector<Assignment> definitions_;  // the non-trivial values, in joint order
  GiNaC::exmap aliases_;                 // the trivial ones (numbers, +-symbols)
};

}  // namespace dyngen::symbolic
