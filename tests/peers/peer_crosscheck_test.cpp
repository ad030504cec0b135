// # dyngen against MuJoCo, DART and Orocos KDL
//
// One executable per URDF in robots/urdf/ (see CMakeLists.txt): the generated header (dyngen run
// on the URDF at build time: the header of the numeric tests' _urdf variant, seen here through
// support/model_under_test.hpp so that this file is compiled once for all robots) against three
// independent dynamics libraries, each loading the same URDF file itself (KDL through a chain
// built here with urdfdom). At 100 random states (fixed seed; q uniform within the joint limits
// clipped to [-pi, pi], qd and qdd uniform in [-2, 2]) every peer must agree with dyngen on the
// tool pose, the Jacobian, B(q), g(q) and the inverse dynamics to a relative error of 1e-9:
// ||dyngen - peer|| <= 1e-9 * max(1, ||peer||), Frobenius norm over the whole quantity. The worst
// error of each check is printed and recorded as the test property worst_relative_error. Measured:
// 1e-15 (panda, puma560) and 1e-11 .. 1e-10 (ur5, iiwa14, see "Angles" below), the same for all
// three peers.
//
// ## Convention differences, and how each is neutralized
//
// - Joint order: each library numbers dofs its own way (body-tree order); every peer maps its
//   dofs to dyngen's kJointNames by joint name.
// - Gravity: dyngen's URDF import uses (0, 0, -9.81) m/s^2 in the root frame; every peer gets
//   exactly that vector (MuJoCo's default, set anyway; DART Skeleton::setGravity; KDL's solvers
//   take the gravitational acceleration itself, not the base's fictitious upward acceleration,
//   so the same vector is passed). Sign: dyngen's g(q) is the torque that holds the robot
//   still, +dU/dq. MuJoCo's bias force at rest (mj_rne without acceleration), DART's
//   getGravityForces and KDL's ChainDynParam::JntToGravity all use that sign: no flip.
// - Fixed base: DART's URDF loader gives the root link a FreeJoint (six more dofs) by default;
//   the loader option RootJointType::FIXED makes it a WeldJoint. MuJoCo and KDL fix the root.
//   The root link frame is every peer's world frame.
// - Links without <inertial> (iiwa14's iiwa_link_ee): massless in URDF, for dyngen, MuJoCo and
//   KDL; DART's loader gives them its mDefaultInertia, 1 kg and a unit inertia unless told
//   otherwise, so it is set to zero (before: B, g, tau off by up to 99 %).
// - Tool frame: dyngen's tool is the chain's tip link after the fixed joints (panda_hand_tcp,
//   ee_link, iiwa_link_ee, link6). MuJoCo's URDF import fuses links behind fixed joints into
//   their parents (compiler fusestatic="true" is its URDF default), which removes those tool
//   frames; the URDF is handed to MuJoCo with <mujoco><compiler fusestatic="false"/></mujoco>
//   added (in memory), so they stay as bodies welded to their parents. DART keeps them as
//   WeldJoint bodies, KDL as fixed segments.
// - Jacobian layout: dyngen's rows are (linear; angular) of the tool origin in base-frame
//   components. DART's getWorldJacobian has the angular rows first: the two blocks are swapped.
//   MuJoCo's mj_jacBody returns the two 3 x n blocks separately. KDL's ChainJntToJacSolver
//   already matches (reference point the tip origin, base-frame components).
// - Rotor inertia, damping, friction: dyngen's URDF import reads none (these URDFs have none),
//   so B excludes them. MuJoCo's dof_armature (added to M's diagonal), dof_damping,
//   dof_frictionloss and jnt_stiffness are zeroed; mj_rne is called directly instead of
//   mj_inverse, so no passive or constraint force enters. DART: damping, spring and Coulomb
//   friction zeroed and left out of computeInverseDynamics. KDL: segment joints are built with
//   zero joint inertia, damping and stiffness.
// - Inertia frames: URDF gives the inertia about the COM in the inertial frame (origin rpy).
//   dyngen and DART rotate it themselves; KDL wants it about the COM in the link frame, so the
//   KDL chain built here (kdl_parser's construction; Debian has no kdl_parser) rotates it,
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
//   dyngen; the peers use the file's doubles. That alone is the ur5 and iiwa14 errors (up to
//   1e-10, the UR5's g): with the angles written as the nearest doubles to pi/2 and pi, every
//   peer agrees with dyngen to 1e-15 on these robots too. The files are not changed here: the
//   peers must read the same URDF as dyngen.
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
constexpr int kStates = 100;
constexpr double kRelativeTolerance = 1e-9;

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

Eigen::MatrixXd dyngen_inverse_dynamics(const State& s) {
  Eigen::VectorXd tau(kDof);
  model().inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
  return tau;
}

using Factory = std::unique_ptr<peers::Peer> (*)(const peers::Robot&);

class CrossCheck : public ::testing::Test {
 protected:
  CrossCheck(const char* name, Factory make) : name_(name), peer_(make(robot())) {}

  static peers::Robot robot() {
    return peers::describe_robot(
        model().robot_file,
        std::vector<std::string>(model().joint_names, model().joint_names + kDof));
  }

  /// dyngen's and the peer's value of one quantity at every state; fails on the worst relative
  /// error if it exceeds the tolerance, and reports it either way.
  void expect_agreement(const char* quantity,
                        const std::function<Eigen::MatrixXd(const State&)>& dyngen,
                        const std::function<Eigen::MatrixXd(const State&)>& peer) {
    double worst = 0.0;
    int worst_state = 0;
    Eigen::MatrixXd worst_dyngen, worst_peer;
    for (int s = 0; s < kStates; ++s) {
      const Eigen::MatrixXd a = dyngen(states()[s]);
      const Eigen::MatrixXd b = peer(states()[s]);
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

  void check_forward_kinematics() {
    expect_agreement("forward_kinematics", dyngen_pose,
                     [this](const State& s) { return peer_->forward_kinematics(s.q); });
  }
  void check_jacobian() {
    expect_agreement("jacobian", dyngen_jacobian,
                     [this](const State& s) { return peer_->jacobian(s.q); });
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
TEST_F(MuJoCo, MassMatrix) { check_mass_matrix(); }
TEST_F(MuJoCo, Gravity) { check_gravity(); }
TEST_F(MuJoCo, InverseDynamics) { check_inverse_dynamics(); }

TEST_F(DART, ForwardKinematics) { check_forward_kinematics(); }
TEST_F(DART, Jacobian) { check_jacobian(); }
TEST_F(DART, MassMatrix) { check_mass_matrix(); }
TEST_F(DART, Gravity) { check_gravity(); }
TEST_F(DART, InverseDynamics) { check_inverse_dynamics(); }

TEST_F(KDL, ForwardKinematics) { check_forward_kinematics(); }
TEST_F(KDL, Jacobian) { check_jacobian(); }
TEST_F(KDL, MassMatrix) { check_mass_matrix(); }
TEST_F(KDL, Gravity) { check_gravity(); }
TEST_F(KDL, InverseDynamics) { check_inverse_dynamics(); }

}  // namespace
