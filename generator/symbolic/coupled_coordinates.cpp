#include "symbolic/coupled_coordinates.hpp"

#include <stdexcept>
#include <utility>

#include "symbolic/trig_reduce.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

/// A complex number as (real, imaginary) exact expressions: e^{i q} = c + i s.
using Phasor = std::pair<ex, ex>;

Phasor times(const Phasor& x, const Phasor& y) {
  return {(x.first * y.first - x.second * y.second).expand(),
          (x.first * y.second + x.second * y.first).expand()};
}

/// e^{i n q} for e^{i q} = (c, s) and an integer n (negative: the conjugate's power).
Phasor power(const Phasor& unit, long n) {
  const Phasor base = n < 0 ? Phasor{unit.first, -unit.second} : unit;
  Phasor result{1, 0};
  for (long k = 0; k < (n < 0 ? -n : n); ++k) result = times(result, base);
  return result;
}

/// Up to this total degree (the sum of |coefficient| over the terms), a revolute joint's sine and
/// cosine are expanded as polynomials in the independent joints' ((c + i s)^n); past it, for a
/// coefficient that is not an integer, or for an offset whose sine and cosine are not rational
/// (0.5, pi/4: they would carry cos(1/2) or sqrt(2) into every expression and make the exact
/// base-parameter step take minutes), they are an AngleFollower's symbols.
constexpr long kMaxPolynomialDegree = 8;

bool has_polynomial_trig(const model::JointCoupling& coupling) {
  GiNaC::numeric degree = 0;
  for (const model::CouplingTerm& term : coupling.terms) {
    const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(term.coefficient);
    if (!k.is_integer()) return false;
    degree += abs(k);
  }
  const auto rational = [](const ex& value) {
    return GiNaC::is_a<GiNaC::numeric>(value) && GiNaC::ex_to<GiNaC::numeric>(value).is_rational();
  };
  return degree <= kMaxPolynomialDegree && rational(GiNaC::cos(coupling.offset)) &&
         rational(GiNaC::sin(coupling.offset));
}

bool is_trivial(const ex& value) {
  if (GiNaC::is_a<GiNaC::numeric>(value) || GiNaC::is_a<GiNaC::symbol>(value)) return true;
  return GiNaC::is_a<GiNaC::mul>(value) && value.nops() == 2 && value.op(1).is_equal(-1) &&
         GiNaC::is_a<GiNaC::symbol>(value.op(0));
}

std::vector<int> independent_joints(const model::RobotModel& robot, const SymbolTable& tree) {
  if (robot.dof() != tree.dof())
    throw std::logic_error("CoupledCoordinates: the symbol table is not the robot's");
  return robot.independent_joints();
}

}  // namespace

CoupledCoordinates::CoupledCoordinates(const model::RobotModel& robot, const SymbolTable& tree)
    : tree_(tree),
      independent_(independent_joints(robot, tree)),
      reduced_(tree, independent_),
      a_(static_cast<size_t>(robot.dof()) * independent_.size(), ex(0)) {
  for (size_t i = 0; i < independent_.size(); ++i)
    a_[static_cast<size_t>(independent_[i]) * independent_.size() + i] = 1;
  for (int j = 0; j < robot.dof(); ++j)
    if (robot.joints[static_cast<size_t>(j)].coupling) define_dependent(robot, j);
}

void CoupledCoordinates::define_dependent(const model::RobotModel& robot, int j) {
  const model::JointCoupling& coupling = *robot.joints[static_cast<size_t>(j)].coupling;
  const JointSymbols& dependent = tree_.joint(j);
  const size_t n_a = independent_.size();
  ex qd = 0, qdd = 0, q = coupling.offset;
  Phasor rotation{GiNaC::cos(coupling.offset), GiNaC::sin(coupling.offset)};
  AngleFollower follower{dependent.s, dependent.c, {}, coupling.offset};
  const bool polynomial = dependent.revolute && has_polynomial_trig(coupling);
  for (const model::CouplingTerm& term : coupling.terms) {
    size_t i = 0;
    while (independent_[i] != term.joint) ++i;
    a_[static_cast<size_t>(j) * n_a + i] = term.coefficient;
    const JointSymbols& from = tree_.joint(term.joint);
    qd += term.coefficient * from.qd;
    qdd += term.coefficient * from.qdd;
    follower.terms.emplace_back(static_cast<int>(i), term.coefficient);
    if (polynomial)
      rotation = times(rotation, power({from.c, from.s},
                                       GiNaC::ex_to<GiNaC::numeric>(term.coefficient).to_long()));
    else if (!dependent.revolute)
      q += term.coefficient * from.q;
  }
  std::vector<std::pair<GiNaC::symbol, ex>> values{{dependent.qd, qd.expand()},
                                                   {dependent.qdd, qdd.expand()}};
  if (polynomial) {
    values.emplace_back(dependent.c, trig_reduce(rotation.first, reduced_));
    values.emplace_back(dependent.s, trig_reduce(rotation.second, reduced_));
  } else if (dependent.revolute) {
    reduced_.add_follower(follower);  // s_j and c_j stay symbols, computed from the angle
  } else {
    values.emplace_back(dependent.q, q.expand());
  }
  // The Coulomb indicators follow the one joint a mimic follows (its sign flipped by a negative
  // multiplier); a joint coupled to several has none (model/joint_couplings.hpp refuses Coulomb
  // friction on it, so its Coulomb columns are zero).
  ex up = 0, down = 0;
  if (coupling.terms.size() == 1) {
    const JointSymbols& from = tree_.joint(coupling.terms.front().joint);
    const bool same_sign = coupling.terms.front().coefficient > 0;
    up = same_sign ? from.moving_positive : from.moving_negative;
    down = same_sign ? from.moving_negative : from.moving_positive;
  }
  values.emplace_back(dependent.moving_positive, up);
  values.emplace_back(dependent.moving_negative, down);
  for (const auto& [symbol, value] : values) {
    substitution_[symbol] = value;
    if (is_trivial(value))
      aliases_[symbol] = value;
    else
      definitions_.push_back({symbol, value});
  }
}

StraightLineProgram CoupledCoordinates::reduced_program(const StraightLineProgram& tree,
                                                        const std::vector<ex>& outputs) const {
  StraightLineProgram program;
  for (const Assignment& definition : definitions_)
    program.append(definition.name, definition.value);
  for (const Assignment& assignment : tree.assignments())
    program.append(assignment.name,
                   aliases_.empty() ? assignment.value : assignment.value.subs(aliases_));
  std::vector<ex> reduced_outputs;
  for (const ex& output : outputs)
    reduced_outputs.push_back(aliases_.empty() ? output : output.subs(aliases_).expand());
  program.set_outputs(std::move(reduced_outputs));
  return program;
}

ex CoupledCoordinates::reduced_expression(const ex& tree_expression) const {
  return trig_reduce(tree_expression.subs(substitution_), reduced_);
}

std::vector<ex> CoupledCoordinates::times_a(const std::vector<ex>& m, size_t rows) const {
  const size_t n = static_cast<size_t>(tree_.dof()), n_a = independent_.size();
  std::vector<ex> result(rows * n_a, ex(0));
  for (size_t r = 0; r < rows; ++r)
    for (size_t i = 0; i < n_a; ++i) {
      ex sum = 0;
      for (size_t j = 0; j < n; ++j)
        if (!a_[j * n_a + i].is_zero()) sum += m[r * n + j] * a_[j * n_a + i];
      result[r * n_a + i] = sum.expand();
    }
  return result;
}

std::vector<ex> CoupledCoordinates::a_transpose_times(const std::vector<ex>& m,
                                                      size_t columns) const {
  const size_t n = static_cast<size_t>(tree_.dof()), n_a = independent_.size();
  std::vector<ex> result(n_a * columns, ex(0));
  for (size_t i = 0; i < n_a; ++i)
    for (size_t c = 0; c < columns; ++c) {
      ex sum = 0;
      for (size_t j = 0; j < n; ++j)
        if (!a_[j * n_a + i].is_zero()) sum += a_[j * n_a + i] * m[j * columns + c];
      result[i * columns + c] = sum.expand();
    }
  return result;
}

std::vector<ex> CoupledCoordinates::congruence(const std::vector<ex>& m) const {
  return a_transpose_times(times_a(m, static_cast<size_t>(tree_.dof())), independent_.size());
}

std::vector<ex> CoupledCoordinates::christoffel(const std::vector<ex>& gamma) const {
  const size_t n = static_cast<size_t>(tree_.dof()), n_a = independent_.size();
  // Contract the last index, then the middle one, then the first: three products by A.
  const std::vector<ex> last = times_a(gamma, n * n);  // (l n + m) n_a + k
  std::vector<ex> middle(n * n_a * n_a, ex(0));        // (l n_a + j) n_a + k
  for (size_t l = 0; l < n; ++l)
    for (size_t j = 0; j < n_a; ++j)
      for (size_t k = 0; k < n_a; ++k) {
        ex sum = 0;
        for (size_t m = 0; m < n; ++m)
          if (!a_[m * n_a + j].is_zero()) sum += a_[m * n_a + j] * last[(l * n + m) * n_a + k];
        middle[(l * n_a + j) * n_a + k] = sum.expand();
      }
  return a_transpose_times(middle, n_a * n_a);
}

}  // namespace dyngen::symbolic
