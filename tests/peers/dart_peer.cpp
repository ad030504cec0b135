// DART as a peer: dart::utils::DartLoader builds a Skeleton from the same URDF (its text without
// shapes, see urdf_without_geometry).
// Not <dart/dart.hpp>: Debian's package strips dart/external/ikfast, which dart.hpp includes.
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <stdexcept>
#include <vector>

#include "peer.hpp"
#include "peer_objects.hpp"

namespace peers {

namespace {

class DartPeer final : public Peer {
 public:
  friend DartObjects peers::load_dart(const Robot& robot);

  explicit DartPeer(const Robot& robot) {
    // DartLoader attaches the root link to the world with a FreeJoint (six extra dofs) unless
    // told otherwise; dyngen's base is fixed, so ask for a WeldJoint. (A root link named
    // "world", as iiwa14's and yumi's, is the world itself and its child keeps its fixed URDF
    // joint.)
    dart::utils::DartLoader::Options options;
    options.mDefaultRootJointType = dart::utils::DartLoader::RootJointType::FIXED;
    // A link without <inertial> is massless in URDF (and for dyngen, MuJoCo and KDL), but DART
    // gives it mDefaultInertia, 1 kg with a unit inertia unless told otherwise: iiwa14's
    // iiwa_link_ee would weigh 1 kg.
    options.mDefaultInertia =
        dart::dynamics::Inertia(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
    dart::utils::DartLoader loader(options);
    skeleton_ = loader.parseSkeletonString(urdf_without_geometry(robot.urdf_path),
                                           dart::common::Uri(robot.urdf_path));
    if (!skeleton_) throw std::runtime_error("DART could not load " + robot.urdf_path);
    skeleton_->setGravity(Eigen::Vector3d(0.0, 0.0, -9.81));

    if (skeleton_->getNumDofs() != robot.joint_names.size())
      throw std::runtime_error("DART peer: the skeleton has a different number of dofs");
    // DART numbers dofs in body-tree order; map them to dyngen's order by name.
    damping_.resize(static_cast<Eigen::Index>(robot.joint_names.size()));
    coulomb_.resize(damping_.size());
    for (const std::string& name : robot.joint_names) {
      dart::dynamics::Joint* joint = skeleton_->getJoint(name);
      if (!joint || joint->getNumDofs() != 1)
        throw std::runtime_error("DART peer: no one-dof joint " + name);
      // DART's loader (6.12) makes a <mimic> joint a MIMIC actuator, which follows its leader;
      // dyngen models every joint as an independent actuated dof, so make it a FORCE joint.
      joint->setActuatorType(dart::dynamics::Joint::FORCE);
      // Damping, spring and Coulomb friction stay out of computeInverseDynamics (its flags are
      // false) and out of M and g; the loader's damping and friction are kept for friction(),
      // then zeroed.
      dart::dynamics::DegreeOfFreedom* dof = joint->getDof(0);
      const Eigen::Index i = static_cast<Eigen::Index>(dof_index_.size());
      damping_[i] = dof->getDampingCoefficient();
      coulomb_[i] = dof->getCoulombFriction();
      dof->setDampingCoefficient(0.0);
      dof->setSpringStiffness(0.0);
      dof->setCoulombFriction(0.0);
      dof_index_.push_back(static_cast<int>(dof->getIndexInSkeleton()));
    }
    // The base frame is DART's world frame: the welded root link sits at its origin.
    tool_ = body(robot.tip_link);
  }

  Eigen::Matrix4d forward_kinematics(const Eigen::VectorXd& q) override {
    skeleton_->setPositions(to_dart(q));
    return tool_->getWorldTransform().matrix();
  }

  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) override { return body_jacobian(q, tool_); }

  bool has_link(const std::string& link) const override {
    return skeleton_->getBodyNode(link) != nullptr;
  }

  Eigen::Matrix4d link_pose(const Eigen::VectorXd& q, const std::string& link) override {
    skeleton_->setPositions(to_dart(q));
    return body(link)->getWorldTransform().matrix();
  }

  Eigen::MatrixXd link_jacobian(const Eigen::VectorXd& q, const std::string& link) override {
    return body_jacobian(q, body(link));
  }

  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) override {
    skeleton_->setPositions(to_dart(q));
    const Eigen::MatrixXd& m = skeleton_->getMassMatrix();
    Eigen::MatrixXd b(dof_index_.size(), dof_index_.size());
    for (std::size_t i = 0; i < dof_index_.size(); ++i)
      for (std::size_t j = 0; j < dof_index_.size(); ++j) b(i, j) = m(dof_index_[i], dof_index_[j]);
    return b;
  }

  Eigen::VectorXd gravity(const Eigen::VectorXd& q) override {
    skeleton_->setPositions(to_dart(q));
    return from_dart(skeleton_->getGravityForces());
  }

  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) override {
    return inverse_dynamics_with_wrenches(q, qd, qdd, {});
  }

  // DART's external forces act *on* a body (BodyNode::setExtForce/setExtTorque; the force at an
  // offset from the body origin, the torque about it) and computeInverseDynamics then returns the
  // joint forces that produce the motion with them acting: ID - J^T F_ext. The robot exerting h
  // on the environment is the environment exerting -h on the robot.
  Eigen::VectorXd inverse_dynamics_with_wrenches(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd,
                                                 const std::vector<LinkWrench>& wrenches) override {
    skeleton_->setPositions(to_dart(q));
    skeleton_->setVelocities(to_dart(qd));
    skeleton_->setAccelerations(to_dart(qdd));
    skeleton_->clearExternalForces();
    for (const auto& [link, wrench] : wrenches) {
      dart::dynamics::BodyNode* node = body(link);
      node->addExtForce(-wrench.head<3>(), Eigen::Vector3d::Zero(), /*isForceLocal=*/false,
                        /*isOffsetLocal=*/true);
      node->addExtTorque(-wrench.tail<3>(), /*isLocal=*/false);
    }
    skeleton_->computeInverseDynamics(/*withExternalForces=*/!wrenches.empty(),
                                      /*withDampingForces=*/false,
                                      /*withSpringForces=*/false);
    skeleton_->clearExternalForces();
    return from_dart(skeleton_->getForces());
  }

  Eigen::VectorXd friction(const Eigen::VectorXd& qd) override {
    return viscous_and_coulomb(damping_, coulomb_, qd);
  }

 private:
  dart::dynamics::BodyNode* body(const std::string& link) const {
    dart::dynamics::BodyNode* node = skeleton_->getBodyNode(link);
    if (!node) throw std::runtime_error("DART peer: no body " + link);
    return node;
  }

  // DART's spatial Jacobians put the angular rows first (rows 0-2 angular, 3-5 linear);
  // getWorldJacobian's reference point is the body origin and both parts are in world
  // coordinates, so only the two row blocks swap.
  Eigen::MatrixXd body_jacobian(const Eigen::VectorXd& q, const dart::dynamics::BodyNode* node) {
    skeleton_->setPositions(to_dart(q));
    const dart::math::Jacobian dart_j = skeleton_->getWorldJacobian(node);
    Eigen::MatrixXd j(6, dof_index_.size());
    for (std::size_t i = 0; i < dof_index_.size(); ++i) {
      j.block<3, 1>(0, i) = dart_j.block<3, 1>(3, dof_index_[i]);
      j.block<3, 1>(3, i) = dart_j.block<3, 1>(0, dof_index_[i]);
    }
    return j;
  }

  Eigen::VectorXd to_dart(const Eigen::VectorXd& v) const {
    Eigen::VectorXd out(v.size());
    for (std::size_t i = 0; i < dof_index_.size(); ++i) out[dof_index_[i]] = v[i];
    return out;
  }

  Eigen::VectorXd from_dart(const Eigen::VectorXd& v) const {
    Eigen::VectorXd out(v.size());
    for (std::size_t i = 0; i < dof_index_.size(); ++i) out[i] = v[dof_index_[i]];
    return out;
  }

  dart::dynamics::SkeletonPtr skeleton_;
  std::vector<int> dof_index_;         // DART's index of dyngen's joint i
  Eigen::VectorXd damping_, coulomb_;  // as the loader read them, dyngen's order
  dart::dynamics::BodyNode* tool_ = nullptr;
};

}  // namespace

std::unique_ptr<Peer> make_dart_peer(const Robot& robot) {
  return std::make_unique<DartPeer>(robot);
}

DartObjects load_dart(const Robot& robot) {
  auto peer = std::make_unique<DartPeer>(robot);
  DartObjects out;
  out.skeleton = peer->skeleton_;
  out.dof_index = peer->dof_index_;
  out.tool = peer->tool_;
  out.owner = std::move(peer);
  return out;
}

}  // namespace peers
