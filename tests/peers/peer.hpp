// One robot as seen by an independent dynamics library (a "peer"), in dyngen's conventions, so that
// the cross-check can compare the two without knowing which library it talks to. Every peer reads
// the robot's URDF itself; nothing here comes from dyngen's own parser.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace peers {

/// What a peer needs to load the robot and to speak dyngen's language.
struct Robot {
  std::string urdf_path;
  /// The actuated joints in dyngen's order (the generated kJointNames); every vector below is
  /// in this order whatever order the peer uses internally.
  std::vector<std::string> joint_names;
  std::string root_link;  ///< the base frame
  std::string tip_link;   ///< the tool frame (dyngen's tool: the tip link, after fixed joints)
};

/// The root link and the single leaf link of a serial URDF chain, read with urdfdom. Throws
/// std::runtime_error if the file does not parse or the tree branches.
Robot describe_robot(const std::string& urdf_path, std::vector<std::string> joint_names);

/// The quantities dyngen generates, computed by a peer and returned in dyngen's conventions:
/// gravity (0, 0, -9.81) m/s^2 in the base frame, no armature, damping or friction.
class Peer {
 public:
  virtual ~Peer() = default;

  /// Tool frame in the base frame (4x4 homogeneous transform).
  virtual Eigen::Matrix4d forward_kinematics(const Eigen::VectorXd& q) = 0;
  /// 6 x n: rows 0-2 linear velocity of the tool origin, rows 3-5 angular velocity, both in
  /// base-frame components.
  virtual Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) = 0;
  virtual Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) = 0;
  /// g(q): the joint torques that hold the robot still against gravity.
  virtual Eigen::VectorXd gravity(const Eigen::VectorXd& q) = 0;
  /// tau = B(q) qdd + C(q, qd) qd + g(q), no external forces.
  virtual Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd) = 0;
};

/// Each throws std::runtime_error with the library's message if it cannot load the robot.
std::unique_ptr<Peer> make_mujoco_peer(const Robot& robot);
std::unique_ptr<Peer> make_dart_peer(const Robot& robot);
std::unique_ptr<Peer> make_kdl_peer(const Robot& robot);

}  // namespace peers
