#include "dyngen/rnea.hpp"

#include "dyngen/kinematics.hpp"
#include "dyngen/parameters.hpp"

// Where this departs from the book's standard-DH recursion (Siciliano et al., *Robotics*,
// Sec. 7.5.2, eqs. (7.107)-(7.114)), and why (see the comments at each equation):
//  * z_0, the joint axis in frame i-1, becomes R_pre axis; in frame i it is the constant
//    R_post^T axis.
//  * (7.109), revolute: the book rotates link i about o_{i-1}, which for standard DH lies on the
//    joint axis. With pre != I (modified DH, URDF-style joints) the axis passes through the
//    joint-frame origin o_J = o_{i-1} + pre_origin, a point fixed in link i-1; the acceleration
//    of o_J is propagated first, then o_i is rotated about o_J.
//  * (7.114), revolute: mu_i (about o_{i-1}, as in the book) is moved to o_J before projecting on
//    the axis.
//  * The body of (7.110)-(7.113) is kept in first-moment form (m_i r_{i,Ci} and the inertia about
//    o_i), equivalent to the book's COM form but defined for a massless body.
//  * The terminal wrench is the tool's, moved from the tool origin to o_n.

namespace dyngen {

namespace detail {

void newton_euler_forward(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& qd,
                          const Eigen::Ref<const Eigen::VectorXd>& qdd,
                          const Eigen::Vector3d& base_acceleration,
                          std::vector<NewtonEulerLink>& links) {
  const int n = chain.dof();
  links.resize(n);
  // Initial conditions: omega_0 = omegadot_0 = 0 and pdd_0 - g_0 (Sec. 7.5.2).
  Eigen::Vector3d omega_parent = Eigen::Vector3d::Zero();      // omega_{i-1}^{i-1}
  Eigen::Vector3d omega_dot_parent = Eigen::Vector3d::Zero();  // omegadot_{i-1}^{i-1}
  Eigen::Vector3d acc_parent = base_acceleration;              // pdd_{i-1}^{i-1} - g_0^{i-1}

  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints[i];
    NewtonEulerLink& link = links[i];
    const Eigen::Isometry3d transform = joint_transform(joint, q[i]);
    const Eigen::Matrix3d rotation = transform.linear();  // R_i^{i-1}
    const Eigen::Matrix3d rotation_t = rotation.transpose();
    const Eigen::Vector3d pre_origin = joint.pre.translation();  // o_{i-1} -> joint origin

    // The book's z_0 (joint i axis in frame i-1, standard DH) becomes R_pre axis; in frame i it
    // is R_i^{i-1T} R_pre axis = R_post^T axis for both joint kinds (Rot(axis, q) fixes axis).
    const Eigen::Vector3d axis_parent = joint.pre.linear() * joint.axis;
    link.rotation = rotation;
    link.axis = joint.post.linear().transpose() * joint.axis;
    link.r_parent = rotation_t * transform.translation();
    link.r_joint_origin = rotation_t * pre_origin;

    // (7.111) rotor i, on link i-1: omegadot_mi = omegadot_{i-1} + k_ri qdd_i z_mi
    //         + k_ri qd_i omega_{i-1} x z_mi (frame i-1); (7.114) its share k_ri I_mi
    //         omegadot_mi^T z_mi of tau_i. (The last term of (7.111) is orthogonal to z_mi and so
    //         never reaches tau_i; it is kept to mirror the book.)
    const RotorParameters& rotor = joint.rotor;
    if (rotor.gear_ratio != 0.0 && rotor.inertia != 0.0) {
      const Eigen::Vector3d rotor_omega_dot =
          omega_dot_parent + rotor.gear_ratio * qdd[i] * rotor.axis +
          rotor.gear_ratio * qd[i] * omega_parent.cross(rotor.axis);
      link.rotor_torque = rotor.gear_ratio * rotor.inertia * rotor_omega_dot.dot(rotor.axis);
    } else {
      link.rotor_torque = 0.0;
    }

    const Eigen::Vector3d omega_parent_i = rotation_t * omega_parent;
    const Eigen::Vector3d omega_dot_parent_i = rotation_t * omega_dot_parent;
    if (joint.kind == JointKind::kRevolute) {
      // (7.107) omega_i = R^T (omega_{i-1} + qd_i z_0);
      // (7.108) omegadot_i = R^T (omegadot_{i-1} + qdd_i z_0 + qd_i omega_{i-1} x z_0).
      link.omega = omega_parent_i + qd[i] * link.axis;
      link.omega_dot =
          omega_dot_parent_i + qdd[i] * link.axis + qd[i] * omega_parent_i.cross(link.axis);
      // (7.109), revolute. The book's form R^T pdd_{i-1} + omegadot_i x r_{i-1,i} + omega_i x
      // (omega_i x r_{i-1,i}) uses that o_{i-1} lies on the joint axis (standard DH). In general
      // the point of link i-1 that stays on the axis is the joint-frame origin o_J = o_{i-1} +
      // pre_origin: first its acceleration as a point of link i-1,
      //   pdd_J = pdd_{i-1} + omegadot_{i-1} x r_{i-1,J} + omega_{i-1} x (omega_{i-1} x r_{i-1,J}),
      // then o_i as a point of link i rotating about o_J, with r_{J,i} = o_i - o_J, which in frame
      // i is the constant R_post^T p_post. For pre = I this is exactly the book's equation.
      const Eigen::Vector3d acc_joint_origin = acc_parent + omega_dot_parent.cross(pre_origin) +
                                               omega_parent.cross(omega_parent.cross(pre_origin));
      const Eigen::Vector3d r_joint_to_link =
          joint.post.linear().transpose() * joint.post.translation();
      link.acceleration = rotation_t * acc_joint_origin + link.omega_dot.cross(r_joint_to_link) +
                          link.omega.cross(link.omega.cross(r_joint_to_link));
    } else {
      // (7.107), (7.108), prismatic: omega_i = R^T omega_{i-1}, omegadot_i = R^T omegadot_{i-1}.
      link.omega = omega_parent_i;
      link.omega_dot = omega_dot_parent_i;
      // (7.109), prismatic, with z_0 -> z = R_pre axis (any direction; a translation has no
      // "point on the axis", so pre_origin needs no special treatment): o_i = o_{i-1} + r_{i-1,i}
      // with r_{i-1,i} = pre_origin + R_pre (axis q_i + p_post), constant in link i-1 but for the
      // sliding q_i z. Differentiating twice in the base frame (omega_i = omega_{i-1}):
      //   pdd_i = pdd_{i-1} + qdd_i z + 2 qd_i omega_i x z              (Coriolis)
      //           + omegadot_i x r_{i-1,i} + omega_i x (omega_i x r_{i-1,i}),
      // the book's equation, now with the full r_{i-1,i} and z in frame i = R_post^T axis.
      link.acceleration = rotation_t * (acc_parent + qdd[i] * axis_parent) +
                          2.0 * qd[i] * link.omega.cross(link.axis) +
                          link.omega_dot.cross(link.r_parent) +
                          link.omega.cross(link.omega.cross(link.r_parent));
    }

    omega_parent = link.omega;
    omega_dot_parent = link.omega_dot;
    acc_parent = link.acceleration;
  }
}

void newton_euler_backward(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                           const Eigen::Ref<const Eigen::VectorXd>& qdd,
                           const std::vector<NewtonEulerLink>& links,
                           const Eigen::Vector3d& terminal_force,
                           const Eigen::Vector3d& terminal_moment,
                           Eigen::Ref<Eigen::VectorXd> tau) {
  const int n = chain.dof();
  // R_{i+1}^i f_{i+1}^{i+1} and R_{i+1}^i mu_{i+1}^{i+1}, the latter about o_i: the wrench link
  // i exerts on link i+1 (on the environment for i = n), in frame i.
  Eigen::Vector3d force_child = terminal_force;
  Eigen::Vector3d moment_child = terminal_moment;

  for (int i = n - 1; i >= 0; --i) {
    const ChainJoint& joint = chain.joints[i];
    const NewtonEulerLink& link = links[i];
    const bool has_next = i + 1 < n;
    const RotorParameters* next_rotor = has_next ? &chain.joints[i + 1].rotor : nullptr;
    const BodyInertia body = carried_body(chain, i);

    // Inertial force and moment (about o_i) of the body, from (7.110) multiplied by m_i:
    //   m_i pdd_Ci = m_i pdd_i + omegadot_i x m_i r_{i,Ci} + omega_i x (omega_i x m_i r_{i,Ci}),
    //   bar I_i omegadot_i + omega_i x (bar I_i omega_i) + r_{i,Ci} x m_i pdd_Ci
    //     = hat I_i omegadot_i + omega_i x (hat I_i omega_i) + m_i r_{i,Ci} x pdd_i.
    const Eigen::Vector3d& w = link.omega;
    const Eigen::Vector3d& dw = link.omega_dot;
    const Eigen::Vector3d body_force = body.mass * link.acceleration + dw.cross(body.first_moment) +
                                       w.cross(w.cross(body.first_moment));
    Eigen::Vector3d body_moment = body.inertia_origin * dw + w.cross(body.inertia_origin * w) +
                                  body.first_moment.cross(link.acceleration);
    // (7.113), last line: the spin of rotor i+1 relative to link i,
    //   k_{r,i+1} qdd_{i+1} I_{m,i+1} z_{m,i+1} + k_{r,i+1} qd_{i+1} I_{m,i+1} omega_i x z_{m,i+1}.
    if (next_rotor != nullptr && next_rotor->gear_ratio != 0.0 && next_rotor->inertia != 0.0) {
      const double spin = next_rotor->gear_ratio * next_rotor->inertia;
      body_moment += spin * (qdd[i + 1] * next_rotor->axis + qd[i + 1] * w.cross(next_rotor->axis));
    }

    // (7.112) f_i = R_{i+1}^i f_{i+1} + m_i pdd_Ci.
    const Eigen::Vector3d force = force_child + body_force;
    // (7.113) mu_i (about o_{i-1}) = -f_i x (r_{i-1,i} + r_{i,Ci}) + R mu_{i+1}
    //   + R f_{i+1} x r_{i,Ci} + bar I_i omegadot_i + omega_i x (bar I_i omega_i) + spin terms;
    // by (7.112), -f_i x r_{i,Ci} + R f_{i+1} x r_{i,Ci} = r_{i,Ci} x m_i pdd_Ci, so this is
    //   mu_i = R mu_{i+1} + r_{i-1,i} x f_i + (body moment about o_i) + spin terms.
    const Eigen::Vector3d moment = moment_child + link.r_parent.cross(force) + body_moment;

    // (7.114) tau_i = f_i^T z (prismatic) or mu_i^T z (revolute), + k_ri I_mi omegadot_mi^T z_mi.
    // Generalisation: the book's mu_i is about o_{i-1}, which lies on the axis of joint i only for
    // standard DH; the torque about the axis needs the moment about a point on it, the joint-frame
    // origin o_J: mu_i - r_{i-1,J} x f_i.
    const double joint_load = joint.kind == JointKind::kRevolute
                                  ? link.axis.dot(moment - link.r_joint_origin.cross(force))
                                  : link.axis.dot(force);
    tau[i] = joint_load + link.rotor_torque;

    force_child = link.rotation * force;
    moment_child = link.rotation * moment;
  }
}

void add_friction(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                  Eigen::Ref<Eigen::VectorXd> tau) {
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    // tau_f = F_v qd + f_s(qd) (Sec. 7.1.3), f_s with its own value for
    // each sign of qd and none at rest.
    const double coulomb =
        qd[i] > 0.0 ? joint.coulomb_positive : (qd[i] < 0.0 ? joint.coulomb_negative : 0.0);
    tau[i] += joint.viscous * qd[i] + coulomb;
  }
}

}  // namespace detail

Eigen::VectorXd inverse_dynamics(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                 const InverseDynamicsOptions& options) {
  detail::check_size(chain, q, "q");
  detail::check_size(chain, qd, "qd");
  detail::check_size(chain, qdd, "qdd");
  const int n = chain.dof();
  std::vector<detail::NewtonEulerLink> links;
  const Eigen::Vector3d base_acceleration =
      options.include_gravity ? Eigen::Vector3d(-chain.gravity) : Eigen::Vector3d::Zero();
  detail::newton_euler_forward(chain, q, qd, qdd, base_acceleration, links);

  // Terminal condition [f_{n+1}; mu_{n+1}]: h_e in frame n, the moment moved from the tool origin
  // p_t to o_n: mu_{n+1} = mu_e + p_t x f_e.
  Eigen::Vector3d force = options.tool_wrench.head<3>();
  Eigen::Vector3d moment = options.tool_wrench.tail<3>();
  if (!options.tool_wrench.isZero(0.0) && n > 0) {
    Eigen::Matrix3d to_last_link;  // frame of tool_wrench -> frame n
    if (options.wrench_frame == WrenchFrame::kTool) {
      to_last_link = chain.tool.linear();
    } else {
      Eigen::Matrix3d base_from_last = Eigen::Matrix3d::Identity();  // R_0^n
      for (const detail::NewtonEulerLink& link : links)
        base_from_last = base_from_last * link.rotation;
      to_last_link = base_from_last.transpose();
    }
    force = to_last_link * force;
    moment = to_last_link * moment + chain.tool.translation().cross(force);
  }

  Eigen::VectorXd tau(n);
  detail::newton_euler_backward(chain, qd, qdd, links, force, moment, tau);
  if (options.include_friction) detail::add_friction(chain, qd, tau);
  return tau;
}

Eigen::MatrixXd mass_matrix(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_size(chain, q, "q");
  const int n = chain.dof();
  Eigen::MatrixXd b(n, n);
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(n);
  std::vector<detail::NewtonEulerLink> links;
  links.reserve(n);
  for (int i = 0; i < n; ++i) {
    qdd[i] = 1.0;
    detail::newton_euler_forward(chain, q, qd, qdd, Eigen::Vector3d::Zero(), links);
    detail::newton_euler_backward(chain, qd, qdd, links, Eigen::Vector3d::Zero(),
                                  Eigen::Vector3d::Zero(), b.col(i));
    qdd[i] = 0.0;
  }
  return b;
}

Eigen::VectorXd nonlinear_effects(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd) {
  detail::check_size(chain, q, "q");
  detail::check_size(chain, qd, "qd");
  InverseDynamicsOptions options;
  options.include_friction = false;
  return inverse_dynamics(chain, q, qd, Eigen::VectorXd::Zero(chain.dof()), options);
}

Eigen::VectorXd gravity_torque(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_size(chain, q, "q");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(chain.dof());
  InverseDynamicsOptions options;
  options.include_friction = false;
  return inverse_dynamics(chain, q, zero, zero, options);
}

Eigen::VectorXd friction_torque(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd) {
  detail::check_size(chain, qd, "qd");
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(chain.dof());
  detail::add_friction(chain, qd, tau);
  return tau;
}

}  // namespace dyngen
