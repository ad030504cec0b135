#include "symbolic/dynamics.hpp"

#include <algorithm>

#include "model/joint_geometry.hpp"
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

JointSpaceDynamics::JointSpaceDynamics(const model::RobotModel& robot, const SymbolTable& symbols,
                                       const DynamicParameters& parameters)
    : joints_(robot.joints), symbols_(symbols), parameters_(parameters), n_(robot.dof()) {
  const size_t n = static_cast<size_t>(n_);
  for (size_t i = 0; i < n; ++i) {
    a_.push_back(link_transform(robot.joints[i], symbols.joint(static_cast<int>(i))));
    const MotionAxis axis = motion_axis_in_link(robot.joints[i]);
    s_.push_back({axis.angular, axis.linear});
  }
  const auto reduce = [&symbols](const ex& e) { return trig_reduce(e, symbols); };

  // Composite masses and first moments (links i..n with the rotors they carry, in frame i):
  // h' = E h + m p, as in SpatialAlgebra::inertia_to_parent without the inertia tensor, which
  // gravity does not need and which is what grows with the number of joints.
  std::vector<ex> mass(n);
  std::vector<ExVec3> first_moment(n);
  for (size_t k = n; k-- > 0;) {
    const RigidBodyInertia& carried = parameters.carried_body(static_cast<int>(k));
    mass[k] = carried.mass;
    first_moment[k] = carried.first_moment;
    if (k + 1 == n) continue;
    mass[k] = (mass[k] + mass[k + 1]).expand();
    const ExVec3 moved = add(model::multiply(a_[k + 1].rotation, first_moment[k + 1]),
                             scale(mass[k + 1], a_[k + 1].translation));
    for (int c = 0; c < 3; ++c)
      first_moment[k][static_cast<size_t>(c)] = reduce(
          (first_moment[k][static_cast<size_t>(c)] + moved[static_cast<size_t>(c)]).expand());
  }

  // Gravity: g_i = -S_i . (gravity wrench on the composite i..n about o_i), g^i = E_i^T g^{i-1}.
  const SpatialAlgebra algebra(reduce);
  g_.assign(n, 0);
  ExVec3 gravity_in_link = robot.gravity;
  potential_ = 0;
  for (size_t i = 0; i < n; ++i) {
    gravity_in_link = model::multiply(transpose(a_[i].rotation), gravity_in_link);
    for (auto& e : gravity_in_link) e = reduce(e);
    ForceVector w;
    w.force = scale(mass[i], gravity_in_link);
    w.moment = cross(first_moment[i], gravity_in_link);
    g_[i] = reduce(-algebra.dot(s_[i], w));
  }
  // U = -g0^T (sum of first moments in the base frame) = -g0^T (E_1 h_1 + m_1 p_1) of composite 1.
  if (n > 0) {
    const ExVec3 h0 =
        add(model::multiply(a_[0].rotation, first_moment[0]), scale(mass[0], a_[0].translation));
    potential_ = reduce(-dot(robot.gravity, h0));
    // The rotor of joint 1 sits on the base: a constant, kept so that U is the total potential.
    if (robot.joints[0].motor)
      potential_ -= robot.joints[0].motor->mass *
                    dot(robot.gravity, model::motor_position_in_parent(robot.joints[0]));
  }
}

bool JointSpaceDynamics::derive_inertia(std::optional<std::size_t> max_terms) const {
  // Derived already (with no budget or a larger one): the answer a derivation with this budget
  // would have given, so that it does not depend on which caller derived B first.
  if (!b_.empty()) return !max_terms || peak_terms_ <= *max_terms;
  const size_t n = static_cast<size_t>(n_);
  // The closed forms: every intermediate result is reduced to the trigonometric normal form.
  const SpatialAlgebra algebra([this](const ex& e) { return trig_reduce(e, symbols_); });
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

  // Composite bodies: composite[i] = links i..n (with the rotors they carry) in frame i. Their
  // tensors grow towards the base, and b_ii holds the terms of composite[i]'s: the budget stops
  // the derivation as soon as the closed form is certain to be larger than `max_terms`.
  // Each step towards the base multiplies the size by a growth factor that itself grows: the
  // next step is predicted by the last factor, so that the budget is not overrun by one step
  // that alone takes a minute (11 joints: composite 3 has 9 000 terms, composite 2 80 000).
  std::vector<RigidBodyInertia> composite(n);
  std::size_t previous_size = 0;
  for (size_t k = n; k-- > 0;) {
    composite[k] = parameters_.carried_body(static_cast<int>(k));
    if (k + 1 < n)
      composite[k] =
          algebra.add(composite[k], algebra.inertia_to_parent(a_[k + 1], composite[k + 1]));
    const std::size_t size = term_count(composite[k]);
    if (over_budget(size)) return false;
    if (k > 0 && previous_size > 0 && size > previous_size &&
        exceeds(terms + size * size / previous_size))
      return false;
    previous_size = size;
  }

  // CRBA: F = I^c_i S_i is the momentum of the composite moving with joint i alone; its power on
  // S_j (after carrying it down to frame j) is b_ij.
  std::vector<ex> b(n * n, 0);
  for (size_t i = 0; i < n; ++i) {
    ForceVector f = algebra.apply(composite[i], s_[i]);
    for (size_t j = i + 1; j-- > 0;) {
      const size_t ji = index(static_cast<int>(j), static_cast<int>(i));
      b[ji] = (b[ji] + algebra.dot(s_[j], f)).expand();
      if (over_budget(term_count(b[ji]))) return false;
      if (j > 0) f = algebra.force_to_parent(a_[j], f);
    }
  }

  // Rotor spin (Siciliano et al., Sec. 7.1.1, kinetic energy of rotor i): k_r qd_i I_m z_m^T
  // omega_{i-1} couples joint i with every joint below it, and 1/2 k_r^2 I_m qd_i^2 adds to b_ii.
  for (size_t i = 0; i < n; ++i) {
    const model::Joint& joint = joints_[i];
    if (!joint.motor) continue;
    const ex k = joint.motor->gear_ratio, im = parameters_.rotor_inertia(static_cast<int>(i));
    b[index(static_cast<int>(i), static_cast<int>(i))] += (k * k * im).expand();
    if (i == 0) continue;
    ForceVector spin;
    spin.moment = scale((k * im).expand(), model::motor_axis_in_parent(joint));
    for (size_t j = i; j-- > 0;) {
      const size_t ji = index(static_cast<int>(j), static_cast<int>(i));
      b[ji] = (b[ji] + algebra.dot(s_[j], spin)).expand();
      if (j > 0) spin = algebra.force_to_parent(a_[j], spin);
    }
  }
  for (auto& e : b) e = trig_reduce(e, symbols_);
  b_ = std::move(b);
  peak_terms_ = peak;
  return true;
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
              trig_reduce(symbols_.diff_q(b_[index(r, c)], q), symbols_);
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
  for (int k = 0; k < n_; ++k) c += christoffel(i, j, k) * symbols_.joint(k).qd;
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
        cij += cijk * symbols_.joint(k).qd;
      }
      c[static_cast<size_t>(i * n_ + j)] = cij.expand();
    }
  program.set_outputs(c);
  return program;
}

}  // namespace dyngen::symbolic
