#include "symbolic/symbol_names.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "model/input_error.hpp"

namespace dyngen::symbolic::symbol_names {

namespace {

std::vector<std::string> indexed_prefixes() {
  std::vector<std::string> prefixes = {kPosition,
                                       kVelocity,
                                       kAcceleration,
                                       kSine,
                                       kCosine,
                                       kMovingPositive,
                                       kMovingNegative,
                                       kSmoothCoulomb,
                                       kSmoothCoulombRate,
                                       kSmoothAmplitude,
                                       kFrictionOffset,
                                       kTemporary,
                                       kSharedProduct};
  prefixes.insert(prefixes.end(), kLinkParameters.begin(), kLinkParameters.end());
  prefixes.insert(prefixes.end(), kJointParameters.begin(), kJointParameters.end());
  return prefixes;
}

}  // namespace

bool is_reserved(const std::string& name) {
  if (name == "params" || name == "T") return true;
  static const std::vector<std::string> prefixes = indexed_prefixes();
  for (const std::string& prefix : prefixes) {
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    if (std::all_of(name.begin() + static_cast<long>(prefix.size()), name.end(),
                    [](unsigned char c) { return std::isdigit(c); }))
      return true;
  }
  return false;
}

void check_length_symbols(const model::RobotModel& robot) {
  for (const model::LengthParameter& length : robot.lengths) {
    const std::string name = length.symbol.get_name();
    if (is_reserved(name))
      throw model::InputError(length.symbol_location, length.symbol_field,
                              "expected a symbol name that is not one of dyngen's own (q1, qd1, "
                              "qdd1, s1, c1, t1, u1, up1, down1, params and the standard "
                              "parameter names m1, mx1, ..., Im1, Fv1, Fcp1, Fcn1), got \"" +
                                  name + "\"");
  }
}

}  // namespace dyngen::symbolic::symbol_names
