#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

GiNaC::ex StraightLineProgram::define(const GiNaC::ex& value) {
  if (GiNaC::is_a<GiNaC::numeric>(value) || GiNaC::is_a<GiNaC::symbol>(value)) return value;
  // A negated temporary stays an expression: "-t3" costs nothing to write where it is used.
  if (GiNaC::is_a<GiNaC::mul>(value) && value.nops() == 2 && value.op(1).is_equal(-1) &&
      GiNaC::is_a<GiNaC::symbol>(value.op(0)))
    return value;
  auto found = defined_.find(value);
  if (found != defined_.end()) return found->second;
  GiNaC::symbol temp(prefix_ + std::to_string(assignments_.size()));
  index_.emplace(temp.get_name(), assignments_.size());
  assignments_.push_back({temp, value});
  defined_.emplace(value, temp);
  return temp;
}

void StraightLineProgram::append(const GiNaC::symbol& name, const GiNaC::ex& value) {
  index_.emplace(name.get_name(), assignments_.size());
  assignments_.push_back({name, value});
  defined_.emplace(value, name);
}

const GiNaC::ex* StraightLineProgram::definition(const GiNaC::symbol& name) const {
  const auto found = index_.find(name.get_name());
  if (found == index_.end() || !assignments_[found->second].name.is_equal(name)) return nullptr;
  return &assignments_[found->second].value;
}

GiNaC::ex StraightLineProgram::inline_temporaries(const GiNaC::ex& expr) const {
  // Later temporaries only refer to earlier ones, so substituting from the last to the first
  // leaves nothing behind.
  GiNaC::ex e = expr;
  for (auto it = assignments_.rbegin(); it != assignments_.rend(); ++it)
    e = e.subs(GiNaC::exmap{{it->name, it->value}});
  return e.expand();
}

}  // namespace dyngen::symbolic
