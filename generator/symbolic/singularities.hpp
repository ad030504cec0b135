// Kinematic singularities: the determinant of the square Jacobian, in factors (Siciliano et al.,
// *Robotics*, Sec. 3.3). Where the geometric Jacobian has as many independent rows as the arm has
// joints, q is singular exactly where the determinant vanishes, and its factors separate the
// kinds: for the anthropomorphic arm det J_P = -a2 a3 s3 (a2 c2 + a3 c23) gives the elbow
// (s3 = 0) and the shoulder (a2 c2 + a3 c23 = 0) singularities; a spherical wrist adds s5.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/joint_symbols.hpp"

namespace dyngen::symbolic {

struct JacobianDeterminant {
  /// Which square matrix: "J" (6 joints), "J_P" (3 joints, position rows) or "J rows x, y,
  /// omega_z" (the rows that are not identically zero, e.g. of a planar arm).
  std::string matrix;
  /// Where the linear rows are taken: "the tool origin", or the point of a joint axis that makes
  /// the determinant shortest (the wrist centre of a spherical wrist). The determinant of the
  /// 6 x 6 Jacobian is the same for every reference point (the change is a unit-triangular factor).
  std::string reference_point;
  GiNaC::ex determinant;  ///< in the trigonometric normal form
  GiNaC::ex constant;     ///< the numeric (or parameter) factor
  std::vector<GiNaC::ex>
      factors;  ///< the factors that depend on q, each once (multiplicity dropped)
};

/// The factored determinant, or nothing where the Jacobian has no square form (a redundant arm,
/// or rows that do not match the joints).
std::optional<JacobianDeterminant> square_jacobian_determinant(const model::RobotModel& robot,
                                                               const SymbolTable& symbols);

}  // namespace dyngen::symbolic
