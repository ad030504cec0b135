#include "symbolic/dynamics.hpp"

#include <algorithm>

#include "model/joint_geometry.hpp"
#include "symbolic/composite_bodies.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/spatial_algebra.hpp"
#include "symbolic/trig_reduce.hpp"
#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;
using model::ExVec3;

namespace {

/// The number of terms of an expanded expression (1 for a product or a symbol, 0 for zero).
std::size_t term_count(const ex& e) {
  if (e.is_zero()) return 0;
  return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
}

std::size_t term_count(const RigidBodyInertia& body) {
  std::size_t terms = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) terms += term_count(body.inertia[i][j]);
  return terms;
}

}  // namespace

JointSpaceDynamics::JointSpaceDynamics(const model::RobotModel& robot,
                                       const CoupledCoordinates& coupling,
                                       const DynamicParameters& parameters)
    : coupling_(coupling),
      parameters_(parameters),
      n_(coupling.reduced().dof()),
      chain_(chain_geometry(robot, coupling.tree(), parameters)) {
  const SymbolTable& symbols = coupling_.tree();
  const int tree_n = robot.dof();
  // The closed forms: every intermediate result is reduced to the trigonometric normal form.
  const SpatialAlgebra algebra([&symbols](const ex& e) { return trig_reduce(e, symbols); });
  // Gravity needs the composites' masses and first moments only.
  const std::vector<SpatialInertia> composite =
      composite_bodies(algebra, chain_, parameters, CompositeParts::kMassAndFirstMoment);
  const ExVec3 gravity = gravity_in_base(robot);
  g_ = composite_gravity_torques(algebra, chain_, composite, gravity);
  for (ex& g : g_) g = trig_reduce(g, symbols);
  // U = -g0^T (sum of first moments in the base frame): the composites of the joints on the
  // base, carried to it, and the rotors the base carries (constants, kept so that U is the total
  // potential); the base placement adds -g^T t_base per kilogram.
  potential_ = 0;
  ex mass = 0;
  for (int r = 0; r < tree_n; ++r) {
    if (chain_.parent[static_cast<size_t>(r)] >= 0) continue;
    const SpatialInertia in_base = algebra.moments_to_parent(
        chain_.transform[static_cast<size_t>(r)], composite[static_cast<size_t>(r)]);
    potential_ += trig_reduce(-dot(gravity, in_base.first_moment), symbols);
    mass += in_base.mass;
    if (const auto& motor = robot.joints[static_cast<size_t>(r)].motor) {
      potential_ -=
          motor->mass *
          dot(gravity, model::motor_position_in_parent(robot.joints[static_cast<size_t>(r)]));
      mass += motor->mass;
    }
  }
  const ex placement = dot(robot.gravity, robot.base.translation).expand();
  if (!placement.is_zero()) potential_ = (potential_ - mass * placement).expand();
  if (coupling.trivial()) return;
  g_ = coupling.a_transpose_times(g_, 1);
  for (ex& g : g_) g = coupling.reduced_expression(g);
  potential_ = coupling.reduced_expression(potential_);
}

bool JointSpaceDynamics::derive_inertia(std::optional<std::size_t> max_terms) const {
  // Derived already (with no budget or a larger one): the answer a derivation with this budget
  // would have given, so that it does not depend on which caller derived B first.
  if (!b_.empty()) return !max_terms || peak_terms_ <= *max_terms;
  const size_t n = static_cast<size_t>(coupling_.tree().dof());
  const auto tree_index = [n](size_t i, size_t j) { return i <= j ? i * n + j : j * n + i; };
  const SpatialAlgebra algebra([this](const ex& e) { return trig_reduce(e, coupling_.tree()); });
  std::size_t terms = 0, peak = 0;
  // Every size the budget is checked against; the largest is kept with B (peak_terms_).
  const auto exceeds = [&](std::size_t size) {
    peak = std::max(peak, size);
    return max_terms && size > *max_terms;
  };
  const auto over_budget = [&](std::size_t more) {
    terms += more;
    return exceeds(terms);
  };

  // Composite bodies: their tensors grow towards the base, and b_ii holds the terms of
  // composite[i]'s: the budget stops the derivation as soon as the closed form is certain to be
  // larger than `max_terms`. Each step towards the base multiplies the size by a growth factor
  // that itself grows: the next step is predicted by the last factor, so that the budget is not
  // overrun by one step that alone takes a minute (11 joints: composite 3 has 9 000 terms,
  // composite 2 80 000).
  std::size_t previous_size = 0;
  const std::vector<SpatialInertia> composite =
      composite_bodies(algebra, chain_, parameters_, CompositeParts::kAll,
                       [&](std::size_t k, const SpatialInertia& body) {
                         const std::size_t size = term_count(body);
                         if (over_budget(size)) return false;
                         if (k > 0 && previous_size > 0 && size > previous_size &&
                             exceeds(terms + size * size / previous_size))
                           return false;
                         previous_size = size;
                         return true;
                       });
  if (composite.empty() && n > 0) return false;

  std::vector<ex> b(n * n, 0);
  const bool within_budget = joint_space_inertia_terms(
      algebra, chain_, composite,
      [&](std::size_t j, std::size_t i, const ex& term, InertiaTerm kind) {
        ex& entry = b[tree_index(j, i)];
        entry = (entry + term).expand();
        // The rotors' terms are few and known small: the budget is on the links'.
        return kind != InertiaTerm::kLinks || !over_budget(term_count(entry));
      });
  if (!within_budget) return false;
  for (auto& e : b) e = trig_reduce(e, coupling_.tree());
  b_ = coupling_.trivial() ? std::move(b) : reduced_inertia(b);
  peak_terms_ = peak;
  return true;
}

std::vector<ex> JointSpaceDynamics::reduced_inertia(const std::vector<ex>& tree_upper) const {
  const size_t n = static_cast<size_t>(coupling_.tree().dof());
  std::vector<ex> full(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) full[i * n + j] = tree_upper[i <= j ? i * n + j : j * n + i];
  std::vector<ex> b = coupling_.congruence(full);
  for (ex& e : b) e = coupling_.reduced_expression(e);
  return b;
}

const ex& JointSpaceDynamics::inertia_derivative(int i, int j, int k) const {
  // Computed on first use: the expanded derivatives are only needed for small robots and tests.
  derive_inertia();
  if (db_.empty()) {
    const size_t n = static_cast<size_t>(n_);
    db_.assign(n * n * n, 0);
    for (int r = 0; r < n_; ++r)
      for (int c = r; c < n_; ++c)
        for (int q = 0; q < n_; ++q)
          db_[index(r, c) * n + static_cast<size_t>(q)] =
              trig_reduce(coupling_.reduced().diff_q(b_[index(r, c)], q), coupling_.reduced());
  }
  return db_[index(i, j) * static_cast<size_t>(n_) + static_cast<size_t>(k)];
}

ex JointSpaceDynamics::christoffel(int i, int j, int k) const {
  return ((inertia_derivative(i, j, k) + inertia_derivative(i, k, j) -
           inertia_derivative(j, k, i)) /
          2)
      .expand();
}

ex JointSpaceDynamics::coriolis(int i, int j) const {
  ex c = 0;
  // The Christoffel symbols are in normal form (c_i at most linear in every term), and so is any
  // linear combination of them: expanding is enough.
  for (int k = 0; k < n_; ++k) c += christoffel(i, j, k) * coupling_.reduced().joint(k).qd;
  return c.expand();
}

StraightLineProgram JointSpaceDynamics::coriolis_program() const {
  StraightLineProgram program;
  std::vector<ex> c(static_cast<size_t>(n_ * n_), 0);
  // Name each distinct derivative once; c_ijk then is a sum of three of them.
  auto d = [&](int i, int j, int k) { return program.define(inertia_derivative(i, j, k)); };
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) {
      ex cij = 0;
      for (int k = 0; k < n_; ++k) {
        const ex cijk = ((d(i, j, k) + d(i, k, j) - d(j, k, i)) / 2).expand();
        cij += cijk * coupling_.reduced().joint(k).qd;
      }
      c[static_cast<size_t>(i * n_ + j)] = cij.expand();
    }
  program.set_outputs(c);
  return program;
}

}  // namespace dyngen::symbolic
