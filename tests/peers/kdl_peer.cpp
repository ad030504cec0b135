// Orocos KDL as a peer. Debian ships no kdl_parser, so the KDL::Tree is built here from the URDF
// (read with urdfdom) the way kdl_parser's treeFromUrdfModel builds it: one segment per URDF link
// below the root, named after the link, hooked to its parent link's segment, carrying the joint
// that leads to it. Kinematics and inverse dynamics come from KDL's tree solvers for every robot;
// B and g from ChainDynParam where the tree is a chain (KDL has no tree counterpart; an algorithm
// of its own next to the Newton-Euler one), else from TreeIdSolver_RNE (see mass_matrix).
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <map>
#include <optional>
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

/// The segment of every link below the root, hooked depth first (kdl_parser's construction). A
/// link without <inertial> is massless, as in kdl_parser; the root's inertia (if any) never
/// enters, the root being fixed.
KDL::Tree tree_from_urdf(const urdf::ModelInterface& model) {
  KDL::Tree tree(model.getRoot()->name);
  const std::function<void(const urdf::LinkConstSharedPtr&)> add =
      [&](const urdf::LinkConstSharedPtr& parent) {
        for (const urdf::LinkSharedPtr& link : parent->child_links) {
          const KDL::RigidBodyInertia inertia =
              link->inertial ? to_kdl(*link->inertial) : KDL::RigidBodyInertia::Zero();
          const KDL::Segment segment(link->name, to_kdl(*link->parent_joint),
                                     to_kdl(link->parent_joint->parent_to_joint_origin_transform),
                                     inertia);
          if (!tree.addSegment(segment, parent->name))
            throw std::runtime_error("KDL peer: cannot add segment " + link->name);
          add(link);
        }
      };
  add(model.getRoot());
  return tree;
}

// The URDF's gravity (dyngen's): (0, 0, -9.81) m/s^2 in the root frame. KDL's solvers take the
// gravitational acceleration itself (they accelerate the base by -g internally), so the vector
// is passed as is, and TreeIdSolver_RNE and ChainDynParam::JntToGravity then return the torques
// that hold the robot against gravity, dyngen's sign.
const KDL::Vector kGravity(0.0, 0.0, -9.81);

/// dyngen's index -> KDL's: q_nr of each joint's segment in the tree, or its index along a chain.
std::vector<int> index_by_name(const std::map<std::string, int>& kdl, const Robot& robot) {
  std::vector<int> out;
  for (const std::string& name : robot.joint_names) {
    const auto found = kdl.find(name);
    if (found == kdl.end()) throw std::runtime_error("KDL peer: no joint " + name);
    out.push_back(found->second);
  }
  return out;
}

class KdlPeer final : public Peer {
 public:
  friend KdlObjects peers::load_kdl(const Robot& robot);

  explicit KdlPeer(const Robot& robot)
      : urdf_(parse(robot.urdf_path)),
        tree_(tree_from_urdf(*urdf_)),
        n_(tree_.getNrOfJoints()),
        tool_(robot.tip_link),
        fk_(tree_),
        jac_(tree_),
        rne_(tree_, kGravity),
        rne_without_gravity_(tree_, KDL::Vector::Zero()) {
    if (n_ != robot.joint_names.size())
      throw std::runtime_error("KDL peer: the tree has a different number of joints");
    // KDL numbers the movable joints in the order their segments were added; map them to dyngen's
    // order by name.
    std::map<std::string, int> q_nr;
    for (const auto& [name, element] : tree_.getSegments()) {
      const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
      if (joint.getType() != KDL::Joint::Fixed)
        q_nr[joint.getName()] = static_cast<int>(GetTreeElementQNr(element));
    }
    tree_index_ = index_by_name(q_nr, robot);

    // A serial robot: its chain, for ChainDynParam (and for bench/peer_bench).
    KDL::Chain chain;
    if (!tree_.getChain(robot.root_link, robot.tip_link, chain))
      throw std::runtime_error("KDL peer: no chain to " + robot.tip_link);
    if (chain.getNrOfJoints() == n_) {
      chain_.emplace(chain);
      std::map<std::string, int> along;
      for (const KDL::Segment& segment : chain_->segments)
        if (segment.getJoint().getType() != KDL::Joint::Fixed) {
          const int index = static_cast<int>(along.size());
          along[segment.getJoint().getName()] = index;
        }
      chain_index_ = index_by_name(along, robot);
      dyn_.emplace(*chain_, kGravity);
    }

    // KDL's solvers know no friction: urdfdom's reading of <dynamics damping friction>.
    damping_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
    coulomb_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
    for (std::size_t i = 0; i < n_; ++i)
      if (const urdf::JointDynamicsSharedPtr& d = urdf_->getJoint(robot.joint_names[i])->dynamics) {
        damping_[static_cast<Eigen::Index>(i)] = d->damping;
        coulomb_[static_cast<Eigen::Index>(i)] = d->friction;
      }
  }

  Eigen::Matrix4d forward_kinematics(const Eigen::VectorXd& q) override {
    return link_pose(q, tool_);
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) override { return link_jacobian(q, tool_); }

  bool has_link(const std::string& link) const override {
    return tree_.getSegments().count(link) != 0;
  }

  Eigen::Matrix4d link_pose(const Eigen::VectorXd& q, const std::string& link) override {
    const KDL::Frame frame = pose(to_kdl(q), link);
    Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) out(row, col) = frame.M(row, col);
      out(row, 3) = frame.p[row];
    }
    return out;
  }

  // TreeJntToJacSolver's Jacobian is already dyngen's: twist rows (linear; angular), reference
  // point the segment's frame origin, base-frame components; it fills only the columns of the
  // joints on the segment's path.
  Eigen::MatrixXd link_jacobian(const Eigen::VectorXd& q, const std::string& link) override {
    KDL::Jacobian j(static_cast<unsigned int>(n_));
    KDL::SetToZero(j);
    check(jac_.JntToJac(to_kdl(q), j, link), "JntToJac");
    Eigen::MatrixXd out(6, n_);
    for (std::size_t i = 0; i < n_; ++i) out.col(i) = j.data.col(tree_index_[i]);
    return out;
  }

  // A chain: ChainDynParam's composite-rigid-body B. A tree: column j is the Newton-Euler torque
  // of qdd = e_j at rest without gravity.
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) override {
    Eigen::MatrixXd out(n_, n_);
    if (dyn_) {
      KDL::JntSpaceInertiaMatrix b(static_cast<unsigned int>(n_));
      KDL::JntArray qc(static_cast<unsigned int>(n_));
      for (std::size_t i = 0; i < n_; ++i) qc(chain_index_[i]) = q[static_cast<Eigen::Index>(i)];
      check(dyn_->JntToMass(qc, b), "JntToMass");
      for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t j = 0; j < n_; ++j) out(i, j) = b(chain_index_[i], chain_index_[j]);
      return out;
    }
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
    for (std::size_t j = 0; j < n_; ++j)
      out.col(j) = rne(rne_without_gravity_, q, zero,
                       Eigen::VectorXd::Unit(static_cast<Eigen::Index>(n_), j), {});
    return out;
  }

  Eigen::VectorXd gravity(const Eigen::VectorXd& q) override {
    if (dyn_) {
      KDL::JntArray qc(static_cast<unsigned int>(n_)), g(static_cast<unsigned int>(n_));
      for (std::size_t i = 0; i < n_; ++i) qc(chain_index_[i]) = q[static_cast<Eigen::Index>(i)];
      check(dyn_->JntToGravity(qc, g), "JntToGravity");
      Eigen::VectorXd out(n_);
      for (std::size_t i = 0; i < n_; ++i) out[static_cast<Eigen::Index>(i)] = g(chain_index_[i]);
      return out;
    }
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
    return rne(rne_, q, zero, zero, {});
  }

  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) override {
    return rne(rne_, q, qd, qdd, {});
  }

  // TreeIdSolver_RNE's f_ext is the wrench the environment applies *to* each segment, in the
  // segment's frame about its origin (the solver subtracts it from the segment's force): the
  // robot's wrench h at the link's frame, world axes, is -R^T h there.
  Eigen::VectorXd inverse_dynamics_with_wrenches(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd,
                                                 const std::vector<LinkWrench>& wrenches) override {
    KDL::WrenchMap external;
    for (const auto& [link, h] : wrenches) {
      const KDL::Rotation world_from_link = pose(to_kdl(q), link).M;
      const KDL::Wrench in_world(KDL::Vector(h[0], h[1], h[2]), KDL::Vector(h[3], h[4], h[5]));
      KDL::Wrench& on_link = external.emplace(link, KDL::Wrench::Zero()).first->second;
      on_link = on_link - world_from_link.Inverse(in_world);
    }
    return rne(rne_, q, qd, qdd, external);
  }

  Eigen::VectorXd friction(const Eigen::VectorXd& qd) override {
    return viscous_and_coulomb(damping_, coulomb_, qd);
  }

 private:
  static urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
    if (!model) throw std::runtime_error("urdfdom could not parse " + path);
    return model;
  }

  static void check(int status, const char* what) {
    if (status < 0)
      throw std::runtime_error(std::string("KDL ") + what + " failed with " +
                               std::to_string(status));
  }

  KDL::Frame pose(const KDL::JntArray& q, const std::string& link) {
    KDL::Frame frame;
    check(fk_.JntToCart(q, frame, link), "JntToCart");
    return frame;
  }

  Eigen::VectorXd rne(KDL::TreeIdSolver_RNE& solver, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                      const KDL::WrenchMap& external) {
    KDL::JntArray tau(static_cast<unsigned int>(n_));
    check(solver.CartToJnt(to_kdl(q), to_kdl(qd), to_kdl(qdd), external, tau), "CartToJnt");
    Eigen::VectorXd out(n_);
    for (std::size_t i = 0; i < n_; ++i) out[static_cast<Eigen::Index>(i)] = tau(tree_index_[i]);
    return out;
  }

  KDL::JntArray to_kdl(const Eigen::VectorXd& v) const {
    KDL::JntArray out(static_cast<unsigned int>(n_));
    for (std::size_t i = 0; i < n_; ++i) out(tree_index_[i]) = v[static_cast<Eigen::Index>(i)];
    return out;
  }

  urdf::ModelInterfaceSharedPtr urdf_;
  KDL::Tree tree_;
  std::size_t n_;
  std::string tool_;
  std::vector<int> tree_index_;      // tree_index_[i]: KDL's q_nr of dyngen's joint i
  std::optional<KDL::Chain> chain_;  // the root -> tip chain, when it holds every joint
  std::vector<int> chain_index_;     // chain_index_[i]: the chain's index of dyngen's joint i
  KDL::TreeFkSolverPos_recursive fk_;
  KDL::TreeJntToJacSolver jac_;
  KDL::TreeIdSolver_RNE rne_, rne_without_gravity_;
  std::optional<KDL::ChainDynParam> dyn_;  // on chain_, which it keeps a reference to
  Eigen::VectorXd damping_, coulomb_;      // urdfdom's, dyngen's order
};

}  // namespace

std::unique_ptr<Peer> make_kdl_peer(const Robot& robot) { return std::make_unique<KdlPeer>(robot); }

KdlObjects load_kdl(const Robot& robot) {
  auto peer = std::make_unique<KdlPeer>(robot);
  KdlObjects out;
  out.tree = &peer->tree_;
  out.tree_index = peer->tree_index_;
  if (peer->chain_) {
    out.chain = &*peer->chain_;
    out.kdl_index = peer->chain_index_;
  }
  out.owner = std::move(peer);
  return out;
}

KDL::Vector kdl_gravity() { return kGravity; }

}  // namespace peers
