#include "dyngen/kinematics.hpp"

#include <algorithm>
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

void check_tree(const Chain& chain) {
  for (int i = 0; i < chain.dof(); ++i) {
    const int stored = chain.joints[static_cast<size_t>(i)].parent;
    if (stored == kPreviousJoint) continue;
    if (stored < kBaseLink || stored >= i)
      throw std::invalid_argument(
          "joint '" + chain.joints[static_cast<size_t>(i)].name + "' (index " + std::to_string(i) +
          ") has parent " + std::to_string(stored) +
          "; a joint's parent must be kBaseLink (-1), kPreviousJoint (-2) or a joint before it "
          "(the joints in topological order)");
  }
}

const Frame& checked_frame(const Chain& chain, int frame) {
  if (frame < 0 || frame >= static_cast<int>(chain.frames.size()))
    throw std::out_of_range("frame index " + std::to_string(frame) + " outside [0, " +
                            std::to_string(chain.frames.size()) + ")");
  const Frame& f = chain.frames[static_cast<size_t>(frame)];
  if (f.link < kBaseLink || f.link >= chain.dof())
    throw std::invalid_argument("frame '" + f.name + "' is on link " + std::to_string(f.link) +
                                "; a frame's link must be kBaseLink (-1) or a joint of the chain "
                                "(0.." +
                                std::to_string(chain.dof() - 1) + ")");
  return f;
}

std::vector<int> parent_path(const Chain& chain, int link) {
  std::vector<int> path;
  for (int j = link - 1; j >= 0; j = chain.parent(j)) path.push_back(j);
  std::reverse(path.begin(), path.end());
  return path;
}

Eigen::Matrix3d rotor_inertia(const RotorParameters& rotor) {
  if (rotor.reflected_only) return Eigen::Matrix3d::Zero();  // no body on the parent link
  const Eigen::Matrix3d zzt = rotor.axis * rotor.axis.transpose();
  return rotor.transverse_inertia * (Eigen::Matrix3d::Identity() - zzt) + rotor.inertia * zzt;
}

namespace {

/// What the Jacobian-based velocity formulas need of one joint, in the world frame.
struct JointAxisInWorld {
  Eigen::Vector3d axis;   ///< unit joint axis z_{i-1}
  Eigen::Vector3d point;  ///< joint-frame origin: a point on the axis, fixed in the parent link
  bool revolute;
};

/// World poses of link frames 0..n (0: the base, Chain::base), each from its parent's:
/// T^{i+1} = T^{parent(i)+1} A_i(q_i); with `axes`, the joint axes too, in the world frame.
void link_poses(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                std::vector<Eigen::Isometry3d>& poses, std::vector<JointAxisInWorld>* axes) {
  const int n = chain.dof();
  poses.resize(n + 1);
  if (axes != nullptr) axes->resize(n);
  poses[0] = chain.base;
  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints[i];
    const Eigen::Isometry3d& parent = poses[chain.parent(i) + 1];
    if (axes != nullptr) {
      const Eigen::Isometry3d joint_frame = parent * joint.pre;  // fixed in the parent link
      JointAxisInWorld& axis = (*axes)[i];
      axis.axis = joint_frame.linear() * joint.axis;
      axis.point = joint_frame.translation();
      axis.revolute = joint.kind == JointKind::kRevolute;
    }
    poses[i + 1] = parent * joint_transform(joint, q[i]);
  }
}

/// Velocity of a point fixed in link frame `link` (0 = base), world frame: the sum over the
/// joints j on its parent path of J_Pj qd_j, J_Pj = z_{j-1} x (p - p_{j-1}) or z_{j-1}
/// (Siciliano et al., *Robotics*, Sec. 7.1.1).
Eigen::Vector3d point_velocity(const Chain& chain, const std::vector<JointAxisInWorld>& axes,
                               const Eigen::Ref<const Eigen::VectorXd>& qd, int link,
                               const Eigen::Vector3d& p) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (const int j : parent_path(chain, link))
    v +=
        (axes[j].revolute ? Eigen::Vector3d(axes[j].axis.cross(p - axes[j].point)) : axes[j].axis) *
        qd[j];
  return v;
}

/// Angular velocity of link frame `link`: the sum over the revolute joints j on its parent path
/// of z_{j-1} qd_j.
Eigen::Vector3d link_angular_velocity(const Chain& chain, const std::vector<JointAxisInWorld>& axes,
                                      const Eigen::Ref<const Eigen::VectorXd>& qd, int link) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (const int j : parent_path(chain, link))
    if (axes[j].revolute) w += axes[j].axis * qd[j];
  return w;
}

/// The world-aligned geometric Jacobian (Sec. 3.1.3) of the point p (world frame) fixed in link
/// frame `link`: a column per joint on its parent path, zero columns elsewhere.
Eigen::Matrix<double, 6, Eigen::Dynamic> point_jacobian(const Chain& chain,
                                                        const std::vector<JointAxisInWorld>& axes,
                                                        int link, const Eigen::Vector3d& p) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, chain.dof());
  for (const int j : parent_path(chain, link)) {
    const JointAxisInWorld& z = axes[j];
    if (z.revolute) {
      jacobian.col(j).head<3>() = z.axis.cross(p - z.point);
      jacobian.col(j).tail<3>() = z.axis;
    } else {
      jacobian.col(j).head<3>() = z.axis;
    }
  }
  return jacobian;
}

/// diag(R^T, R^T) applied to each column (or to a 6-vector): world-aligned -> local axes.
template <class Matrix>
void to_local_axes(const Eigen::Matrix3d& rotation, Matrix& m) {
  m.template topRows<3>() = rotation.transpose() * m.template topRows<3>();
  m.template bottomRows<3>() = rotation.transpose() * m.template bottomRows<3>();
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
  detail::check_tree(chain);
  if (i < 0 || i > chain.dof())
    throw std::out_of_range("link_pose: link index " + std::to_string(i) + " outside [0, " +
                            std::to_string(chain.dof()) + "]");
  Eigen::Isometry3d pose = chain.base;
  for (const int j : detail::parent_path(chain, i))
    pose = pose * joint_transform(chain.joints[j], q[j]);
  return pose;
}

Eigen::Isometry3d forward_kinematics(const Chain& chain,
                                     const Eigen::Ref<const Eigen::VectorXd>& q) {
  return link_pose(chain, q, chain.dof()) * chain.tool;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> geometric_jacobian(
    const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_size(chain, q, "q");
  detail::check_tree(chain);
  const int n = chain.dof();
  // The columns come from the joint frames T^{parent} pre_i (their origins lie on the axes,
  // their axis columns are z_{i-1}); p is the tool origin.
  std::vector<Eigen::Isometry3d> poses;
  std::vector<detail::JointAxisInWorld> axes;
  detail::link_poses(chain, q, poses, &axes);
  return detail::point_jacobian(chain, axes, n, (poses[n] * chain.tool).translation());
}

Eigen::Isometry3d frame_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                             int frame) {
  const Frame& f = detail::checked_frame(chain, frame);
  return link_pose(chain, q, f.link + 1) * f.placement;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> frame_jacobian(const Chain& chain,
                                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                                        int frame, JacobianFrame axes_of) {
  detail::check_size(chain, q, "q");
  detail::check_tree(chain);
  const Frame& f = detail::checked_frame(chain, frame);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<detail::JointAxisInWorld> axes;
  detail::link_poses(chain, q, poses, &axes);
  const Eigen::Isometry3d pose = poses[f.link + 1] * f.placement;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian =
      detail::point_jacobian(chain, axes, f.link + 1, pose.translation());
  if (axes_of == JacobianFrame::kLocal) detail::to_local_axes(pose.linear(), jacobian);
  return jacobian;
}

Vector6 frame_jacobian_dot_qd(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                              JacobianFrame axes_of) {
  detail::check_size(chain, q, "q");
  detail::check_size(chain, qd, "qd");
  detail::check_tree(chain);
  const Frame& f = detail::checked_frame(chain, frame);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<detail::JointAxisInWorld> axes;
  detail::link_poses(chain, q, poses, &axes);
  const int link = f.link + 1;
  const Eigen::Isometry3d pose = poses[link] * f.placement;
  const Eigen::Vector3d p = pose.translation();
  // The columns of Sec. 3.1.3 differentiated in time, with z_j and the joint origin o_j fixed in
  // the parent link P(j) of joint j: zdot_j = omega_P(j) x z_j, odot_j = the velocity of o_j as
  // a point of P(j), pdot = v_p:
  //   revolute:  d/dt [z_j x (p - o_j); z_j] = [zdot_j x (p - o_j) + z_j x (v_p - odot_j); zdot_j]
  //   prismatic: d/dt [z_j; 0] = [zdot_j; 0]
  const Eigen::Vector3d v = detail::point_velocity(chain, axes, qd, link, p);
  Vector6 jdot_qd = Vector6::Zero();
  for (const int j : detail::parent_path(chain, link)) {
    const detail::JointAxisInWorld& z = axes[j];
    const int parent_link = chain.parent(j) + 1;
    const Eigen::Vector3d z_dot =
        detail::link_angular_velocity(chain, axes, qd, parent_link).cross(z.axis);
    if (z.revolute) {
      const Eigen::Vector3d o_dot = detail::point_velocity(chain, axes, qd, parent_link, z.point);
      jdot_qd.head<3>() += (z_dot.cross(p - z.point) + z.axis.cross(v - o_dot)) * qd[j];
      jdot_qd.tail<3>() += z_dot * qd[j];
    } else {
      jdot_qd.head<3>() += z_dot * qd[j];
    }
  }
  if (axes_of == JacobianFrame::kLocal) {
    // d/dt(R^T x) = R^T xdot - omega_local x (R^T x) for each 3-block x of J_wa qd.
    const Eigen::Matrix3d rt = pose.linear().transpose();
    const Eigen::Vector3d w_local = rt * detail::link_angular_velocity(chain, axes, qd, link);
    detail::to_local_axes(pose.linear(), jdot_qd);
    jdot_qd.head<3>() -= w_local.cross(rt * v);
    // The angular block's term w_local x w_local is zero.
  }
  return jdot_qd;
}

double kinetic_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd) {
  detail::check_size(chain, q, "q");
  detail::check_size(chain, qd, "qd");
  detail::check_tree(chain);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<detail::JointAxisInWorld> axes;
  detail::link_poses(chain, q, poses, &axes);

  double energy = 0.0;
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    // Link i: T_li = 1/2 m |pdot_li|^2 + 1/2 omega_i^T R_i I_li^i R_i^T omega_i.
    {
      const Eigen::Isometry3d& pose = poses[i + 1];
      const Eigen::Vector3d v = detail::point_velocity(chain, axes, qd, i + 1, pose * joint.com);
      const Eigen::Vector3d w = detail::link_angular_velocity(chain, axes, qd, i + 1);
      const Eigen::Vector3d w_link = pose.linear().transpose() * w;
      energy += 0.5 * joint.mass * v.squaredNorm() + 0.5 * w_link.dot(joint.inertia * w_link);
    }
    // Rotor i, on the parent link p: T_mi = 1/2 m_m |pdot_mi|^2 + 1/2 omega_mi^T I_mi omega_mi
    // with omega_mi = omega_p + k_ri qd_i z_mi (Sec. 7.1.1, the rotor); evaluated in frame p.
    const RotorParameters& rotor = joint.rotor;
    {
      const int parent_link = chain.parent(i) + 1;
      const Eigen::Isometry3d& pose = poses[parent_link];
      const Eigen::Vector3d v =
          detail::point_velocity(chain, axes, qd, parent_link, pose * rotor.position);
      const Eigen::Vector3d w_parent =
          pose.linear().transpose() * detail::link_angular_velocity(chain, axes, qd, parent_link);
      const Eigen::Vector3d w_rotor = w_parent + rotor.gear_ratio * qd[i] * rotor.axis;
      energy += 0.5 * rotor.mass * v.squaredNorm() +
                0.5 * w_rotor.dot(detail::rotor_inertia(rotor) * w_rotor);
      // The reflected model's rotor: 1/2 k_r^2 I_m qd_i^2 alone.
      if (rotor.reflected_only)
        energy += 0.5 * rotor.gear_ratio * rotor.gear_ratio * rotor.inertia * qd[i] * qd[i];
    }
  }
  return energy;
}

double potential_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_size(chain, q, "q");
  detail::check_tree(chain);
  std::vector<Eigen::Isometry3d> poses;
  detail::link_poses(chain, q, poses, nullptr);
  double energy = 0.0;
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    // U_mi = -m_mi g0^T p_mi: rotor i sits on the parent link.
    energy -=
        joint.rotor.mass * chain.gravity.dot(poses[chain.parent(i) + 1] * joint.rotor.position);
    // U_li = -m_li g0^T p_li.
    energy -= joint.mass * chain.gravity.dot(poses[i + 1] * joint.com);
  }
  return energy;
}

}  // namespace dyngen
