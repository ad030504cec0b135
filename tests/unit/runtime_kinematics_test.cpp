// Forward kinematics and the geometric Jacobian (Siciliano et al., *Robotics*: three-link planar
// arm, Sec. 3.2.1; anthropomorphic arm, Sec. 3.2.2), and finite-difference checks on random
// chains.
#include <gtest/gtest.h>

#include <stdexcept>

#include "dyngen/kinematics.hpp"
#include "runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

/// A standard-DH revolute joint A = Rz(q) Tz(d) Tx(a) Rx(alpha).
ChainJoint dh_revolute(double a, double alpha, double d) {
  ChainJoint j;
  j.post = translation(0, 0, d) * translation(a, 0, 0) *
           rotation(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).toRotationMatrix());
  j.mass = 1;
  return j;
}

TEST(RuntimeKinematics, PlanarThreeLinkJacobian) {
  const double a1 = 0.7, a2 = 1.3, a3 = 0.4;
  Chain chain;
  for (const double a : {a1, a2, a3}) chain.joints.push_back(dh_revolute(a, 0, 0));
  Random rng(21);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d q = rng.vector(kPi);
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
    const double s123 = std::sin(q.sum()), c123 = std::cos(q.sum());
    Eigen::Matrix<double, 6, 3> expected;
    expected << -a1 * s1 - a2 * s12 - a3 * s123, -a2 * s12 - a3 * s123, -a3 * s123,
        a1 * c1 + a2 * c12 + a3 * c123, a2 * c12 + a3 * c123, a3 * c123,  //
        0, 0, 0,                                                          //
        0, 0, 0,                                                          //
        0, 0, 0,                                                          //
        1, 1, 1;
    EXPECT_TRUE(near_relative(geometric_jacobian(chain, q), expected, 1e-13));
    const Eigen::Vector3d p(a1 * c1 + a2 * c12 + a3 * c123, a1 * s1 + a2 * s12 + a3 * s123, 0);
    EXPECT_TRUE(near_relative(forward_kinematics(chain, q).translation(), p, 1e-13));
  }
}

TEST(RuntimeKinematics, AnthropomorphicArmJacobian) {
  const double a2 = 0.9, a3 = 0.6;
  Chain chain;
  chain.joints.push_back(dh_revolute(0, kPi / 2, 0));
  chain.joints.push_back(dh_revolute(a2, 0, 0));
  chain.joints.push_back(dh_revolute(a3, 0, 0));
  Random rng(22);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d q = rng.vector(kPi);
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
    Eigen::Matrix<double, 6, 3> expected;
    expected << -s1 * (a2 * c2 + a3 * c23), -c1 * (a2 * s2 + a3 * s23), -a3 * c1 * s23,
        c1 * (a2 * c2 + a3 * c23), -s1 * (a2 * s2 + a3 * s23), -a3 * s1 * s23,  //
        0, a2 * c2 + a3 * c23, a3 * c23,                                        //
        0, s1, s1,                                                              //
        0, -c1, -c1,                                                            //
        1, 0, 0;
    EXPECT_TRUE(near_relative(geometric_jacobian(chain, q), expected, 1e-13));
    const Eigen::Vector3d p(c1 * (a2 * c2 + a3 * c23), s1 * (a2 * c2 + a3 * c23),
                            a2 * s2 + a3 * s23);
    EXPECT_TRUE(near_relative(forward_kinematics(chain, q).translation(), p, 1e-13));
  }
}

TEST(RuntimeKinematics, JacobianMatchesFiniteDifferencesOfForwardKinematics) {
  Random rng(23);
  for (const char* pattern : {"RRRRRR", "PRRPRR", "RPRPRP", "PPP"}) {
    for (int k = 0; k < 5; ++k) {
      const Chain chain = random_chain(rng, pattern);
      const Eigen::VectorXd q = random_q(chain, rng);
      const int n = chain.dof();
      const Eigen::Matrix3d r = forward_kinematics(chain, q).linear();
      Eigen::Matrix<double, 6, Eigen::Dynamic> numeric(6, n);
      constexpr double h = 1e-3;
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
        const auto pose = [&](double t) { return forward_kinematics(chain, q + t * e); };
        // Fourth-order central differences of the position and of the rotation; the angular
        // velocity is the axial vector of Rdot R^T.
        const Eigen::Isometry3d m2 = pose(-2 * h), m1 = pose(-h), p1 = pose(h), p2 = pose(2 * h);
        numeric.col(i).head<3>() =
            (m2.translation() - 8 * m1.translation() + 8 * p1.translation() - p2.translation()) /
            (12 * h);
        const Eigen::Matrix3d r_dot =
            (m2.linear() - 8 * m1.linear() + 8 * p1.linear() - p2.linear()) / (12 * h);
        const Eigen::Matrix3d s = r_dot * r.transpose();
        numeric.col(i).tail<3>() =
            Eigen::Vector3d(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1)) / 2.0;
      }
      EXPECT_TRUE(near_relative(geometric_jacobian(chain, q), numeric, 1e-9));
    }
  }
}

TEST(RuntimeKinematics, LinkPosesComposeJointTransforms) {
  Random rng(24);
  const Chain chain = random_chain(rng, "RPRRP");
  const Eigen::VectorXd q = random_q(chain, rng);
  EXPECT_TRUE(link_pose(chain, q, 0).isApprox(Eigen::Isometry3d::Identity(), 0.0));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < chain.dof(); ++i) {
    pose = pose * chain.joints[i].pre;
    // Rotation about / translation along the axis, checked on the axis itself.
    const Eigen::Isometry3d a = joint_transform(chain.joints[i], q[i]);
    const Eigen::Isometry3d motion =
        chain.joints[i].pre.inverse() * a * chain.joints[i].post.inverse();
    EXPECT_TRUE(near_relative(Eigen::Vector3d(motion.linear() * chain.joints[i].axis),
                              chain.joints[i].axis, 1e-14));
    if (chain.joints[i].kind == JointKind::kPrismatic) {
      EXPECT_TRUE(
          near_relative(Eigen::Matrix3d(motion.linear()), Eigen::Matrix3d::Identity(), 1e-14));
      EXPECT_TRUE(near_relative(Eigen::Vector3d(motion.translation()),
                                Eigen::Vector3d(q[i] * chain.joints[i].axis), 1e-14, 1.0));
    } else {
      EXPECT_NEAR(motion.translation().norm(), 0.0, 1e-14);
      EXPECT_NEAR(Eigen::AngleAxisd(motion.linear()).angle(), std::abs(q[i]), 1e-12);
    }
    pose = pose * (chain.joints[i].pre.inverse() * a);
    EXPECT_TRUE(near_relative(Eigen::Matrix4d(link_pose(chain, q, i + 1).matrix()),
                              Eigen::Matrix4d(pose.matrix()), 1e-13));
  }
  EXPECT_TRUE(near_relative(Eigen::Matrix4d(forward_kinematics(chain, q).matrix()),
                            Eigen::Matrix4d((pose * chain.tool).matrix()), 1e-13));
  EXPECT_THROW(link_pose(chain, q, -1), std::out_of_range);
  EXPECT_THROW(link_pose(chain, q, chain.dof() + 1), std::out_of_range);
  EXPECT_THROW(forward_kinematics(chain, Eigen::VectorXd::Zero(chain.dof() - 1)),
               std::invalid_argument);
}

TEST(RuntimeKinematics, EnergiesOfSimpleBodies) {
  // One prismatic joint along x lifting nothing (gravity along -z), a point mass with a spinning
  // base rotor: T = 1/2 (m_l + 0) v^2 + 1/2 k_r^2 I_m v^2 (rotor mass on the base does not move).
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, 0, -10);
  ChainJoint j;
  j.kind = JointKind::kPrismatic;
  j.axis = Eigen::Vector3d::UnitX();
  j.mass = 3;
  j.com = Eigen::Vector3d(0, 0, 2);
  j.rotor.gear_ratio = 20;
  j.rotor.inertia = 1e-3;
  j.rotor.mass = 4;
  j.rotor.position = Eigen::Vector3d(0, 0, 0.5);
  chain.joints.push_back(j);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.3), qd = Eigen::VectorXd::Constant(1, 2);
  EXPECT_NEAR(kinetic_energy(chain, q, qd), 0.5 * 3 * 4 + 0.5 * 400 * 1e-3 * 4, 1e-13);
  // U = -sum m g^T p = m_l 10 * 2 + m_m 10 * 0.5.
  EXPECT_NEAR(potential_energy(chain, q), 60 + 20, 1e-12);
}

}  // namespace
}  // namespace dyngen::test
