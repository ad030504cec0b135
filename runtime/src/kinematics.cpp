#include "dyngen/kinematics.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace dyngen {

namespace detail {

void check_size(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) {
  if (v.size() != chain.dof())
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(v.size()) +
                                " entries; the chain has " + std::to_string(chain.dof()) +
                                " joints");
}

Eigen::Matrix3d rotor_inertia(const RotorParameters& rotor) {
  const Eigen::Matrix3d zzt = rotor.axis * rotor.axis.transpose();
  return rotor.transverse_inertia * (Eigen::Matrix3d::Identity() - zzt) + rotor.inertia * zzt;
}

namespace {

/// What the Jacobian-based velocity formulas need of one joint, in the base frame.
struct JointAxisInBase {
  Eigen::Vector3d axis;   ///< unit joint axis z_{i-1}
  Eigen::Vector3d point;  ///< joint-frame origin: a point on the axis, fixed in link i-1
  bool revolute;
};

/// Link poses T_0^0 .. T_0^n and the joint axes, all in the base frame.
void link_poses_and_axes(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                         std::vector<Eigen::Isometry3d>& poses,
                         std::vector<JointAxisInBase>& axes) {
  const int n = chain.dof();
  poses.resize(n + 1);
  axes.resize(n);
  poses[0].setIdentity();
  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints[i];
    const Eigen::Isometry3d joint_frame = poses[i] * joint.pre;  // fixed in link i-1
    axes[i].axis = joint_frame.linear() * joint.axis;
    axes[i].point = joint_frame.translation();
    axes[i].revolute = joint.kind == JointKind::kRevolute;
    poses[i + 1] = poses[i] * joint_transform(joint, q[i]);
  }
}

/// Velocity of a point fixed in link `link` (0 = base), base frame:
///   sum_{j <= link} J_Pj qd_j, J_Pj = z_{j-1} x (p - p_{j-1}) or z_{j-1}  (Siciliano et al.,
///   *Robotics*, Sec. 7.1.1).
Eigen::Vector3d point_velocity(const std::vector<JointAxisInBase>& axes,
                               const Eigen::Ref<const Eigen::VectorXd>& qd, int link,
                               const Eigen::Vector3d& p) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int j = 0; j < link; ++j)
    v +=
        (axes[j].revolute ? Eigen::Vector3d(axes[j].axis.cross(p - axes[j].point)) : axes[j].axis) *
        qd[j];
  return v;
}

/// Angular velocity of link `link`: sum over the revolute joints j <= link of z_{j-1} qd_j.
Eigen::Vector3d link_angular_velocity(const std::vector<JointAxisInBase>& axes,
                                      const Eigen::Ref<const Eigen::VectorXd>& qd, int link) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (int j = 0; j < link; ++j)
    if (axes[j].revolute) w += axes[j].axis * qd[j];
  return w;
}

}  // namespace
}  // namespace detail

Eigen::Isometry3d joint_transform(const ChainJoint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.kind == JointKind::kRevolute)
    motion.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  else
    motion.translation() = q * joint.axis;
  return joint.pre * motion * joint.post;
}

Eigen::Isometry3d link_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, int i) {
  detail::check_size(chain, q, "q");
  if (i < 0 || i > chain.dof())
    throw std::out_of_range("link_pose: link index " + std::to_string(i) + " outside [0, " +
                            std::to_string(chain.dof()) + "]");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int j = 0; j < i; ++j) pose = pose * joint_transform(chain.joints[j], q[j]);
  return pose;
}

Eigen::Isometry3d forward_kinematics(const Chain& chain,
                                     const Eigen::Ref<const Eigen::VectorXd>& q) {
  return link_pose(chain, q, chain.dof()) * chain.tool;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> geometric_jacobian(
    const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_size(chain, q, "q");
  const int n = chain.dof();
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, n);
  // First pass: the tool position p. Second pass: the columns, each from the joint frame
  // T_0^{i-1} pre_i (its origin lies on the axis, its axis column is z_{i-1}).
  const Eigen::Vector3d p = forward_kinematics(chain, q).translation();
  Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();  // T_0^{i-1}
  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints[i];
    const Eigen::Isometry3d joint_frame = parent * joint.pre;
    const Eigen::Vector3d z = joint_frame.linear() * joint.axis;
    if (joint.kind == JointKind::kRevolute) {
      jacobian.col(i).head<3>() = z.cross(p - joint_frame.translation());
      jacobian.col(i).tail<3>() = z;
    } else {
      jacobian.col(i).head<3>() = z;
      jacobian.col(i).tail<3>().setZero();
    }
    parent = parent * joint_transform(joint, q[i]);
  }
  return jacobian;
}

double kinetic_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd) {
  detail::check_size(chain, q, "q");
  detail::check_size(chain, qd, "qd");
  std::vector<Eigen::Isometry3d> poses;
  std::vector<detail::JointAxisInBase> axes;
  detail::link_poses_and_axes(chain, q, poses, axes);

  double energy = 0.0;
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    // Link i: T_li = 1/2 m |pdot_li|^2 + 1/2 omega_i^T R_i I_li^i R_i^T omega_i.
    {
      const Eigen::Isometry3d& pose = poses[i + 1];
      const Eigen::Vector3d v = detail::point_velocity(axes, qd, i + 1, pose * joint.com);
      const Eigen::Vector3d w = detail::link_angular_velocity(axes, qd, i + 1);
      const Eigen::Vector3d w_link = pose.linear().transpose() * w;
      energy += 0.5 * joint.mass * v.squaredNorm() + 0.5 * w_link.dot(joint.inertia * w_link);
    }
    // Rotor i, on link i-1: T_mi = 1/2 m_m |pdot_mi|^2 + 1/2 omega_mi^T I_mi omega_mi with
    // omega_mi = omega_{i-1} + k_ri qd_i z_mi (Sec. 7.1.1, the rotor); evaluated in frame i-1.
    const RotorParameters& rotor = joint.rotor;
    {
      const Eigen::Isometry3d& pose = poses[i];
      const Eigen::Vector3d v = detail::point_velocity(axes, qd, i, pose * rotor.position);
      const Eigen::Vector3d w_parent =
          pose.linear().transpose() * detail::link_angular_velocity(axes, qd, i);
      const Eigen::Vector3d w_rotor = w_parent + rotor.gear_ratio * qd[i] * rotor.axis;
      energy += 0.5 * rotor.mass * v.squaredNorm() +
                0.5 * w_rotor.dot(detail::rotor_inertia(rotor) * w_rotor);
    }
  }
  return energy;
}

double potential_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_size(chain, q, "q");
  double energy = 0.0;
  Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();  // T_0^{i-1}
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    // U_mi = -m_mi g0^T p_mi: rotor i sits on link i-1.
    energy -= joint.rotor.mass * chain.gravity.dot(parent * joint.rotor.position);
    parent = parent * joint_transform(joint, q[i]);
    // U_li = -m_li g0^T p_li.
    energy -= joint.mass * chain.gravity.dot(parent * joint.com);
  }
  return energy;
}

}  // namespace dyngen
