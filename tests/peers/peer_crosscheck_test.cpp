// # dyngen against MuJoCo, DART and Orocos KDL
//
// One executable per URDF in robots/urdf/ and robots/urdf/trees/ (see CMakeLists.txt): the
// generated header (dyngen run on the URDF at build time: the header of the numeric tests' _urdf
// or _tree variant, seen here through support/model_under_test.hpp so that this file is compiled
// once for all robots) against three independent dynamics libraries, each loading the same URDF
// file itself (KDL through a tree built here with urdfdom). At 100 random states (fixed seed; q
// uniform within the joint limits clipped to [-pi, pi], qd and qdd uniform in [-2, 2]) every peer
// must agree with dyngen to a relative error of 1e-9, ||dyngen - peer|| <= 1e-9 * max(1,
// ||peer||), Frobenius norm over the whole quantity, on:
//   the tool pose and Jacobian; every named frame's pose and world-aligned Jacobian (frame_poses,
//   frame_jacobians: every URDF link is a frame, compared with the peer's link frame of that
//   name, stacked); B(q); g(q); the inverse dynamics without friction (the generated
//   inverse_dynamics minus the generated friction(qd)); the same with a random wrench at every
//   frame (inverse_dynamics_with_wrenches, against each library's own external-force input); and
//   friction(qd) against the <dynamics damping friction> each library's URDF reader took.
// The worst error of each check is printed and recorded as the test property
// worst_relative_error. Measured, the same for all three peers to two digits: 1e-15 (panda,
// puma560, panda_with_fingers), 1e-11 .. 1e-10 (ur5, iiwa14, yumi: see "Angles" below); friction
// exactly 0. Urdfdom.* checks the header's joint order, kParent and kFrameLink against the tree
// urdfdom reads, which the peers, mapping by name, would not notice.
//
// ## Convention differences, and how each is neutralized
//
// - Joint order: each library numbers dofs its own way (body-tree order); every peer maps its
//   dofs to dyngen's kJointNames by joint name, and its link frames to kFrameNames by link name.
// - Trees: dyngen reads a URDF whole, depth first; its tool is the last joint's link (or the
//   link after the trailing fixed joints when the URDF's last joint in that order is one of
//   them): describe_robot (robot.cpp) finds the same link with urdfdom, in file order, and every
//   peer's forward_kinematics/jacobian is that link's frame. KDL gets a KDL::Tree (kdl_parser's
//   treeFromUrdfModel construction): TreeFkSolverPos_recursive, TreeJntToJacSolver and
//   TreeIdSolver_RNE for every robot; B and g from ChainDynParam when the tree is one chain, else
//   from TreeIdSolver_RNE (column j of B is the torque of qdd = e_j at rest without gravity).
// - <mimic> joints (each gripper's second finger): dyngen reads them as independent joints.
//   MuJoCo 2.2's URDF importer ignores <mimic> (no equality constraint; checked, m->neq = 0).
//   DART 6.12's loader makes them MIMIC actuators; they are switched to FORCE (every joint an
//   independent actuated dof). None of the compared quantities changes either way (checked):
//   DART enforces a mimic joint only in its constraint solver, which none of them runs.
// - Shapes: yumi.urdf and panda_with_fingers.urdf reference package:// meshes that are not in the
//   repository; MuJoCo refuses a model whose mesh it cannot open and DART 6.12 crashes on one, so
//   both get the URDF's text without <visual> and <collision> (urdf_without_geometry). Every link
//   with a shape there has an <inertial>, so no mass came from geometry either.
// - Gravity: dyngen's URDF import uses (0, 0, -9.81) m/s^2 in the root frame; every peer gets
//   exactly that vector (MuJoCo's default, set anyway; DART Skeleton::setGravity; KDL's solvers
//   take the gravitational acceleration itself, not the base's fictitious upward acceleration,
//   so the same vector is passed). Sign: dyngen's g(q) is the torque that holds the robot
//   still, +dU/dq. MuJoCo's bias force at rest (mj_rne without acceleration), DART's
//   getGravityForces and KDL's ChainDynParam::JntToGravity and TreeIdSolver_RNE all use that
//   sign: no flip.
// - Fixed base: DART's URDF loader gives the root link a FreeJoint (six more dofs) by default;
//   the loader option RootJointType::FIXED makes it a WeldJoint. MuJoCo and KDL fix the root.
//   The root link frame is every peer's world frame.
// - Links without <inertial> (iiwa14's iiwa_link_ee): massless in URDF, for dyngen, MuJoCo and
//   KDL; DART's loader gives them its mDefaultInertia, 1 kg and a unit inertia unless told
//   otherwise, so it is set to zero (before: B, g, tau off by up to 99 %).
// - Tool and link frames: dyngen's tool is a serial chain's tip link after the fixed joints
//   (panda_hand_tcp, ee_link, iiwa_link_ee, link6; the trees' panda_rightfinger and
//   gripper_l_finger_l), and every link is a named frame. MuJoCo's URDF import fuses links behind
//   fixed joints into their parents (compiler fusestatic="true" is its URDF default), which
//   removes those frames; the URDF is handed to MuJoCo with <mujoco><compiler
//   fusestatic="false"/></mujoco> added (in memory), so they stay as bodies welded to their
//   parents. DART keeps them as WeldJoint bodies, KDL as fixed segments. A root link named
//   "world" (iiwa14, yumi) is MuJoCo's world body and KDL's root segment but no body of DART's:
//   DART's checks leave that frame out (it is the base frame, the identity).
// - Jacobian layout: dyngen's rows are (linear; angular) of the tool origin in base-frame
//   components. DART's getWorldJacobian has the angular rows first: the two blocks are swapped.
//   MuJoCo's mj_jacBody returns the two 3 x n blocks separately. KDL's TreeJntToJacSolver
//   already matches (reference point the segment's origin, base-frame components).
// - Rotor inertia, damping, friction: dyngen's URDF import reads <dynamics damping friction> as
//   viscous and Coulomb friction (the trees have damping; the files of robots/urdf/ none) and no
//   rotor inertia, so B excludes them and inverse_dynamics includes F_v qd + F_s sgn(qd), which
//   the cross-check subtracts (the generated friction(qd)) before comparing the rigid-body
//   dynamics. Each peer keeps what its URDF reader took (MuJoCo's dof_damping and
//   dof_frictionloss, DART's damping coefficient and Coulomb friction, urdfdom's JointDynamics
//   for KDL, which has no friction) for the friction check and leaves it out of its dynamics:
//   MuJoCo's dof_armature (added to M's diagonal), dof_damping, dof_frictionloss and
//   jnt_stiffness are zeroed and mj_rne is called directly instead of mj_inverse, so no passive
//   or constraint force enters; DART: damping, spring and Coulomb friction zeroed and left out of
//   computeInverseDynamics; KDL: segment joints are built with zero joint inertia, damping and
//   stiffness.
// - Wrenches: dyngen's h_f is exerted by the robot on the environment at frame f (force, moment
//   about the frame origin, world axes) and adds J_f^T h_f. MuJoCo's mj_rne takes no Cartesian
//   force; mj_applyFT at the body origin gives its J^T h, added. DART's external forces act on
//   the body (computeInverseDynamics subtracts their J^T F): -h, world axes, at the origin. KDL's
//   TreeIdSolver_RNE subtracts the per-segment wrench in segment axes: -R^T h.
// - Inertia frames: URDF gives the inertia about the COM in the inertial frame (origin rpy).
//   dyngen and DART rotate it themselves; KDL wants it about the COM in the link frame, so the
//   KDL tree built here (kdl_parser's construction; Debian has no kdl_parser) rotates it,
//   R I R^T. MuJoCo stores principal moments and axes, and its compiler's 3x3 eigensolver stops
//   early: the panda's tensors came back off by up to 6e-8 relative, B by 2e-8. The MuJoCo peer
//   replaces them with the same diagonalization done to machine precision (mujoco_peer.cpp).
// - The PUMA's link 1 (mass 0, inertia diag(0, 0, 0.35)): MuJoCo's compiler rejects a moving
//   body with zero mass or with moments breaking A + B >= C, and its balanceinertia option would
//   change Izz. The link only turns about joint 1's base-fixed axis with its COM on it, so only
//   its moment about that axis enters any compared quantity; MuJoCo gets it with 1 kg and the
//   isotropic inertia 0.35 * 1 (same moment about the axis), see mujoco_peer.cpp. DART and KDL
//   take the link as it is (DART warns about the massless bodies on stderr; harmless here, it
//   only matters to its forward dynamics).
// - Angles: dyngen takes an rpy angle within 1e-9 rad of a multiple of pi/12 as exact, so the
//   iiwa's and the UR5's 1.57079632679 (pi/2 - 5e-12) and 3.14159265359 are pi/2 and pi for
//   dyngen; the peers use the file's doubles. That alone is the ur5, iiwa14 and yumi errors (up
//   to 1e-10, the UR5's g): with the angles written as the nearest doubles to pi/2 and pi, every
//   peer agrees with dyngen to 1e-15 on these robots too (yumi: pose 2e-15, B 1e-15, g 1e-15,
//   against 3e-11, 7e-12, 1e-11 as published). The files are not changed here: the peers must
//   read the same URDF as dyngen.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "peer.hpp"
#include "support/model_under_test.hpp"

namespace {

const dyngen_test::ModelUnderTest& model() { return dyngen_test::model_under_test(); }

const int kDof = model().dof;
const int kFrames = model().num_frames;
constexpr int kStates = 100;
constexpr double kRelativeTolerance = 1e-9;

using Vector6 = Eigen::Matrix<double, 6, 1>;

struct State {
  Eigen::VectorXd q, qd, qdd;
};

/// The same states for every peer and quantity.
const std::vector<State>& states() {
  static const std::vector<State> all = [] {
    std::mt19937 rng(20261213);
    std::vector<State> out;
    for (int s = 0; s < kStates; ++s) {
      State state{Eigen::VectorXd(kDof), Eigen::VectorXd(kDof), Eigen::VectorXd(kDof)};
      for (int i = 0; i < kDof; ++i) {
        const double lo = std::max(model().position_lower[i], -M_PI);
        const double hi = std::min(model().position_upper[i], M_PI);
        state.q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
        state.qd[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
        state.qdd[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
      }
      out.push_back(state);
    }
    return out;
  }();
  return all;
}

/// A wrench per state and named frame (forces in [-20, 20] N, moments in [-2, 2] N m), from a
/// generator of its own so that the states are those of every other check.
const std::vector<std::vector<Vector6>>& wrenches() {
  static const std::vector<std::vector<Vector6>> all = [] {
    std::mt19937 rng(20261217);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<std::vector<Vector6>> out(kStates, std::vector<Vector6>(kFrames));
    for (std::vector<Vector6>& state : out)
      for (Vector6& h : state)
        for (int k = 0; k < 6; ++k) h[k] = (k < 3 ? 20.0 : 2.0) * unit(rng);
    return out;
  }();
  return all;
}

// dyngen's generated functions, as Eigen matrices (the arrays are row-major).
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::MatrixXd dyngen_pose(const State& s) {
  RowMajor pose(4, 4);
  model().forward_kinematics(s.q.data(), pose.data());
  return pose;
}

Eigen::MatrixXd dyngen_jacobian(const State& s) {
  RowMajor j(6, kDof);
  model().jacobian(s.q.data(), j.data());
  return j;
}

Eigen::MatrixXd dyngen_mass_matrix(const State& s) {
  RowMajor b(kDof, kDof);
  model().mass_matrix(s.q.data(), b.data());
  return b;
}

Eigen::MatrixXd dyngen_gravity(const State& s) {
  Eigen::VectorXd g(kDof);
  model().gravity(s.q.data(), g.data());
  return g;
}

Eigen::VectorXd dyngen_friction(const Eigen::VectorXd& qd) {
  Eigen::VectorXd f(kDof);
  model().friction(qd.data(), f.data());
  return f;
}

/// The rigid-body inverse dynamics: the generated function minus the generated friction(qd) (the
/// peers report their URDF readers' friction apart, see friction()).
Eigen::MatrixXd dyngen_inverse_dynamics(const State& s) {
  Eigen::VectorXd tau(kDof);
  model().inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
  return tau - dyngen_friction(s.qd);
}

/// The rows of the named frames `frames` (indices into kFrameNames) out of a stacked frame_*
/// result with `rows` rows per frame.
Eigen::MatrixXd frame_rows(const RowMajor& all, int rows, const std::vector<int>& frames) {
  Eigen::MatrixXd out(rows * static_cast<int>(frames.size()), all.cols());
  for (std::size_t k = 0; k < frames.size(); ++k)
    out.middleRows(rows * static_cast<int>(k), rows) = all.middleRows(rows * frames[k], rows);
  return out;
}

using Factory = std::unique_ptr<peers::Peer> (*)(const peers::Robot&);

peers::Robot robot() {
  return peers::describe_robot(
      model().robot_file,
      std::vector<std::string>(model().joint_names, model().joint_names + kDof));
}

class CrossCheck : public ::testing::Test {
 protected:
  CrossCheck(const char* name, Factory make) : name_(name), peer_(make(robot())) {}

  /// dyngen's and the peer's value of one quantity at every state; fails on the worst relative
  /// error if it exceeds the tolerance, and reports it either way.
  void expect_agreement(const char* quantity,
                        const std::function<Eigen::MatrixXd(int state)>& dyngen,
                        const std::function<Eigen::MatrixXd(int state)>& peer) {
    double worst = 0.0;
    int worst_state = 0;
    Eigen::MatrixXd worst_dyngen, worst_peer;
    for (int s = 0; s < kStates; ++s) {
      const Eigen::MatrixXd a = dyngen(s);
      const Eigen::MatrixXd b = peer(s);
      ASSERT_EQ(a.rows(), b.rows());
      ASSERT_EQ(a.cols(), b.cols());
      const double error = (a - b).norm() / std::max(1.0, b.norm());
      if (!(error <= worst)) {  // NaN counts as the worst
        worst = error;
        worst_state = s;
        worst_dyngen = a;
        worst_peer = b;
      }
    }
    RecordProperty("worst_relative_error", std::to_string(worst));
    std::printf("%s %s %s: worst relative error %.2e over %d states\n", model().robot_name, name_,
                quantity, worst, kStates);
    EXPECT_LE(worst, kRelativeTolerance)
        << quantity << " at state " << worst_state
        << "\nq = " << states()[worst_state].q.transpose() << "\ndyngen:\n"
        << worst_dyngen << "\n"
        << name_ << ":\n"
        << worst_peer;
  }

  /// Same, with the state itself.
  void expect_agreement(const char* quantity,
                        const std::function<Eigen::MatrixXd(const State&)>& dyngen,
                        const std::function<Eigen::MatrixXd(const State&)>& peer) {
    expect_agreement(
        quantity, [&](int s) { return dyngen(states()[s]); },
        [&](int s) { return peer(states()[s]); });
  }

  /// The named frames (indices into kFrameNames) the peer has as link frames: all of them but,
  /// possibly, frames on the base (DART's world link). Fails if a frame on a moving link is
  /// missing, which would leave it unchecked.
  std::vector<int> shared_frames() {
    std::vector<int> out;
    for (int f = 0; f < kFrames; ++f) {
      const std::string name = model().frame_names[f];
      if (peer_->has_link(name))
        out.push_back(f);
      else if (model().frame_link[f] >= 0)
        ADD_FAILURE() << name_ << " has no frame for link " << name;
      else
        std::printf("%s %s: no frame for the base link %s, not compared\n", model().robot_name,
                    name_, name.c_str());
    }
    return out;
  }

  void check_forward_kinematics() {
    expect_agreement("forward_kinematics", dyngen_pose,
                     [this](const State& s) { return peer_->forward_kinematics(s.q); });
  }
  void check_jacobian() {
    expect_agreement("jacobian", dyngen_jacobian,
                     [this](const State& s) { return peer_->jacobian(s.q); });
  }
  // Every named frame (every URDF link) the peer has: the stacked 4x4 poses and 6 x n Jacobians.
  void check_frame_poses() {
    if (!model().frame_poses) GTEST_SKIP() << "the header has no named frames";
    const std::vector<int> frames = shared_frames();
    expect_agreement(
        "frame_poses",
        [&](const State& s) {
          RowMajor all(4 * kFrames, 4);
          model().frame_poses(s.q.data(), all.data());
          return frame_rows(all, 4, frames);
        },
        [&](const State& s) {
          Eigen::MatrixXd out(4 * static_cast<int>(frames.size()), 4);
          for (std::size_t k = 0; k < frames.size(); ++k)
            out.middleRows<4>(4 * static_cast<int>(k)) =
                peer_->link_pose(s.q, model().frame_names[frames[k]]);
          return out;
        });
  }
  void check_frame_jacobians() {
    if (!model().frame_jacobians) GTEST_SKIP() << "the header has no named frames";
    const std::vector<int> frames = shared_frames();
    expect_agreement(
        "frame_jacobians",
        [&](const State& s) {
          RowMajor all(6 * kFrames, kDof);
          model().frame_jacobians(s.q.data(), all.data());
          return frame_rows(all, 6, frames);
        },
        [&](const State& s) {
          Eigen::MatrixXd out(6 * static_cast<int>(frames.size()), kDof);
          for (std::size_t k = 0; k < frames.size(); ++k)
            out.middleRows<6>(6 * static_cast<int>(k)) =
                peer_->link_jacobian(s.q, model().frame_names[frames[k]]);
          return out;
        });
  }
  void check_mass_matrix() {
    expect_agreement("mass_matrix", dyngen_mass_matrix,
                     [this](const State& s) { return peer_->mass_matrix(s.q); });
  }
  void check_gravity() {
    expect_agreement("gravity", dyngen_gravity,
                     [this](const State& s) -> Eigen::MatrixXd { return peer_->gravity(s.q); });
  }
  void check_inverse_dynamics() {
    expect_agreement("inverse_dynamics", dyngen_inverse_dynamics,
                     [this](const State& s) -> Eigen::MatrixXd {
                       return peer_->inverse_dynamics(s.q, s.qd, s.qdd);
                     });
  }
  // A wrench at every named frame the peer has (none elsewhere): the generated
  // inverse_dynamics_with_wrenches (minus its friction) against the peer's own way of adding them.
  void check_inverse_dynamics_with_wrenches() {
    if (!model().inverse_dynamics_with_wrenches) GTEST_SKIP() << "the header has no named frames";
    const std::vector<int> frames = shared_frames();
    expect_agreement(
        "inverse_dynamics_with_wrenches",
        [&](int s) -> Eigen::MatrixXd {
          const State& state = states()[s];
          RowMajor h = RowMajor::Zero(kFrames, 6);
          for (const int f : frames) h.row(f) = wrenches()[s][f].transpose();
          Eigen::VectorXd tau(kDof);
          model().inverse_dynamics_with_wrenches(state.q.data(), state.qd.data(), state.qdd.data(),
                                                 h.data(), tau.data());
          return tau - dyngen_friction(state.qd);
        },
        [&](int s) -> Eigen::MatrixXd {
          const State& state = states()[s];
          std::vector<peers::LinkWrench> on_links;
          for (const int f : frames)
            on_links.emplace_back(model().frame_names[f], wrenches()[s][f]);
          return peer_->inverse_dynamics_with_wrenches(state.q, state.qd, state.qdd, on_links);
        });
  }
  // dyngen's friction(qd) (a URDF's <dynamics damping friction> as F_v and F_s) against the
  // coefficients the peer's URDF reader took.
  void check_friction() {
    expect_agreement(
        "friction", [](const State& s) -> Eigen::MatrixXd { return dyngen_friction(s.qd); },
        [this](const State& s) -> Eigen::MatrixXd { return peer_->friction(s.qd); });
  }

 private:
  const char* name_;
  std::unique_ptr<peers::Peer> peer_;
};

class MuJoCo : public CrossCheck {
 protected:
  MuJoCo() : CrossCheck("MuJoCo", peers::make_mujoco_peer) {}
};

class DART : public CrossCheck {
 protected:
  DART() : CrossCheck("DART", peers::make_dart_peer) {}
};

class KDL : public CrossCheck {
 protected:
  KDL() : CrossCheck("KDL", peers::make_kdl_peer) {}
};

TEST_F(MuJoCo, ForwardKinematics) { check_forward_kinematics(); }
TEST_F(MuJoCo, Jacobian) { check_jacobian(); }
TEST_F(MuJoCo, FramePoses) { check_frame_poses(); }
TEST_F(MuJoCo, FrameJacobians) { check_frame_jacobians(); }
TEST_F(MuJoCo, MassMatrix) { check_mass_matrix(); }
TEST_F(MuJoCo, Gravity) { check_gravity(); }
TEST_F(MuJoCo, InverseDynamics) { check_inverse_dynamics(); }
TEST_F(MuJoCo, InverseDynamicsWithWrenches) { check_inverse_dynamics_with_wrenches(); }
TEST_F(MuJoCo, Friction) { check_friction(); }

TEST_F(DART, ForwardKinematics) { check_forward_kinematics(); }
TEST_F(DART, Jacobian) { check_jacobian(); }
TEST_F(DART, FramePoses) { check_frame_poses(); }
TEST_F(DART, FrameJacobians) { check_frame_jacobians(); }
TEST_F(DART, MassMatrix) { check_mass_matrix(); }
TEST_F(DART, Gravity) { check_gravity(); }
TEST_F(DART, InverseDynamics) { check_inverse_dynamics(); }
TEST_F(DART, InverseDynamicsWithWrenches) { check_inverse_dynamics_with_wrenches(); }
TEST_F(DART, Friction) { check_friction(); }

TEST_F(KDL, ForwardKinematics) { check_forward_kinematics(); }
TEST_F(KDL, Jacobian) { check_jacobian(); }
TEST_F(KDL, FramePoses) { check_frame_poses(); }
TEST_F(KDL, FrameJacobians) { check_frame_jacobians(); }
TEST_F(KDL, MassMatrix) { check_mass_matrix(); }
TEST_F(KDL, Gravity) { check_gravity(); }
TEST_F(KDL, InverseDynamics) { check_inverse_dynamics(); }
TEST_F(KDL, InverseDynamicsWithWrenches) { check_inverse_dynamics_with_wrenches(); }
TEST_F(KDL, Friction) { check_friction(); }

// The tree as urdfdom reads the URDF against the header's metadata: kJointNames in the order
// dyngen documents (depth first, each link's joints in file order), kParent, and kFrameLink of
// every named frame that is a URDF link. The peers map joints and frames by name, so an error here
// would not show in their checks.
TEST(Urdfdom, JointOrderParentsAndFrameLinksMatchTheHeader) {
  const peers::Robot urdf = robot();
  const std::vector<std::string> names(model().joint_names, model().joint_names + kDof);
  EXPECT_EQ(names, urdf.depth_first_joints);
  EXPECT_EQ(std::vector<int>(model().parent, model().parent + kDof), urdf.parent);
  int links = 0;
  for (int f = 0; f < kFrames; ++f) {
    const auto found = urdf.link_joint.find(model().frame_names[f]);
    if (found == urdf.link_joint.end()) continue;  // not a link (none such in a URDF's header)
    ++links;
    EXPECT_EQ(model().frame_link[f], found->second) << model().frame_names[f];
  }
  EXPECT_EQ(links, kFrames) << "every named frame of a URDF's header is one of its links";
}

}  // namespace
