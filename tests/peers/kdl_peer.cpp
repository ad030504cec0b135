// Orocos KDL as a peer. Debian ships no kdl_parser, so the KDL::Chain is built here from the URDF
// (read with urdfdom) the way kdl_parser builds it: one segment per joint on the root -> tip path.
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <map>
#include <stdexcept>
#include <vector>

#include "peer.hpp"
#include "peer_objects.hpp"

namespace peers {

namespace {

KDL::Vector to_kdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
      to_kdl(p.position));
}

/// The link's inertia in the link frame. URDF gives the inertia tensor about the COM in the
/// inertial frame (origin rpy); KDL wants it about the COM in the link (segment tip) frame, so
/// it is rotated, R I R^T.
KDL::RigidBodyInertia to_kdl(const urdf::Inertial& inertial) {
  const KDL::Frame origin = to_kdl(inertial.origin);
  const Eigen::Matrix3d i_inertial{{inertial.ixx, inertial.ixy, inertial.ixz},
                                   {inertial.ixy, inertial.iyy, inertial.iyz},
                                   {inertial.ixz, inertial.iyz, inertial.izz}};
  Eigen::Matrix3d r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r(row, col) = origin.M(row, col);
  const Eigen::Matrix3d i_link = r * i_inertial * r.transpose();
  const KDL::RotationalInertia about_com(i_link(0, 0), i_link(1, 1), i_link(2, 2), i_link(0, 1),
                                         i_link(0, 2), i_link(1, 2));
  return KDL::RigidBodyInertia(inertial.mass, origin.p, about_com);
}

/// kdl_parser's joint: the URDF joint frame is where the joint sits in the parent link, and the
/// axis (given in the joint frame) is expressed in the parent frame for KDL's RotAxis joint.
KDL::Joint to_kdl(const urdf::Joint& joint) {
  const KDL::Frame parent_to_joint = to_kdl(joint.parent_to_joint_origin_transform);
  switch (joint.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(joint.name, KDL::Joint::Fixed);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(joint.name, parent_to_joint.p, parent_to_joint.M * to_kdl(joint.axis),
                        KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(joint.name, parent_to_joint.p, parent_to_joint.M * to_kdl(joint.axis),
                        KDL::Joint::TransAxis);
    default:
      throw std::runtime_error("KDL peer: joint " + joint.name + " has an unsupported type");
  }
}

KDL::Chain chain_from_urdf(const Robot& robot) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(robot.urdf_path);
  if (!model) throw std::runtime_error("urdfdom could not parse " + robot.urdf_path);
  std::vector<urdf::LinkConstSharedPtr> path;  // tip -> root, the root excluded
  for (urdf::LinkConstSharedPtr link = model->getLink(robot.tip_link);
       link && link->name != robot.root_link; link = link->getParent())
    path.push_back(link);
  std::reverse(path.begin(), path.end());
  KDL::Chain chain;
  for (const urdf::LinkConstSharedPtr& link : path) {
    // A link without <inertial> is massless, as in kdl_parser.
    const KDL::RigidBodyInertia inertia =
        link->inertial ? to_kdl(*link->inertial) : KDL::RigidBodyInertia::Zero();
    chain.addSegment(KDL::Segment(link->name, to_kdl(*link->parent_joint),
                                  to_kdl(link->parent_joint->parent_to_joint_origin_transform),
                                  inertia));
  }
  return chain;
}

// The URDF's gravity (dyngen's): (0, 0, -9.81) m/s^2 in the root frame. KDL's solvers take the
// gravitational acceleration itself (they accelerate the base by -g internally), so the vector
// is passed as is, and both ChainIdSolver_RNE and ChainDynParam::JntToGravity then return the
// torques that hold the robot against gravity, dyngen's sign.
const KDL::Vector kGravity(0.0, 0.0, -9.81);

class KdlPeer final : public Peer {
 public:
  friend KdlObjects peers::load_kdl(const Robot& robot);

  explicit KdlPeer(const Robot& robot)
      : chain_(chain_from_urdf(robot)),
        n_(chain_.getNrOfJoints()),
        fk_(chain_),
        jac_(chain_),
        dyn_(chain_, kGravity),
        rne_(chain_, kGravity) {
    if (n_ != robot.joint_names.size())
      throw std::runtime_error("KDL peer: the chain has a different number of joints");
    // KDL numbers the movable joints along the chain; map them to dyngen's order by name.
    std::map<std::string, int> by_name;
    for (const KDL::Segment& segment : chain_.segments)
      if (segment.getJoint().getType() != KDL::Joint::Fixed) {
        const int index = static_cast<int>(by_name.size());
        by_name[segment.getJoint().getName()] = index;
      }
    for (const std::string& name : robot.joint_names) {
      const auto found = by_name.find(name);
      if (found == by_name.end()) throw std::runtime_error("KDL peer: no joint " + name);
      kdl_index_.push_back(found->second);
    }
  }

  Eigen::Matrix4d forward_kinematics(const Eigen::VectorXd& q) override {
    KDL::Frame tool;
    check(fk_.JntToCart(to_kdl(q), tool), "JntToCart");
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) pose(row, col) = tool.M(row, col);
      pose(row, 3) = tool.p[row];
    }
    return pose;
  }

  // KDL's Jacobian is already dyngen's: twist rows (linear; angular), reference point the tool
  // origin, base-frame components.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) override {
    KDL::Jacobian j(n_);
    check(jac_.JntToJac(to_kdl(q), j), "JntToJac");
    return from_kdl_columns(j.data);
  }

  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) override {
    KDL::JntSpaceInertiaMatrix b(n_);
    check(dyn_.JntToMass(to_kdl(q), b), "JntToMass");
    Eigen::MatrixXd out(n_, n_);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j) out(i, j) = b(kdl_index_[i], kdl_index_[j]);
    return out;
  }

  Eigen::VectorXd gravity(const Eigen::VectorXd& q) override {
    KDL::JntArray g(n_);
    check(dyn_.JntToGravity(to_kdl(q), g), "JntToGravity");
    return from_kdl(g);
  }

  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) override {
    KDL::JntArray tau(n_);
    const KDL::Wrenches no_external(chain_.getNrOfSegments(), KDL::Wrench::Zero());
    check(rne_.CartToJnt(to_kdl(q), to_kdl(qd), to_kdl(qdd), no_external, tau), "CartToJnt");
    return from_kdl(tau);
  }

 private:
  static void check(int status, const char* what) {
    if (status < 0)
      throw std::runtime_error(std::string("KDL ") + what + " failed with " +
                               std::to_string(status));
  }

  KDL::JntArray to_kdl(const Eigen::VectorXd& v) const {
    KDL::JntArray out(n_);
    for (std::size_t i = 0; i < n_; ++i) out(kdl_index_[i]) = v[i];
    return out;
  }

  Eigen::VectorXd from_kdl(const KDL::JntArray& v) const {
    Eigen::VectorXd out(n_);
    for (std::size_t i = 0; i < n_; ++i) out[i] = v(kdl_index_[i]);
    return out;
  }

  Eigen::MatrixXd from_kdl_columns(const Eigen::MatrixXd& m) const {
    Eigen::MatrixXd out(m.rows(), n_);
    for (std::size_t i = 0; i < n_; ++i) out.col(i) = m.col(kdl_index_[i]);
    return out;
  }

  KDL::Chain chain_;
  std::size_t n_;
  std::vector<int> kdl_index_;  // kdl_index_[i]: KDL's index of dyngen's joint i
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_;
  KDL::ChainDynParam dyn_;
  KDL::ChainIdSolver_RNE rne_;
};

}  // namespace

std::unique_ptr<Peer> make_kdl_peer(const Robot& robot) { return std::make_unique<KdlPeer>(robot); }

KdlObjects load_kdl(const Robot& robot) {
  auto peer = std::make_unique<KdlPeer>(robot);
  KdlObjects out;
  out.chain = &peer->chain_;
  out.kdl_index = peer->kdl_index_;
  out.owner = std::move(peer);
  return out;
}

KDL::Vector kdl_gravity() { return kGravity; }

}  // namespace peers
