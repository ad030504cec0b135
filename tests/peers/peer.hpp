// One robot as seen by an independent dynamics library (a "peer"), in dyngen's conventions, so that
// the cross-check can compare the two without knowing which library it talks to. Every peer reads
// the robot's URDF itself; nothing here comes from dyngen's own parser.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace peers {

/// What a peer needs to load the robot and to speak dyngen's language, and the URDF's tree as
/// urdfdom reads it (for the cross-check of dyngen's joint order, kParent and kFrameLink).
struct Robot {
  std::string urdf_path;
  /// The actuated joints in dyngen's order (the generated kJointNames); every vector below is
  /// in this order whatever order the peer uses internally.
  std::vector<std::string> joint_names;
  std::string root_link;  ///< the base frame (the world frame of every peer)
  /// The tool frame's link (dyngen's tool without --tip): the link of the last moving joint in
  /// depth-first order, or the link after the trailing fixed joints when the URDF's last joint in
  /// that order is one of them (for a serial chain, its tip link).
  std::string tip_link;
  /// The moving joints in the order dyngen documents for a URDF read whole: depth first from the
  /// root (preorder), the joints leaving each link in file order.
  std::vector<std::string> depth_first_joints;
  /// parent[i]: the index (in joint_names) of the moving joint whose link carries joint i, or -1
  /// for the base (dyngen's kParent).
  std::vector<int> parent;
  /// Every URDF link: the index (in joint_names) of the moving joint whose link it is or is welded
  /// to by fixed joints, or -1 for the base (dyngen's kFrameLink of the link's frame).
  std::map<std::string, int> link_joint;
};

/// The URDF's root link, its tree and dyngen's tool link (see Robot), read with urdfdom (file
/// order with TinyXML-2: urdfdom keeps joints in a map by name). Throws std::runtime_error if the
/// file does not parse, if `joint_names` are not its moving joints, or a joint is not fixed,
/// revolute, continuous or prismatic.
Robot describe_robot(const std::string& urdf_path, std::vector<std::string> joint_names);

/// The URDF's text without its <visual> and <collision> elements. The libraries that build shapes
/// (MuJoCo, DART) get this: the meshes these files reference (package://...) are not in the
/// repository, MuJoCo refuses a model whose mesh it cannot open and DART 6.12 crashes on one. The
/// dynamics do not change: every moving link has an <inertial>, and MuJoCo's inertiafromgeom
/// infers mass from geoms only for links without one, which then have no geoms either.
std::string urdf_without_geometry(const std::string& urdf_path);

/// A wrench at a link frame, dyngen's convention (inverse_dynamics_with_wrenches): force (N, rows
/// 0-2) and moment about the link frame's origin (N m, rows 3-5) exerted *by the robot on the
/// environment*, world axes.
using LinkWrench = std::pair<std::string, Eigen::Matrix<double, 6, 1>>;

/// The quantities dyngen generates, computed by a peer and returned in dyngen's conventions:
/// gravity (0, 0, -9.81) m/s^2 in the base frame, no armature; the rigid-body dynamics without
/// damping or friction, which the peer reports apart (friction()).
class Peer {
 public:
  virtual ~Peer() = default;

  /// Tool frame in the base frame (4x4 homogeneous transform).
  virtual Eigen::Matrix4d forward_kinematics(const Eigen::VectorXd& q) = 0;
  /// 6 x n: rows 0-2 linear velocity of the tool origin, rows 3-5 angular velocity, both in
  /// base-frame components.
  virtual Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) = 0;

  /// Whether the library's model keeps this URDF link as a frame of its own (a body, a segment):
  /// DART's URDF loader makes a root link named "world" the world itself.
  virtual bool has_link(const std::string& link) const = 0;
  /// The link's frame in the base frame, as forward_kinematics() for the tool.
  virtual Eigen::Matrix4d link_pose(const Eigen::VectorXd& q, const std::string& link) = 0;
  /// The link frame's Jacobian, world-aligned, as jacobian() for the tool (Pinocchio's
  /// LOCAL_WORLD_ALIGNED, dyngen's frame_jacobians).
  virtual Eigen::MatrixXd link_jacobian(const Eigen::VectorXd& q, const std::string& link) = 0;

  virtual Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) = 0;
  /// g(q): the joint torques that hold the robot still against gravity.
  virtual Eigen::VectorXd gravity(const Eigen::VectorXd& q) = 0;
  /// tau = B(q) qdd + C(q, qd) qd + g(q), no external forces, no damping or friction.
  virtual Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd) = 0;
  /// inverse_dynamics() while the robot exerts `wrenches` on the environment at link frames:
  /// + sum J_link^T h, computed the library's own way (its external-force input or its
  /// generalized force of a Cartesian wrench).
  virtual Eigen::VectorXd inverse_dynamics_with_wrenches(
      const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
      const std::vector<LinkWrench>& wrenches) = 0;
  /// The joint friction the library read from the URDF's <dynamics damping friction>:
  /// damping_i qd_i + friction_i sgn(qd_i), dyngen's friction(qd) for a URDF.
  virtual Eigen::VectorXd friction(const Eigen::VectorXd& qd) = 0;
};

/// Each throws std::runtime_error with the library's message if it cannot load the robot.
std::unique_ptr<Peer> make_mujoco_peer(const Robot& robot);
std::unique_ptr<Peer> make_dart_peer(const Robot& robot);
std::unique_ptr<Peer> make_kdl_peer(const Robot& robot);

/// damping_i v_i + friction_i sgn(v_i) (sgn(0) = 0).
Eigen::VectorXd viscous_and_coulomb(const Eigen::VectorXd& damping, const Eigen::VectorXd& coulomb,
                                    const Eigen::VectorXd& v);

}  // namespace peers
