// Typed signatures of the generated functions: each argument's name, direction and shape. Every
// text that names the arguments (the array parameter list, the call that forwards them, the Eigen
// adaptor's fixed-size types, the explicit instantiations) is printed from one Signature, and
// none is parsed back.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace dyngen::emit {

/// One extent of an argument, as the generated header names its size.
enum class Extent {
  kOne,
  kFour,
  kSix,
  kDof,             ///< kDof
  kDofCubed,        ///< kDof * kDof * kDof (Christoffel symbols)
  kParams,          ///< kNumParams (the standard parameters, then any symbolic lengths)
  kStandardParams,  ///< kNumStandardParams (the regressor's columns)
  kBaseParams,      ///< kNumBaseParams
  kFramePoseRows,   ///< 4 * kNumFrames (the chosen frames' poses, stacked)
  kFrameTwistRows,  ///< 6 * kNumFrames (their Jacobians' rows, Jdot qd, wrenches)
  kLoopRows,        ///< kNumLoopRows (the loop closures' equations, stacked)
};

/// The sizes the extents stand for in one generated header.
struct ExtentSizes {
  std::size_t dof = 0, params = 0, standard_params = 0, base_params = 0, frames = 0, loop_rows = 0;
};

/// The C++ constant expression of an extent in the generated header ("kDof", "6").
std::string extent_text(Extent extent);
std::size_t extent_value(Extent extent, const ExtentSizes& sizes);

/// rows x cols, stored row-major (a vector has cols = kOne).
struct Shape {
  Extent rows;
  Extent cols = Extent::kOne;
};

enum class Direction { kIn, kOut };

struct Argument {
  std::string name;
  Direction direction;
  Shape shape;
  /// A symmetric square output: only its upper triangle is computed, the lower one copied.
  bool symmetric = false;
  /// The header's JointTrig<T> (the joint sines and cosines, filled once per state), passed by
  /// reference in place of q.
  bool joint_trig = false;
};

struct Signature {
  Signature() = default;
  Signature(std::vector<Argument> arguments_, std::string scalar_result_ = {})
      : arguments(std::move(arguments_)), scalar_result(std::move(scalar_result_)) {}

  std::vector<Argument> arguments;
  /// Empty for void; otherwise the function returns one T, computed into a local array of this
  /// name ("energy").
  std::string scalar_result;
};

/// "const T* q, T* B" with `scalar` for T; a JointTrig argument as "const <qualifier>JointTrig<T>&
/// trig" (the qualifier for a declaration outside the model's namespace: "ns::").
std::string parameter_list(const Signature& signature, const std::string& scalar = "T",
                           const std::string& qualifier = "");
/// "q, B": the arguments forwarded by name.
std::string call_list(const Signature& signature);
/// "void" or `scalar`.
std::string result_type(const Signature& signature, const std::string& scalar = "T");
/// The signature with the parameter vector `params` (kNumParams) as its first argument.
Signature with_parameter_argument(const Signature& signature);
/// Whether the signature takes the joint positions q (and so has a JointTrig overload).
bool takes_joint_positions(const Signature& signature);
/// The signature with `const JointTrig<T>& trig` in place of q.
Signature with_joint_trig(const Signature& signature);

}  // namespace dyngen::emit
