#include "symbolic/dynamics.hpp"

#include "model/joint_geometry.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/spatial_algebra.hpp"
#include "symbolic/trig_reduce.hpp"
#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;
using model::ExVec3;

JointSpaceDynamics::JointSpaceDynamics(const model::RobotModel& robot, const SymbolTable& symbols,
                                       const DynamicParameters& parameters)
    : symbols_(symbols), n_(robot.dof()) {
  const size_t n = static_cast<size_t>(n_);
  // The closed forms: every intermediate result is reduced to the trigonometric normal form.
  const SpatialAlgebra algebra([&symbols](const ex& e) { return trig_reduce(e, symbols); });
  std::vector<ExactTransform> a(n);
  std::vector<MotionVector> s(n);
  for (size_t i = 0; i < n; ++i) {
    a[i] = link_transform(robot.joints[i], symbols.joint(static_cast<int>(i)));
    const MotionAxis axis = motion_axis_in_link(robot.joints[i]);
    s[i] = {axis.angular, axis.linear};
  }

  // Composite bodies: composite[i] = links i..n (with the rotors they carry) in frame i.
  std::vector<RigidBodyInertia> composite(n);
  for (size_t k = n; k-- > 0;) {
    composite[k] = parameters.carried_body(static_cast<int>(k));
    if (k + 1 < n)
      composite[k] =
          algebra.add(composite[k], algebra.inertia_to_parent(a[k + 1], composite[k + 1]));
  }

  // CRBA: F = I^c_i S_i is the momentum of the composite moving with joint i alone; its power on
  // S_j (after carrying it down to frame j) is b_ij.
  b_.assign(n * n, 0);
  for (size_t i = 0; i < n; ++i) {
    ForceVector f = algebra.apply(composite[i], s[i]);
    for (size_t j = i + 1; j-- > 0;) {
      b_[index(static_cast<int>(j), static_cast<int>(i))] =
          (b_[index(static_cast<int>(j), static_cast<int>(i))] + algebra.dot(s[j], f)).expand();
      if (j > 0) f = algebra.force_to_parent(a[j], f);
    }
  }

  // Rotor spin (seed 000, kinetic energy of rotor i): k_r qd_i I_m z_m^T omega_{i-1} couples
  // joint i with every joint below it, and 1/2 k_r^2 I_m qd_i^2 adds to b_ii.
  for (size_t i = 0; i < n; ++i) {
    const model::Joint& joint = robot.joints[i];
    if (!joint.motor) continue;
    const ex k = joint.motor->gear_ratio, im = parameters.rotor_inertia(static_cast<int>(i));
    b_[index(static_cast<int>(i), static_cast<int>(i))] += (k * k * im).expand();
    if (i == 0) continue;
    ForceVector spin;
    spin.moment = scale((k * im).expand(), model::motor_axis_in_parent(joint));
    for (size_t j = i; j-- > 0;) {
      const size_t ij = index(static_cast<int>(j), static_cast<int>(i));
      b_[ij] = (b_[ij] + algebra.dot(s[j], spin)).expand();
      if (j > 0) spin = algebra.force_to_parent(a[j], spin);
    }
  }
  for (auto& e : b_) e = trig_reduce(e, symbols);

  // Gravity: g_i = -S_i . (gravity wrench on the composite i..n about o_i), g^i = E_i^T g^{i-1}.
  g_.assign(n, 0);
  ExVec3 gravity_in_link = robot.gravity;
  potential_ = 0;
  for (size_t i = 0; i < n; ++i) {
    gravity_in_link = model::multiply(transpose(a[i].rotation), gravity_in_link);
    for (auto& e : gravity_in_link) e = trig_reduce(e, symbols);
    const RigidBodyInertia& c = composite[i];
    ForceVector w;
    w.force = scale(c.mass, gravity_in_link);
    w.moment = cross(c.first_moment, gravity_in_link);
    g_[i] = trig_reduce(-algebra.dot(s[i], w), symbols);
  }
  // U = -g0^T (sum of first moments in the base frame) = -g0^T (E_1 h_1 + m_1 p_1) of composite 1.
  if (n > 0) {
    const ExVec3 h0 = add(model::multiply(a[0].rotation, composite[0].first_moment),
                          scale(composite[0].mass, a[0].translation));
    potential_ = trig_reduce(-dot(robot.gravity, h0), symbols);
    // The rotor of joint 1 sits on the base: a constant, kept so that U is the total potential.
    if (robot.joints[0].motor)
      potential_ -= robot.joints[0].motor->mass *
                    dot(robot.gravity, model::motor_position_in_parent(robot.joints[0]));
  }
}

const ex& JointSpaceDynamics::inertia_derivative(int i, int j, int k) const {
  // Computed on first use: the expanded derivatives are only needed for small robots and tests.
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
