#include "dyngen/rnea.hpp"

#include "dyngen/kinematics.hpp"
#include "dyngen/parameters.hpp"

// Where this departs from the book's standard-DH recursion (Siciliano et al., *Robotics*,
// Sec. 7.5.2, eqs. (7.107)-(7.114)), and why (see the comments at each equation):
//  * A tree: "i-1" below is the parent link of joint i, link parent(i) (the base for kBaseLink);
//    the forward recursion reads the parent's values, the backward one adds each link's force
//    and moment (and the spin terms of the rotors it carries) into its parent's. A serial chain
//    gives the book's recursion, operation for operation.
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
//  * The terminal wrenches: the tool's, moved from the tool origin to the origin of the last
//    joint's link, and those of the named frames, each moved to the origin of its link.
//  * Gravity is given in the world frame; the base frame, where the recursion starts, sees
//    R_base^T g_0.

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
  const Eigen::Vector3d base_at_rest = Eigen::Vector3d::Zero();

  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints[i];
    NewtonEulerLink& link = links[i];
    const int parent = chain.parent(i);
    // omega_{i-1}^{i-1}, omegadot_{i-1}^{i-1}, pdd_{i-1}^{i-1} - g_0^{i-1}: the parent link's.
    const Eigen::Vector3d& omega_parent = parent < 0 ? base_at_rest : links[parent].omega;
    const Eigen::Vector3d& omega_dot_parent = parent < 0 ? base_at_rest : links[parent].omega_dot;
    const Eigen::Vector3d& acc_parent = parent < 0 ? base_acceleration : links[parent].acceleration;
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
    if (rotor.reflected_only) {  // k_r^2 I_m qdd_i alone
      link.rotor_torque = rotor.gear_ratio * rotor.gear_ratio * rotor.inertia * qdd[i];
    } else if (rotor.gear_ratio != 0.0 && rotor.inertia != 0.0) {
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
  }
}

void newton_euler_backward(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                           const Eigen::Ref<const Eigen::VectorXd>& qdd,
                           const std::vector<NewtonEulerLink>& links,
                           const std::vector<LinkWrench>& external,
                           Eigen::Ref<Eigen::VectorXd> tau) {
  const int n = chain.dof();
  // Per link i, in frame i: sum_c R_c^i f_c^c and sum_c R_c^i mu_c^c over its children c (the
  // latter about o_i), the wrench link i exerts on the links it carries (link i+1 of a serial
  // chain: the book's R_{i+1}^i f_{i+1}^{i+1}, R_{i+1}^i mu_{i+1}^{i+1}), plus what it exerts on
  // the environment.
  std::vector<LinkWrench> carried = external.empty() ? std::vector<LinkWrench>(n) : external;
  // Per link i: the spin terms of the rotors it carries, (7.113), last line.
  std::vector<Eigen::Vector3d> spin_moment(n, Eigen::Vector3d::Zero());

  for (int i = n - 1; i >= 0; --i) {
    const ChainJoint& joint = chain.joints[i];
    const NewtonEulerLink& link = links[i];
    const int parent = chain.parent(i);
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
    body_moment += spin_moment[i];

    // (7.113), last line, for rotor i on link i-1 (added to that link's body): its spin relative
    // to link i-1, k_ri qdd_i I_mi z_mi + k_ri qd_i I_mi omega_{i-1} x z_mi (frame i-1). A rotor
    // on the base only spins: its torque is all in (7.114).
    const RotorParameters& rotor = joint.rotor;
    if (parent >= 0 && !rotor.reflected_only && rotor.gear_ratio != 0.0 && rotor.inertia != 0.0) {
      const double spin = rotor.gear_ratio * rotor.inertia;
      spin_moment[parent] +=
          spin * (qdd[i] * rotor.axis + qd[i] * links[parent].omega.cross(rotor.axis));
    }

    // (7.112) f_i = R_{i+1}^i f_{i+1} + m_i pdd_Ci (summed over the children).
    const Eigen::Vector3d force = carried[i].force + body_force;
    // (7.113) mu_i (about o_{i-1}) = -f_i x (r_{i-1,i} + r_{i,Ci}) + R mu_{i+1}
    //   + R f_{i+1} x r_{i,Ci} + bar I_i omegadot_i + omega_i x (bar I_i omega_i) + spin terms;
    // by (7.112), -f_i x r_{i,Ci} + R f_{i+1} x r_{i,Ci} = r_{i,Ci} x m_i pdd_Ci, so this is
    //   mu_i = R mu_{i+1} + r_{i-1,i} x f_i + (body moment about o_i) + spin terms.
    const Eigen::Vector3d moment = carried[i].moment + link.r_parent.cross(force) + body_moment;

    // (7.114) tau_i = f_i^T z (prismatic) or mu_i^T z (revolute), + k_ri I_mi omegadot_mi^T z_mi.
    // Generalisation: the book's mu_i is about o_{i-1}, which lies on the axis of joint i only for
    // standard DH; the torque about the axis needs the moment about a point on it, the joint-frame
    // origin o_J: mu_i - r_{i-1,J} x f_i.
    const double joint_load = joint.kind == JointKind::kRevolute
                                  ? link.axis.dot(moment - link.r_joint_origin.cross(force))
                                  : link.axis.dot(force);
    tau[i] = joint_load + link.rotor_torque;

    // Link i-1 exerts f_i, mu_i on link i: into its sum, in frame i-1 (the base takes the rest).
    if (parent >= 0) {
      carried[parent].force += link.rotation * force;
      carried[parent].moment += link.rotation * moment;
    }
  }
}

void add_friction(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                  Eigen::Ref<Eigen::VectorXd> tau) {
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    // tau_f = F_v qd + f_s(qd) (Sec. 7.1.3), f_s with its own value for
    // each sign of qd and none at rest.
    const double coulomb =
        joint.smooth_coulomb ? joint.smooth_coulomb->amplitude * joint.smooth_coulomb->shape(qd[i])
        : qd[i] > 0.0        ? joint.coulomb_positive
        : qd[i] < 0.0        ? joint.coulomb_negative
                             : 0.0;
    tau[i] += joint.viscous * qd[i] + coulomb + joint.friction_offset;
  }
}

}  // namespace detail

namespace {

/// R_world^link for the link of joint `joint`: Chain::base's rotation times the R_i^{i-1} of the
/// forward recursion along the parent path.
Eigen::Matrix3d world_from_link(const Chain& chain,
                                const std::vector<detail::NewtonEulerLink>& links, int joint) {
  Eigen::Matrix3d rotation = chain.base.linear();
  for (const int j : detail::parent_path(chain, joint + 1)) rotation = rotation * links[j].rotation;
  return rotation;
}

/// Adds to `on_link` the wrench h (InverseDynamicsOptions::tool_wrench's convention) at the frame
/// `placement` (link frame <- frame) of the link of joint `joint`, moved to the link frame: the
/// force rotated into link axes, the moment rotated and moved from the frame origin p to o:
/// mu + p x f.
void add_wrench(const Chain& chain, const std::vector<detail::NewtonEulerLink>& links, int joint,
                const Eigen::Isometry3d& placement, const Vector6& h, WrenchFrame components,
                detail::LinkWrench& on_link) {
  const Eigen::Matrix3d to_link =
      components == WrenchFrame::kLocal
          ? Eigen::Matrix3d(placement.linear())
          : Eigen::Matrix3d(world_from_link(chain, links, joint).transpose());
  const Eigen::Vector3d force = to_link * h.head<3>();
  const Eigen::Vector3d moment = to_link * h.tail<3>() + placement.translation().cross(force);
  on_link.force += force;
  on_link.moment += moment;
}

}  // namespace

Eigen::VectorXd inverse_dynamics(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                 const InverseDynamicsOptions& options) {
  detail::check_size(chain, q, "q");
  detail::check_size(chain, qd, "qd");
  detail::check_size(chain, qdd, "qdd");
  detail::check_tree(chain);
  for (const FrameWrench& wrench : options.frame_wrenches)
    detail::checked_frame(chain, wrench.frame);
  const int n = chain.dof();
  std::vector<detail::NewtonEulerLink> links;
  // pdd_0 - g_0 in the base frame: the world's gravity seen from the placed base.
  const Eigen::Vector3d base_acceleration =
      options.include_gravity ? Eigen::Vector3d(-(chain.base.linear().transpose() * chain.gravity))
                              : Eigen::Vector3d::Zero();
  detail::newton_euler_forward(chain, q, qd, qdd, base_acceleration, links);

  // Terminal conditions: h_e on the last joint's link, in its frame, the moment moved from the
  // tool origin p_t to the link origin: mu_{n+1} = mu_e + p_t x f_e; each frame wrench likewise
  // on the link that carries its frame.
  std::vector<detail::LinkWrench> external;
  const bool tool_wrench = !options.tool_wrench.isZero(0.0);
  if (n > 0 && (tool_wrench || !options.frame_wrenches.empty())) {
    external.resize(n);
    if (tool_wrench)
      add_wrench(chain, links, n - 1, chain.tool, options.tool_wrench, options.wrench_frame,
                 external[n - 1]);
    for (const FrameWrench& wrench : options.frame_wrenches) {
      const Frame& frame = chain.frames[static_cast<size_t>(wrench.frame)];
      if (frame.link == kBaseLink) continue;  // borne by the base
      add_wrench(chain, links, frame.link, frame.placement, wrench.wrench, wrench.components,
                 external[frame.link]);
    }
  }

  Eigen::VectorXd tau(n);
  detail::newton_euler_backward(chain, qd, qdd, links, external, tau);
  if (options.include_friction) detail::add_friction(chain, qd, tau);
  return tau;
}

Eigen::VectorXd external_wrench_torques(const Chain& chain,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const std::vector<FrameWrench>& frame_wrenches) {
  detail::check_size(chain, q, "q");
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(chain.dof());
  for (const FrameWrench& wrench : frame_wrenches) {
    // J_local^T h_local = J_wa^T diag(R, R) h_local = J_wa^T h_world.
    const JacobianFrame axes = wrench.components == WrenchFrame::kLocal
                                   ? JacobianFrame::kLocal
                                   : JacobianFrame::kLocalWorldAligned;
    tau.noalias() += frame_jacobian(chain, q, wrench.frame, axes).transpose() * wrench.wrench;
  }
  return tau;
}

Eigen::MatrixXd mass_matrix(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_size(chain, q, "q");
  detail::check_tree(chain);
  const int n = chain.dof();
  Eigen::MatrixXd b(n, n);
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(n);
  std::vector<detail::NewtonEulerLink> links;
  links.reserve(n);
  const std::vector<detail::LinkWrench> no_wrench;
  for (int i = 0; i < n; ++i) {
    qdd[i] = 1.0;
    detail::newton_euler_forward(chain, q, qd, qdd, Eigen::Vector3d::Zero(), links);
    detail::newton_euler_backward(chain, qd, qdd, links, no_wrench, b.col(i));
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
