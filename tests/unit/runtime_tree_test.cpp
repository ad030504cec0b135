// The runtime over kinematic trees (dyngen/chain.hpp: ChainJoint::parent, Chain::frames,
// Chain::base): hand-built trees with two branches on the base, a branch off a middle link,
// prismatic joints and off-axis rotors, checked against the serial chain they extend, against
// the Lagrange equations of their body-by-body energies (Siciliano et al., *Robotics*, Sec. 7.1),
// and the frame Jacobians, Jdot qd and frame wrenches against finite differences and J^T h.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dyngen/forward_dynamics.hpp"
#include "dyngen/kinematics.hpp"
#include "dyngen/model.hpp"
#include "dyngen/rnea.hpp"
#include "runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

struct TreeShape {
  const char* kinds;
  std::vector<int> parents;
};

/// Two branches on the base (joints 0 and 4), two joints on the middle link 1 (2 and 3), a
/// prismatic joint in each branch; a star on link 0; a prismatic root with a branch on each of
/// its two children; a serial chain written out with kPreviousJoint.
const TreeShape kShapes[] = {
    {"RPRRRPR", {kBaseLink, 0, 1, 1, kBaseLink, 4, 2}},
    {"RRRR", {kBaseLink, 0, 0, 0}},
    {"PRRPR", {kBaseLink, 0, 0, 1, 2}},
    {"RPR", {kPreviousJoint, kPreviousJoint, kPreviousJoint}},
};

/// A random tree of the given shape (random_chain's joints, rotors, friction, gravity and tool)
/// with a frame on every link and one on the base.
Chain random_tree(Random& rng, const TreeShape& shape) {
  Chain chain = random_chain(rng, shape.kinds);
  for (int i = 0; i < chain.dof(); ++i) {
    chain.joints[i].parent = shape.parents[i];
    chain.joints[i].name = "joint" + std::to_string(i);
  }
  for (int link = kBaseLink; link < chain.dof(); ++link)
    chain.frames.push_back(Frame{"frame_on_" + std::to_string(link), link, rng.isometry(0.4)});
  return chain;
}

/// Whether joint `ancestor` moves the link of joint i (i itself included).
bool moves(const Chain& chain, int ancestor, int i) {
  for (int k = i; k >= 0; k = chain.parent(k))
    if (k == ancestor) return true;
  return false;
}

InverseDynamicsOptions without_friction() {
  InverseDynamicsOptions options;
  options.include_friction = false;
  return options;
}

/// Fourth-order central difference of f at 0 (evaluated into f's own type, not left as an Eigen
/// expression of temporaries).
template <class F>
auto derivative(const F& f, double h) -> decltype(f(0.0)) {
  return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
}

/// The axial vector of the (numerically) skew matrix s.
Eigen::Vector3d axial(const Eigen::Matrix3d& s) {
  return Eigen::Vector3d(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1)) / 2.0;
}

/// The twist Jacobian of a pose function by finite differences: [pdot; omega] per joint, world
/// axes (omega the axial vector of Rdot R^T) or local axes ([R^T pdot; axial(R^T Rdot)]).
template <class Pose>
Eigen::Matrix<double, 6, Eigen::Dynamic> numeric_jacobian(const Pose& pose,
                                                          const Eigen::VectorXd& q,
                                                          JacobianFrame axes) {
  const int n = static_cast<int>(q.size());
  const Eigen::Matrix3d r = pose(q).linear();
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
    const Eigen::Vector3d p_dot =
        derivative([&](double t) { return Eigen::Vector3d(pose(q + t * e).translation()); }, 1e-3);
    const Eigen::Matrix3d r_dot =
        derivative([&](double t) { return Eigen::Matrix3d(pose(q + t * e).linear()); }, 1e-3);
    if (axes == JacobianFrame::kLocalWorldAligned) {
      jacobian.col(i) << p_dot, axial(r_dot * r.transpose());
    } else {
      jacobian.col(i) << r.transpose() * p_dot, axial(r.transpose() * r_dot);
    }
  }
  return jacobian;
}

/// The Lagrange equations (Sec. 7.1) tau_i = d/dt (dT/dqd_i) - dT/dq_i + dU/dq_i by finite
/// differences of kinetic_energy() and potential_energy() along q(t) = q + t qd + t^2/2 qdd.
Eigen::VectorXd lagrange_torques(const Chain& chain, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = chain.dof();
  constexpr double kStep = 1e-3;
  Eigen::VectorXd tau(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
    // T is quadratic in qd: the central difference in qd is exact for any step.
    const auto dT_dqd = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      return (kinetic_energy(chain, qq, vv + e) - kinetic_energy(chain, qq, vv - e)) / 2.0;
    };
    tau[i] =
        derivative([&](double t) { return dT_dqd(q + t * qd + 0.5 * t * t * qdd, qd + t * qdd); },
                   kStep) -
        derivative([&](double t) { return kinetic_energy(chain, q + t * e, qd); }, kStep) +
        derivative([&](double t) { return potential_energy(chain, q + t * e); }, kStep);
  }
  return tau;
}

Vector6 random_wrench(Random& rng) {
  Vector6 h;
  h << rng.vector(20.0), rng.vector(5.0);
  return h;
}

Eigen::Matrix<double, 6, 6> block_rotation(const Eigen::Matrix3d& r) {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.topLeftCorner<3, 3>() = r;
  m.bottomRightCorner<3, 3>() = r;
  return m;
}

TEST(RuntimeTree, MasslessBranchesChangeNothing) {
  // A serial chain c0..c3, and the tree of the same joints with two massless, rotorless extra
  // joints: x on link c1 (beside c2) and y on the base. The shared joints' B, g and tau are
  // those of the chain, whatever the extra joints do; the extra rows and columns are zero.
  Random rng(71);
  for (int k = 0; k < 4; ++k) {
    const Chain chain = random_chain(rng, k % 2 == 0 ? "RPRR" : "PRRP");
    Chain tree = chain;
    tree.joints.clear();
    ChainJoint extra = random_chain(rng, "R").joints[0];
    extra.mass = 0;
    extra.inertia.setZero();
    extra.rotor = RotorParameters{};
    extra.viscous = extra.coulomb_positive = extra.coulomb_negative = 0;
    const int shared[] = {0, 1, 3, 5};  // c0..c3 in the tree
    ChainJoint c[4];
    for (int i = 0; i < 4; ++i) c[i] = chain.joints[i];
    c[0].parent = kBaseLink;
    c[1].parent = 0;
    c[2].parent = 1;
    c[3].parent = 3;
    ChainJoint x = extra, y = extra;
    x.parent = 1;
    y.parent = kBaseLink;
    y.kind = JointKind::kPrismatic;
    tree.joints = {c[0], c[1], x, c[2], y, c[3]};

    const Eigen::VectorXd q = random_q(chain, rng), qd = rng.vector(4, 2.0),
                          qdd = rng.vector(4, 3.0);
    Eigen::VectorXd tq = random_q(tree, rng), tqd = rng.vector(6, 2.0), tqdd = rng.vector(6, 3.0);
    for (int i = 0; i < 4; ++i) {
      tq[shared[i]] = q[i];
      tqd[shared[i]] = qd[i];
      tqdd[shared[i]] = qdd[i];
    }
    const Eigen::MatrixXd b = mass_matrix(tree, tq), b_chain = mass_matrix(chain, q);
    const Eigen::VectorXd g = gravity_torque(tree, tq), g_chain = gravity_torque(chain, q);
    const Eigen::VectorXd tau = inverse_dynamics(tree, tq, tqd, tqdd),
                          tau_chain = inverse_dynamics(chain, q, qd, qdd);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian = geometric_jacobian(tree, tq),
                                                   jacobian_chain = geometric_jacobian(chain, q);
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(near_relative(g[shared[i]], g_chain[i], 1e-10, g_chain.norm()));
      EXPECT_TRUE(near_relative(tau[shared[i]], tau_chain[i], 1e-10, tau_chain.norm()));
      EXPECT_TRUE(near_relative(jacobian.col(shared[i]), jacobian_chain.col(i), 1e-13, 1.0));
      for (int j = 0; j < 4; ++j)
        EXPECT_TRUE(near_relative(b(shared[i], shared[j]), b_chain(i, j), 1e-10, b_chain.norm()));
    }
    for (const int extra_joint : {2, 4}) {
      EXPECT_NEAR(b.row(extra_joint).norm() + b.col(extra_joint).norm(), 0.0, 1e-12);
      EXPECT_NEAR(tau[extra_joint], 0.0, 1e-10 * tau_chain.norm());
      EXPECT_TRUE(jacobian.col(extra_joint).isZero(0.0));
    }
    // The tool is on the last joint's link, c3 in both.
    EXPECT_TRUE(near_relative(Eigen::Matrix4d(forward_kinematics(tree, tq).matrix()),
                              Eigen::Matrix4d(forward_kinematics(chain, q).matrix()), 1e-13));
    EXPECT_TRUE(near_relative(kinetic_energy(tree, tq, tqd), kinetic_energy(chain, q, qd), 1e-12));
    EXPECT_TRUE(near_relative(potential_energy(tree, tq), potential_energy(chain, q), 1e-12, 1.0));
  }
}

TEST(RuntimeTree, MassMatrixIsTheKineticEnergyMetric) {
  // B from the Newton-Euler columns: symmetric, positive definite, every entry the polarization
  // of T = 1/2 qd^T B qd (Sec. 7.1.1) with T body by body, and exactly zero between joints on
  // different branches (neither moves the other's link).
  Random rng(72);
  for (const TreeShape& shape : kShapes) {
    for (int k = 0; k < 3; ++k) {
      const Chain tree = random_tree(rng, shape);
      const int n = tree.dof();
      const Eigen::VectorXd q = random_q(tree, rng);
      const Eigen::MatrixXd b = mass_matrix(tree, q);
      SCOPED_TRACE(::testing::Message() << shape.kinds << " #" << k);
      EXPECT_TRUE(near_relative(b, Eigen::MatrixXd(b.transpose()), 1e-13));
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(0.5 * (b + b.transpose())).info(), Eigen::Success);
      const auto energy = [&](const Eigen::VectorXd& qd) { return kinetic_energy(tree, q, qd); };
      Eigen::MatrixXd polarization(n, n);
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i);
        for (int j = 0; j < n; ++j) {
          const Eigen::VectorXd ej = Eigen::VectorXd::Unit(n, j);
          polarization(i, j) = i == j ? 2 * energy(ei) : energy(ei + ej) - energy(ei) - energy(ej);
        }
      }
      EXPECT_TRUE(near_relative(b, polarization, 1e-10));
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          if (!moves(tree, i, j) && !moves(tree, j, i)) {
            EXPECT_EQ(b(i, j), 0.0) << i << ", " << j;
          }
    }
  }
}

TEST(RuntimeTree, InverseDynamicsIsLagrangian) {
  // tau = B qdd + n(q, qd) + tau_f, n(q, 0) = g, and the whole tau (C included) equals the
  // Lagrange equations of the energies by finite differences.
  Random rng(73);
  for (const TreeShape& shape : kShapes) {
    for (int k = 0; k < 2; ++k) {
      const Chain tree = random_tree(rng, shape);
      const int n = tree.dof();
      const Eigen::VectorXd q = random_q(tree, rng), qd = rng.vector(n, 2.0),
                            qdd = rng.vector(n, 3.0);
      SCOPED_TRACE(::testing::Message() << shape.kinds << " #" << k);
      const Eigen::VectorXd nle = nonlinear_effects(tree, q, qd);
      EXPECT_TRUE(near_relative(inverse_dynamics(tree, q, qd, qdd),
                                mass_matrix(tree, q) * qdd + nle + friction_torque(tree, qd),
                                1e-12));
      EXPECT_TRUE(near_relative(nonlinear_effects(tree, q, Eigen::VectorXd::Zero(n)),
                                gravity_torque(tree, q), 1e-12, 1.0));
      EXPECT_TRUE(near_relative(inverse_dynamics(tree, q, qd, qdd, without_friction()),
                                lagrange_torques(tree, q, qd, qdd), 1e-9));
    }
  }
}

TEST(RuntimeTree, FrameJacobiansAreTheFramesVelocities) {
  // Both axes conventions against finite differences of frame_pose(); only the frame's parent
  // path has columns; the tool's frame_jacobian is geometric_jacobian and ChainModel's.
  Random rng(74);
  for (const TreeShape& shape : kShapes) {
    Chain tree = random_tree(rng, shape);
    tree.base = rng.isometry(0.5);
    const int n = tree.dof();
    tree.frames.push_back(Frame{"tool", n - 1, tree.tool});
    const Eigen::VectorXd q = random_q(tree, rng);
    for (int f = 0; f < static_cast<int>(tree.frames.size()); ++f) {
      SCOPED_TRACE(::testing::Message() << shape.kinds << " frame " << tree.frames[f].name);
      const auto pose = [&](const Eigen::VectorXd& qq) { return frame_pose(tree, qq, f); };
      for (const JacobianFrame axes : {JacobianFrame::kLocalWorldAligned, JacobianFrame::kLocal}) {
        const Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian = frame_jacobian(tree, q, f, axes);
        EXPECT_TRUE(near_relative(jacobian, numeric_jacobian(pose, q, axes), 1e-9, 1.0));
        for (int j = 0; j < n; ++j)
          if (!moves(tree, j, tree.frames[f].link)) {
            EXPECT_TRUE(jacobian.col(j).isZero(0.0)) << j;
          }
      }
      const Eigen::Matrix3d r = pose(q).linear();
      EXPECT_TRUE(near_relative(frame_jacobian(tree, q, f, JacobianFrame::kLocal),
                                Eigen::Matrix<double, 6, Eigen::Dynamic>(
                                    block_rotation(r).transpose() * frame_jacobian(tree, q, f)),
                                1e-14, 1.0));
    }
    const int tool = static_cast<int>(tree.frames.size()) - 1;
    EXPECT_TRUE(near_relative(Eigen::Matrix4d(frame_pose(tree, q, tool).matrix()),
                              Eigen::Matrix4d(forward_kinematics(tree, q).matrix()), 1e-15, 1.0));
    EXPECT_TRUE(near_relative(frame_jacobian(tree, q, tool), geometric_jacobian(tree, q), 0.0));
    const ChainModel model(tree);
    EXPECT_TRUE(near_relative(jacobian(model, q), geometric_jacobian(tree, q), 0.0));
    EXPECT_TRUE(near_relative(Eigen::Matrix4d(tool_pose(model, q).matrix()),
                              Eigen::Matrix4d(forward_kinematics(tree, q).matrix()), 0.0));
  }
}

TEST(RuntimeTree, JacobianDotTimesQdIsTheDerivativeAlongTheMotion) {
  // d/dt (J(q + t qd) qd) at t = 0 by finite differences, for both axes conventions; for the
  // tool, ChainModel's Jdot qd (Newton-Euler's forward recursion, another code path) agrees.
  Random rng(75);
  for (const TreeShape& shape : kShapes) {
    Chain tree = random_tree(rng, shape);
    tree.base = rng.isometry(0.5);
    const int n = tree.dof();
    tree.frames.push_back(Frame{"tool", n - 1, tree.tool});
    const Eigen::VectorXd q = random_q(tree, rng), qd = rng.vector(n, 2.0);
    for (int f = 0; f < static_cast<int>(tree.frames.size()); ++f) {
      SCOPED_TRACE(::testing::Message() << shape.kinds << " frame " << tree.frames[f].name);
      for (const JacobianFrame axes : {JacobianFrame::kLocalWorldAligned, JacobianFrame::kLocal}) {
        const Vector6 numeric = derivative(
            [&](double t) { return Vector6(frame_jacobian(tree, q + t * qd, f, axes) * qd); },
            1e-3);
        EXPECT_TRUE(near_relative(frame_jacobian_dot_qd(tree, q, qd, f, axes), numeric, 1e-8, 1.0));
      }
    }
    const ChainModel model(tree);
    const int tool = static_cast<int>(tree.frames.size()) - 1;
    EXPECT_TRUE(near_relative(jacobian_dot_qd(model, q, qd),
                              frame_jacobian_dot_qd(tree, q, qd, tool), 1e-12, 1.0));
  }
}

TEST(RuntimeTree, FrameWrenchesAddJacobianTransposes) {
  // Wrenches at several frames (world and local components, one on the base) and at the tool:
  // tau(h) - tau(0) = J^T h_e + sum_f J_f^T h_f with the world-aligned frame Jacobians,
  // local components rotated into the world by frame_pose(); external_wrench_torques() is the
  // frames' part.
  Random rng(76);
  for (const TreeShape& shape : kShapes) {
    Chain tree = random_tree(rng, shape);
    tree.base = rng.isometry(0.5);
    const int n = tree.dof();
    const Eigen::VectorXd q = random_q(tree, rng), qd = rng.vector(n, 2.0),
                          qdd = rng.vector(n, 3.0);
    SCOPED_TRACE(shape.kinds);
    InverseDynamicsOptions options;
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(n);
    for (int f = 0; f < static_cast<int>(tree.frames.size()); ++f) {
      const WrenchFrame components = f % 2 == 0 ? WrenchFrame::kWorld : WrenchFrame::kLocal;
      const FrameWrench wrench{f, random_wrench(rng), components};
      options.frame_wrenches.push_back(wrench);
      const Eigen::Matrix3d r = frame_pose(tree, q, f).linear();
      const Vector6 world = components == WrenchFrame::kWorld
                                ? wrench.wrench
                                : Vector6(block_rotation(r) * wrench.wrench);
      expected += frame_jacobian(tree, q, f).transpose() * world;
    }
    // A second wrench on one frame adds up.
    options.frame_wrenches.push_back(FrameWrench{2, random_wrench(rng), WrenchFrame::kLocal});
    expected += frame_jacobian(tree, q, 2, JacobianFrame::kLocal).transpose() *
                options.frame_wrenches.back().wrench;
    EXPECT_TRUE(
        near_relative(external_wrench_torques(tree, q, options.frame_wrenches), expected, 1e-13));
    const Eigen::VectorXd free = inverse_dynamics(tree, q, qd, qdd);
    EXPECT_TRUE(near_relative(inverse_dynamics(tree, q, qd, qdd, options) - free, expected, 1e-11));

    // The base frame's wrench alone: nothing.
    InverseDynamicsOptions on_base;
    on_base.frame_wrenches.push_back(FrameWrench{0, random_wrench(rng), WrenchFrame::kLocal});
    ASSERT_EQ(tree.frames[0].link, kBaseLink);
    EXPECT_TRUE(near_relative(inverse_dynamics(tree, q, qd, qdd, on_base), free, 0.0));

    for (const WrenchFrame components : {WrenchFrame::kBase, WrenchFrame::kTool}) {
      options.tool_wrench = random_wrench(rng);
      options.wrench_frame = components;
      const Eigen::Matrix3d r = forward_kinematics(tree, q).linear();
      const Vector6 world = components == WrenchFrame::kWorld
                                ? options.tool_wrench
                                : Vector6(block_rotation(r) * options.tool_wrench);
      EXPECT_TRUE(near_relative(inverse_dynamics(tree, q, qd, qdd, options) - free,
                                expected + geometric_jacobian(tree, q).transpose() * world, 1e-11));
    }
  }
}

TEST(RuntimeTree, ForwardDynamicsInvertsInverseDynamicsWithFrameWrenches) {
  // qdd -> tau with frame and tool wrenches and friction -> back through ChainModel's forward
  // dynamics with tau_external = external_wrench_torques() and the same tool wrench.
  Random rng(77);
  for (const TreeShape& shape : kShapes) {
    Chain tree = random_tree(rng, shape);
    tree.base = rng.isometry(0.5);
    const int n = tree.dof();
    const Eigen::VectorXd q = random_q(tree, rng), qd = rng.vector(n, 2.0),
                          qdd = rng.vector(n, 3.0);
    SCOPED_TRACE(shape.kinds);
    InverseDynamicsOptions options;
    options.tool_wrench = random_wrench(rng);
    for (int f = 0; f < static_cast<int>(tree.frames.size()); ++f)
      options.frame_wrenches.push_back(FrameWrench{
          f, random_wrench(rng), f % 2 == 0 ? WrenchFrame::kLocal : WrenchFrame::kWorld});
    const Eigen::VectorXd tau = inverse_dynamics(tree, q, qd, qdd, options);
    const Eigen::VectorXd tau_external = external_wrench_torques(tree, q, options.frame_wrenches);
    const ChainModel model(tree);
    EXPECT_TRUE(near_relative(
        forward_dynamics(model, q, qd, tau, options.tool_wrench, tau_external), qdd, 1e-9));
    EXPECT_TRUE(near_relative(
        inverse_dynamics(model, q, qd, qdd, options.tool_wrench, tau_external), tau, 1e-11));
  }
}

TEST(RuntimeTree, BasePlacementMovesOnlyTheWorldQuantities) {
  // The same tree with its base placed at T_b in the world and gravity rotated with it: joint
  // torques, B and T unchanged; poses T_b times the unplaced ones; world-aligned Jacobians and
  // Jdot qd rotated by R_b, local ones unchanged; U shifted by a constant.
  Random rng(78);
  for (const TreeShape& shape : kShapes) {
    const Chain tree = random_tree(rng, shape);
    Chain placed = tree;
    placed.base = rng.isometry(1.0);
    const Eigen::Matrix3d rb = placed.base.linear();
    placed.gravity = rb * tree.gravity;
    const int n = tree.dof();
    const Eigen::VectorXd q = random_q(tree, rng), qd = rng.vector(n, 2.0),
                          qdd = rng.vector(n, 3.0), q2 = random_q(tree, rng);
    SCOPED_TRACE(shape.kinds);
    EXPECT_TRUE(near_relative(inverse_dynamics(placed, q, qd, qdd),
                              inverse_dynamics(tree, q, qd, qdd), 1e-12));
    EXPECT_TRUE(near_relative(mass_matrix(placed, q), mass_matrix(tree, q), 1e-13));
    EXPECT_TRUE(near_relative(kinetic_energy(placed, q, qd), kinetic_energy(tree, q, qd), 1e-12));
    EXPECT_TRUE(near_relative(potential_energy(placed, q) - potential_energy(placed, q2),
                              potential_energy(tree, q) - potential_energy(tree, q2), 1e-11, 1.0));
    for (int i = 0; i <= n; ++i)
      EXPECT_TRUE(near_relative(Eigen::Matrix4d(link_pose(placed, q, i).matrix()),
                                Eigen::Matrix4d((placed.base * link_pose(tree, q, i)).matrix()),
                                1e-13, 1.0));
    EXPECT_TRUE(near_relative(Eigen::Matrix4d(forward_kinematics(placed, q).matrix()),
                              Eigen::Matrix4d((placed.base * forward_kinematics(tree, q)).matrix()),
                              1e-13, 1.0));
    EXPECT_TRUE(near_relative(
        geometric_jacobian(placed, q),
        Eigen::Matrix<double, 6, Eigen::Dynamic>(block_rotation(rb) * geometric_jacobian(tree, q)),
        1e-13, 1.0));
    EXPECT_TRUE(near_relative(
        jacobian_dot_qd(ChainModel(placed), q, qd),
        Vector6(block_rotation(rb) * jacobian_dot_qd(ChainModel(tree), q, qd)), 1e-12, 1.0));
    for (int f = 0; f < static_cast<int>(tree.frames.size()); ++f) {
      EXPECT_TRUE(near_relative(Eigen::Matrix4d(frame_pose(placed, q, f).matrix()),
                                Eigen::Matrix4d((placed.base * frame_pose(tree, q, f)).matrix()),
                                1e-13, 1.0));
      EXPECT_TRUE(near_relative(frame_jacobian(placed, q, f, JacobianFrame::kLocal),
                                frame_jacobian(tree, q, f, JacobianFrame::kLocal), 1e-13, 1.0));
      EXPECT_TRUE(near_relative(frame_jacobian_dot_qd(placed, q, qd, f, JacobianFrame::kLocal),
                                frame_jacobian_dot_qd(tree, q, qd, f, JacobianFrame::kLocal), 1e-12,
                                1.0));
      EXPECT_TRUE(near_relative(frame_jacobian_dot_qd(placed, q, qd, f),
                                Vector6(block_rotation(rb) * frame_jacobian_dot_qd(tree, q, qd, f)),
                                1e-12, 1.0));
    }
    // A world-frame wrench, rotated with the base, demands the same torques.
    InverseDynamicsOptions options, placed_options;
    options.tool_wrench = random_wrench(rng);
    options.frame_wrenches.push_back(FrameWrench{n, random_wrench(rng), WrenchFrame::kWorld});
    placed_options.tool_wrench = block_rotation(rb) * options.tool_wrench;
    placed_options.frame_wrenches.push_back(
        FrameWrench{n, block_rotation(rb) * options.frame_wrenches[0].wrench, WrenchFrame::kWorld});
    EXPECT_TRUE(near_relative(inverse_dynamics(placed, q, qd, qdd, placed_options),
                              inverse_dynamics(tree, q, qd, qdd, options), 1e-12));
  }
}

TEST(RuntimeTree, SerialChainsNeedNoParents) {
  // kPreviousJoint (the default) and explicit parents i - 1 are the same chain, to the bit.
  Random rng(79);
  const Chain chain = random_chain(rng, "RPRPRR");
  Chain explicit_parents = chain;
  for (int i = 0; i < chain.dof(); ++i) explicit_parents.joints[i].parent = i - 1;
  const Eigen::VectorXd q = random_q(chain, rng), qd = rng.vector(6, 2.0), qdd = rng.vector(6, 3.0);
  EXPECT_EQ(chain.parent(0), kBaseLink);
  EXPECT_EQ(chain.parent(4), 3);
  EXPECT_TRUE(near_relative(inverse_dynamics(explicit_parents, q, qd, qdd),
                            inverse_dynamics(chain, q, qd, qdd), 0.0));
  EXPECT_TRUE(near_relative(mass_matrix(explicit_parents, q), mass_matrix(chain, q), 0.0));
  EXPECT_TRUE(
      near_relative(geometric_jacobian(explicit_parents, q), geometric_jacobian(chain, q), 0.0));
}

TEST(RuntimeTree, MalformedTreesAndFramesAreRejected) {
  Random rng(80);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  for (const int bad_parent : {2, 5, -3}) {
    Chain tree = random_chain(rng, "RPR");
    tree.joints[2].name = "wrist";
    tree.joints[2].parent = bad_parent;
    try {
      inverse_dynamics(tree, q, q, q);
      ADD_FAILURE() << "no exception for parent " << bad_parent;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'wrist'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(mass_matrix(tree, q), std::invalid_argument);
    EXPECT_THROW(link_pose(tree, q, 1), std::invalid_argument);
    EXPECT_THROW(geometric_jacobian(tree, q), std::invalid_argument);
    EXPECT_THROW(kinetic_energy(tree, q, q), std::invalid_argument);
    EXPECT_THROW(ChainModel{tree}, std::invalid_argument);
  }
  Chain tree = random_tree(rng, kShapes[3]);
  EXPECT_THROW(frame_pose(tree, q, static_cast<int>(tree.frames.size())), std::out_of_range);
  EXPECT_THROW(frame_jacobian(tree, q, -1), std::out_of_range);
  InverseDynamicsOptions options;
  options.frame_wrenches.push_back(FrameWrench{99, Vector6::Zero(), WrenchFrame::kWorld});
  EXPECT_THROW(inverse_dynamics(tree, q, q, q, options), std::out_of_range);
  tree.frames[1].link = 3;
  EXPECT_THROW(frame_pose(tree, q, 1), std::invalid_argument);
  EXPECT_THROW(frame_jacobian_dot_qd(tree, q, q, 1), std::invalid_argument);
}

}  // namespace
}  // namespace dyngen::test
