#include "symbolic/recursive_dynamics.hpp"

#include <algorithm>

#include "model/joint_geometry.hpp"
#include "symbolic/composite_bodies.hpp"
#include "symbolic/dynamics.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/spatial_algebra.hpp"
#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

SpatialAlgebra named_algebra(StraightLineProgram& program) {
  return SpatialAlgebra([&program](const ex& e) { return program.define(e.expand()); });
}

}  // namespace

std::vector<ex> newton_euler(StraightLineProgram& program, const model::RobotModel& robot,
                             const SymbolTable& symbols, const DynamicParameters& parameters,
                             const std::vector<ex>& qd, const std::vector<ex>& qdd,
                             bool with_gravity) {
  const SpatialAlgebra algebra = named_algebra(program);
  const ChainGeometry chain = chain_geometry(robot, symbols, parameters, &algebra);
  const size_t n = static_cast<size_t>(robot.dof());

  // Forward pass. The base accelerates upwards at -g0 so that gravity acts on every body
  // (Siciliano et al., *Robotics*, Sec. 7.5.2: initial condition pdd_0 - g_0). Each link starts
  // from its parent's motion (the base's for a joint on the base).
  MotionVector base_velocity, base_acceleration;
  if (with_gravity) base_acceleration.linear = scale(-1, gravity_in_base(robot));
  std::vector<MotionVector> velocity(n), acceleration(n);
  std::vector<ForceVector> force(n);
  std::vector<ex> rotor_torque(n, 0);
  std::vector<ForceVector> rotor_moment(n);  // on the parent link from the rotor of joint i
  for (size_t i = 0; i < n; ++i) {
    const int parent = chain.parent[i];
    const MotionVector& velocity_parent =
        parent < 0 ? base_velocity : velocity[static_cast<size_t>(parent)];
    const MotionVector& acceleration_parent =
        parent < 0 ? base_acceleration : acceleration[static_cast<size_t>(parent)];
    if (const std::optional<Rotor>& rotor = chain.rotor[i]) {  // rotor.hpp
      rotor_torque[i] = program.define(rotor->joint_torque(acceleration_parent.angular, qdd[i]));
      if (parent >= 0)
        rotor_moment[i].moment =
            algebra.vec(rotor->moment_on_carrier(velocity_parent.angular, qd[i], qdd[i]));
    }
    const MotionVector s = chain.axis[i];
    const MotionVector vj = algebra.scale(qd[i], s);
    velocity[i] = algebra.add(algebra.motion_to_child(chain.transform[i], velocity_parent), vj);
    acceleration[i] =
        algebra.add(algebra.add(algebra.motion_to_child(chain.transform[i], acceleration_parent),
                                algebra.scale(qdd[i], s)),
                    algebra.cross_motion(velocity[i], vj));
    const SpatialInertia body = parameters.carried_body(static_cast<int>(i));
    force[i] = algebra.add(algebra.apply(body, acceleration[i]),
                           algebra.cross_force(velocity[i], algebra.apply(body, velocity[i])));
  }

  // Backward pass: tau_i = S_i . f_i, f_parent += X* f_i.
  std::vector<ex> tau(n, 0);
  for (size_t i = n; i-- > 0;) {
    for (size_t c = i + 1; c < n; ++c)
      if (chain.parent[c] == static_cast<int>(i) && chain.rotor[c])
        force[i] = algebra.add(force[i], rotor_moment[c]);
    tau[i] = program.define((algebra.dot(chain.axis[i], force[i]) + rotor_torque[i]).expand());
    if (const int parent = chain.parent[i]; parent >= 0)
      force[static_cast<size_t>(parent)] =
          algebra.add(force[static_cast<size_t>(parent)],
                      algebra.force_to_parent(chain.transform[i], force[i]));
  }
  return tau;
}

std::vector<ex> newton_euler_classical(StraightLineProgram& program, const model::RobotModel& robot,
                                       const SymbolTable& symbols,
                                       const DynamicParameters& parameters,
                                       const std::vector<ex>& qd, const std::vector<ex>& qdd,
                                       bool with_gravity) {
  const SpatialAlgebra algebra = named_algebra(program);
  const ChainGeometry chain = chain_geometry(robot, symbols, parameters, &algebra);
  const size_t n = static_cast<size_t>(robot.dof());
  auto name = [&](const ExVec3& v) { return algebra.vec(v); };

  // Forward recursion (7.107-7.110): omega, omegadot and the acceleration of the origin minus g.
  // omegadot x r + omega x (omega x r) = U r for every point r of a link, with
  // U = S(omegadot) + S(omega) S(omega) (Khalil and Dombre's "customized" Newton-Euler): U is
  // named once per link and serves the acceleration of the link origin, of the next joint origin
  // and the first-moment terms of the body force.
  auto rigid_acceleration_matrix = [&](const ExVec3& w, const ExVec3& wd) {
    ExMat3 ww;  // S(w) S(w) = w w^T - |w|^2 1
    for (int r = 0; r < 3; ++r)
      for (int c = r + 1; c < 3; ++c) ww[r][c] = ww[c][r] = program.define((w[r] * w[c]).expand());
    ExVec3 square;
    for (int r = 0; r < 3; ++r) square[r] = program.define((w[r] * w[r]).expand());
    for (int r = 0; r < 3; ++r) ww[r][r] = -(square[(r + 1) % 3] + square[(r + 2) % 3]);
    const ExMat3 s{ExVec3{0, -wd[2], wd[1]}, ExVec3{wd[2], 0, -wd[0]}, ExVec3{-wd[1], wd[0], 0}};
    ExMat3 u;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) u[r][c] = program.define((s[r][c] + ww[r][c]).expand());
    return u;
  };
  // Each link starts from its parent's motion (the base's, at rest, for a joint on the base).
  const ExVec3 base_omega{0, 0, 0}, base_omega_dot{0, 0, 0};
  const ExMat3 base_u{};
  const ExVec3 base_acc = with_gravity ? scale(-1, gravity_in_base(robot)) : ExVec3{0, 0, 0};
  std::vector<ExVec3> omegas(n), omega_dots(n), accs(n);
  std::vector<ExMat3> us(n);
  std::vector<ForceVector> body_force(n);
  std::vector<ex> rotor_torque(n, 0);
  std::vector<ExVec3> rotor_moment(n, ExVec3{0, 0, 0});
  for (size_t i = 0; i < n; ++i) {
    const int parent = chain.parent[i];
    const size_t p = static_cast<size_t>(std::max(parent, 0));
    const ExVec3& omega_parent = parent < 0 ? base_omega : omegas[p];
    const ExVec3& omega_dot_parent = parent < 0 ? base_omega_dot : omega_dots[p];
    const ExMat3& u_parent = parent < 0 ? base_u : us[p];
    const ExVec3& acc_parent = parent < 0 ? base_acc : accs[p];
    const model::Joint& joint = robot.joints[i];
    const model::JointGeometry g = model::joint_geometry(joint);
    const ExactTransform& a = chain.transform[i];
    if (const std::optional<Rotor>& rotor = chain.rotor[i]) {  // rotor.hpp
      rotor_torque[i] = program.define(rotor->joint_torque(omega_dot_parent, qdd[i]));
      if (parent >= 0)
        rotor_moment[i] = name(rotor->moment_on_carrier(omega_parent, qd[i], qdd[i]));
    }
    // The joint-frame origin is a point of link i-1 (the joint axis passes through it).
    ExVec3 acc_joint = acc_parent;
    if (!(g.pre.translation[0].is_zero() && g.pre.translation[1].is_zero() &&
          g.pre.translation[2].is_zero()))
      acc_joint = name(add(acc_parent, model::multiply(u_parent, g.pre.translation)));
    const ExMat3 et = transpose(a.rotation);
    const ExVec3 omega_p = name(model::multiply(et, omega_parent));
    const ExVec3 omega_dot_p = name(model::multiply(et, omega_dot_parent));
    // r: from the joint-frame origin to o_i, in frame i.
    ExVec3 omega = omega_p, omega_dot = omega_dot_p, acc = name(model::multiply(et, acc_joint)), r;
    if (joint.type == model::JointType::kRevolute) {
      const ExVec3 a_i = chain.axis[i].angular;
      r = model::multiply(transpose(g.post.rotation), g.post.translation);
      omega = name(add(omega_p, scale(qd[i], a_i)));
      omega_dot =
          name(add(add(omega_dot_p, scale(qdd[i], a_i)), scale(qd[i], cross(omega_p, a_i))));
    } else {
      const ExVec3 a_i = chain.axis[i].linear;
      r = name(model::multiply(et, sub(a.translation, g.pre.translation)));
      acc = name(add(add(acc, scale(qdd[i], a_i)), scale((2 * qd[i]).expand(), cross(omega, a_i))));
    }
    const ExMat3 u = rigid_acceleration_matrix(omega, omega_dot);
    if (!(r[0].is_zero() && r[1].is_zero() && r[2].is_zero()))
      acc = name(add(acc, model::multiply(u, r)));
    const RigidBodyInertia body = parameters.carried_body(static_cast<int>(i));
    const ExVec3& h = body.first_moment;
    ForceVector& f = body_force[i];
    f.force = name(add(scale(body.mass, acc), model::multiply(u, h)));
    f.moment = name(add(add(model::multiply(body.inertia, omega_dot),
                            cross(omega, name(model::multiply(body.inertia, omega)))),
                        cross(h, acc)));
    omegas[i] = omega;
    omega_dots[i] = omega_dot;
    us[i] = u;
    accs[i] = acc;
  }

  // Backward recursion (7.112-7.114).
  std::vector<ex> tau(n, 0);
  for (size_t i = n; i-- > 0;) {
    ForceVector& f = body_force[i];
    for (size_t c = i + 1; c < n; ++c) {
      if (chain.parent[c] != static_cast<int>(i)) continue;
      const ForceVector child = algebra.force_to_parent(chain.transform[c], body_force[c]);
      f.force = name(add(f.force, child.force));
      f.moment = name(add(add(f.moment, child.moment), rotor_moment[c]));
    }
    tau[i] = program.define((algebra.dot(chain.axis[i], f) + rotor_torque[i]).expand());
  }
  return tau;
}

std::vector<ex> composite_gravity(StraightLineProgram& program, const model::RobotModel& robot,
                                  const SymbolTable& symbols, const DynamicParameters& parameters) {
  const SpatialAlgebra algebra = named_algebra(program);
  const ChainGeometry chain = chain_geometry(robot, symbols, parameters, &algebra);
  // Only the masses and first moments are used. The tensors' intermediates are dead code, never
  // emitted, but they are numbered: without them the emitted temporaries would be renumbered
  // and every generated header would change for nothing.
  const std::vector<SpatialInertia> composite = composite_bodies(algebra, chain, parameters);
  std::vector<ex> g = composite_gravity_torques(algebra, chain, composite, gravity_in_base(robot));
  for (ex& torque : g) torque = program.define(torque.expand());
  return g;
}

std::vector<ex> composite_rigid_body(StraightLineProgram& program, const model::RobotModel& robot,
                                     const SymbolTable& symbols,
                                     const DynamicParameters& parameters) {
  const SpatialAlgebra algebra = named_algebra(program);
  const ChainGeometry chain = chain_geometry(robot, symbols, parameters, &algebra);
  const size_t n = static_cast<size_t>(robot.dof());
  const std::vector<SpatialInertia> composite = composite_bodies(algebra, chain, parameters);
  std::vector<ex> b(n * n, 0);
  joint_space_inertia_terms(algebra, chain, composite,
                            [&](std::size_t j, std::size_t i, const ex& term, InertiaTerm) {
                              b[j * n + i] = (b[j * n + i] + term).expand();
                              return true;
                            });
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) {
      b[i * n + j] = program.define(b[i * n + j]);
      b[j * n + i] = b[i * n + j];
    }
  return b;
}

std::vector<ex> christoffel_coriolis(StraightLineProgram& program, const model::RobotModel& robot,
                                     const SymbolTable& symbols,
                                     const DynamicParameters& parameters) {
  const size_t n = static_cast<size_t>(robot.dof());
  const std::vector<ex> b = composite_rigid_body(program, robot, symbols, parameters);
  std::vector<ex> b_qd(n, 0);
  for (size_t i = 0; i < n; ++i) {
    ex sum = 0;
    for (size_t j = 0; j < n; ++j) sum += b[i * n + j] * symbols.joint(static_cast<int>(j)).qd;
    b_qd[i] = program.define(sum.expand());
  }
  ProgramDifferentiator time(program, time_seeds(symbols));
  std::vector<ex> m(n * n, 0);  // M_ij = d (B qd)_i / d q_j
  for (size_t j = 0; j < n; ++j) {
    ProgramDifferentiator partial(program, partial_seeds(symbols, static_cast<int>(j)));
    for (size_t i = 0; i < n; ++i) m[i * n + j] = partial.derivative(b_qd[i]);
  }
  std::vector<ex> c(n * n, 0);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const ex bdot = time.derivative(b[i * n + j]);
      c[i * n + j] = program.define(((bdot + m[i * n + j] - m[j * n + i]) / 2).expand());
    }
  return c;
}

std::vector<ex> christoffel_symbols(StraightLineProgram& program, const model::RobotModel& robot,
                                    const SymbolTable& symbols,
                                    const DynamicParameters& parameters) {
  const size_t n = static_cast<size_t>(robot.dof());
  const std::vector<ex> b = composite_rigid_body(program, robot, symbols, parameters);
  std::vector<ex> db(n * n * n, 0);  // db[(i n + j) n + k] = d b_ij / d q_k
  for (size_t k = 0; k < n; ++k) {
    ProgramDifferentiator partial(program, partial_seeds(symbols, static_cast<int>(k)));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i; j < n; ++j)
        db[(i * n + j) * n + k] = db[(j * n + i) * n + k] = partial.derivative(b[i * n + j]);
  }
  std::vector<ex> c(n * n * n, 0);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      for (size_t k = j; k < n; ++k) {
        const ex value = program.define(
            ((db[(i * n + j) * n + k] + db[(i * n + k) * n + j] - db[(j * n + k) * n + i]) / 2)
                .expand());
        c[(i * n + j) * n + k] = c[(i * n + k) * n + j] = value;
      }
  return c;
}

}  // namespace dyngen::symbolic
