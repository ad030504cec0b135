#include "symbolic/joint_symbols.hpp"

#include "symbolic/symbol_names.hpp"

namespace dyngen::symbolic {

SymbolTable::SymbolTable(const model::RobotModel& robot) {
  // The robot file's own symbols must not collide with these.
  symbol_names::check_length_symbols(robot);
  for (int i = 0; i < robot.dof(); ++i) {
    const std::string n = std::to_string(i + 1);
    JointSymbols js;
    js.revolute = robot.joints[static_cast<size_t>(i)].type == model::JointType::kRevolute;
    js.q = GiNaC::symbol(symbol_names::kPosition + n);
    js.qd = GiNaC::symbol(symbol_names::kVelocity + n);
    js.qdd = GiNaC::symbol(symbol_names::kAcceleration + n);
    js.s = GiNaC::symbol(symbol_names::kSine + n);
    js.c = GiNaC::symbol(symbol_names::kCosine + n);
    js.moving_positive = GiNaC::symbol(symbol_names::kMovingPositive + n);
    js.moving_negative = GiNaC::symbol(symbol_names::kMovingNegative + n);
    if (robot.joints[static_cast<size_t>(i)].friction.smooth) {
      js.smooth_coulomb = GiNaC::symbol(symbol_names::kSmoothCoulomb + n);
      js.smooth_coulomb_rate = GiNaC::symbol(symbol_names::kSmoothCoulombRate + n);
    }
    joints_.push_back(js);
  }
}

SymbolTable::SymbolTable(const SymbolTable& from, const std::vector<int>& joints) {
  for (const int j : joints) joints_.push_back(from.joint(j));
}

GiNaC::ex SymbolTable::diff_q(const GiNaC::ex& expr, int i) const {
  const JointSymbols& js = joint(i);
  if (!js.revolute) return expr.diff(js.q);
  GiNaC::ex d = js.c * expr.diff(js.s) - js.s * expr.diff(js.c);
  for (const AngleFollower& f : followers_)
    for (const auto& [joint, coefficient] : f.terms)
      if (joint == i) d += coefficient * (f.c * expr.diff(f.s) - f.s * expr.diff(f.c));
  return d.expand();
}

std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>> SymbolTable::sin_cos_pairs() const {
  std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>> pairs;
  for (const JointSymbols& js : joints_)
    if (js.revolute) pairs.emplace_back(js.s, js.c);
  for (const AngleFollower& f : followers_) pairs.emplace_back(f.s, f.c);
  return pairs;
}

}  // namespace dyngen::symbolic
