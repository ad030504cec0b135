#include "emit/signature.hpp"

#include <fmt/format.h>

namespace dyngen::emit {

std::string extent_text(Extent extent) {
  switch (extent) {
    case Extent::kOne:
      return "1";
    case Extent::kFour:
      return "4";
    case Extent::kSix:
      return "6";
    case Extent::kDof:
      return "kDof";
    case Extent::kDofCubed:
      return "kDof * kDof * kDof";
    case Extent::kParams:
      return "kNumParams";
    case Extent::kStandardParams:
      return "kNumStandardParams";
    case Extent::kBaseParams:
      return "kNumBaseParams";
    case Extent::kFramePoseRows:
      return "4 * kNumFrames";
    case Extent::kFrameTwistRows:
      return "6 * kNumFrames";
    case Extent::kLoopRows:
      return "kNumLoopRows";
  }
  return "?";  // unreachable: every enumerator is handled above
}

std::size_t extent_value(Extent extent, const ExtentSizes& sizes) {
  switch (extent) {
    case Extent::kOne:
      return 1;
    case Extent::kFour:
      return 4;
    case Extent::kSix:
      return 6;
    case Extent::kDof:
      return sizes.dof;
    case Extent::kDofCubed:
      return sizes.dof * sizes.dof * sizes.dof;
    case Extent::kParams:
      return sizes.params;
    case Extent::kStandardParams:
      return sizes.standard_params;
    case Extent::kBaseParams:
      return sizes.base_params;
    case Extent::kFramePoseRows:
      return 4 * sizes.frames;
    case Extent::kFrameTwistRows:
      return 6 * sizes.frames;
    case Extent::kLoopRows:
      return sizes.loop_rows;
  }
  return 0;  // unreachable
}

std::string parameter_list(const Signature& signature, const std::string& scalar,
                           const std::string& qualifier) {
  std::string list;
  for (const Argument& a : signature.arguments)
    list += a.joint_trig
                ? fmt::format("{}const {}JointTrig<{}>& {}", list.empty() ? "" : ", ", qualifier,
                              scalar, a.name)
                : fmt::format("{}{}{}* {}", list.empty() ? "" : ", ",
                              a.direction == Direction::kIn ? "const " : "", scalar, a.name);
  return list;
}

std::string call_list(const Signature& signature) {
  std::string list;
  for (const Argument& a : signature.arguments) list += (list.empty() ? "" : ", ") + a.name;
  return list;
}

std::string result_type(const Signature& signature, const std::string& scalar) {
  return signature.scalar_result.empty() ? "void" : scalar;
}

Signature with_parameter_argument(const Signature& signature) {
  Signature out = signature;
  out.arguments.insert(out.arguments.begin(), {"params", Direction::kIn, {Extent::kParams}});
  return out;
}

bool takes_joint_positions(const Signature& signature) {
  for (const Argument& a : signature.arguments)
    if (a.name == "q" && a.direction == Direction::kIn && !a.joint_trig) return true;
  return false;
}

Signature with_joint_trig(const Signature& signature) {
  Signature out = signature;
  for (Argument& a : out.arguments)
    if (a.name == "q" && a.direction == Direction::kIn) {
      a.name = "trig";
      a.joint_trig = true;
    }
  return out;
}

}  // namespace dyngen::emit
