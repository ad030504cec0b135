// chain_from_model: exact RobotModels of the book's two-link arms, in each frame convention,
// through model::joint_geometry into a Chain, against their closed forms (Siciliano et al.,
// *Robotics*, Sec. 7.3).
#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include "dyngen/kinematics.hpp"
#include "dyngen/rnea.hpp"
#include "model/joint_geometry.hpp"
#include "runtime_test_chains.hpp"
#include "support/chain_from_model.hpp"

namespace dyngen::test {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

model::LinkInertial link(const model::ExVec3& com, const ex& izz) {
  model::LinkInertial l;
  l.mass = 50;
  l.com = com;
  l.inertia = {model::ExVec3{1, 0, 0}, model::ExVec3{0, 1, 0}, model::ExVec3{0, 0, izz}};
  return l;
}

model::Motor seed_motor() {
  model::Motor m;
  m.gear_ratio = 100;
  m.inertia = numeric(1, 100);
  m.mass = 5;
  m.transverse_inertia = numeric(1, 50);
  return m;  // position and axis defaulted: the joint origin and the joint axis
}

/// The planar arm of Sec. 7.3.2 (a = 1, l = 0.5, m_l = 50, I_l = 10, k_r = 100, m_m = 5,
/// I_m = 0.01).
model::RobotModel planar_model(model::FrameConvention convention) {
  model::RobotModel m;
  m.name = "planar";
  m.gravity = {0, numeric(-981, 100), 0};
  for (int i = 0; i < 2; ++i) {
    model::Joint j;
    j.name = i == 0 ? "shoulder" : "elbow";
    j.convention = convention;
    j.motor = seed_motor();
    switch (convention) {
      case model::FrameConvention::kStandardDH:
        j.dh.a = 1;
        j.link = link({numeric(-1, 2), 0, 0}, 10);
        break;
      case model::FrameConvention::kModifiedDH:
        j.dh.a = i == 0 ? 0 : 1;  // a_{i-1}
        j.link = link({numeric(1, 2), 0, 0}, 10);
        break;
      case model::FrameConvention::kGeneral:
        if (i == 1) {
          // Link frame 2 upside down at (1, 0, 3/10), turning about its own -z.
          j.origin.xyz = {1, 0, numeric(3, 10)};
          j.origin.rpy = {GiNaC::Pi, 0, 0};
          j.axis = {0, 0, -1};
        }
        j.link = link({numeric(1, 2), 0, 0}, 10);
        break;
    }
    m.joints.push_back(j);
  }
  if (convention != model::FrameConvention::kStandardDH)
    m.tool = model::from_origin(model::OriginXyzRpy{{1, 0, 0}, {0, 0, 0}});
  return m;
}

TEST(RuntimeChainFromModel, PlanarArmInEveryConvention) {
  const PlanarArm p;
  for (const auto convention :
       {model::FrameConvention::kStandardDH, model::FrameConvention::kModifiedDH,
        model::FrameConvention::kGeneral}) {
    SCOPED_TRACE(static_cast<int>(convention));
    const Chain chain = chain_from_model(planar_model(convention));
    ASSERT_EQ(chain.dof(), 2);
    EXPECT_EQ(chain.joints[1].name, "elbow");
    EXPECT_DOUBLE_EQ(chain.gravity.y(), -9.81);
    // Rotor defaults: rotor 2 at the joint-2 origin, about the joint-2 axis, in frame 1.
    const Eigen::Vector3d rotor_position =
        convention == model::FrameConvention::kStandardDH   ? Eigen::Vector3d(0, 0, 0)
        : convention == model::FrameConvention::kModifiedDH ? Eigen::Vector3d(1, 0, 0)
                                                            : Eigen::Vector3d(1, 0, 0.3);
    EXPECT_TRUE(near_relative(chain.joints[1].rotor.position, rotor_position, 1e-15, 1.0));
    EXPECT_TRUE(near_relative(chain.joints[1].rotor.axis, Eigen::Vector3d::UnitZ(), 1e-15));
    EXPECT_DOUBLE_EQ(chain.joints[1].rotor.inertia, 0.01);
    EXPECT_DOUBLE_EQ(chain.joints[1].rotor.transverse_inertia, 0.02);

    Random rng(41);
    for (int k = 0; k < 100; ++k) {
      const Eigen::Vector2d q = rng.vector(2, kPi), qd = rng.vector(2, 3.0),
                            qdd = rng.vector(2, 5.0);
      EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd), p.tau(q, qd, qdd), 1e-12));
      EXPECT_TRUE(near_relative(mass_matrix(chain, q), p.B(q), 1e-12));
      const Eigen::Vector3d tip(std::cos(q[0]) + std::cos(q[0] + q[1]),
                                std::sin(q[0]) + std::sin(q[0] + q[1]), 0);
      EXPECT_TRUE(
          near_relative(Eigen::Vector2d(forward_kinematics(chain, q).translation().head<2>()),
                        Eigen::Vector2d(tip.head<2>()), 1e-12, 1.0));
    }
  }
}

TEST(RuntimeChainFromModel, CartesianArmWithExactPi) {
  // Standard DH with theta_1 = alpha_1 = pi/2 (exact: cos(pi/2) is 0, not 6e-17).
  model::RobotModel m;
  m.name = "cartesian";
  m.gravity = {0, 0, numeric(-981, 100)};
  const CartesianArm p;
  for (int i = 0; i < 2; ++i) {
    model::Joint j;
    j.name = i == 0 ? "lift" : "reach";
    j.type = model::JointType::kPrismatic;
    if (i == 0) j.dh.theta = j.dh.alpha = GiNaC::Pi / 2;
    j.link.mass = i == 0 ? 30 : 20;
    j.link.com = {numeric(1, 10), numeric(-1, 5), numeric(1, 3)};
    j.link.inertia = {model::ExVec3{1, 0, 0}, model::ExVec3{0, 2, 0}, model::ExVec3{0, 0, 3}};
    model::Motor motor;
    motor.gear_ratio = i == 0 ? 50 : 80;
    motor.inertia = i == 0 ? numeric(1, 100) : numeric(2, 100);
    motor.mass = i == 0 ? 4 : 3;
    j.motor = motor;
    j.friction.viscous = numeric(3, 10);
    j.friction.coulomb_positive = numeric(2, 5);
    j.friction.coulomb_negative = numeric(-1, 2);
    m.joints.push_back(j);
  }
  const Chain chain = chain_from_model(m);
  EXPECT_EQ(chain.joints[0].kind, JointKind::kPrismatic);
  EXPECT_EQ(chain.joints[0].post.linear()(0, 0), 0.0);  // exact zero from cos(pi/2)
  EXPECT_DOUBLE_EQ(chain.joints[1].viscous, 0.3);
  EXPECT_DOUBLE_EQ(chain.joints[1].coulomb_positive, 0.4);
  EXPECT_DOUBLE_EQ(chain.joints[1].coulomb_negative, -0.5);
  EXPECT_TRUE(chain.tool.isApprox(Eigen::Isometry3d::Identity(), 0.0));
  Random rng(42);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d q = rng.vector(2, 1.0), qd = rng.vector(2, 2.0), qdd = rng.vector(2, 4.0);
    EXPECT_TRUE(near_relative(mass_matrix(chain, q), p.B(), 1e-12));
    EXPECT_TRUE(near_relative(gravity_torque(chain, q), p.gravity(), 1e-12));
    InverseDynamicsOptions options;
    options.include_friction = false;
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd, options),
                              p.B() * qdd + p.gravity(), 1e-12));
  }
}

TEST(RuntimeChainFromModel, ExplicitMotorPlacementAndNoMotor) {
  model::RobotModel m;
  m.name = "explicit";
  model::Joint j;
  j.name = "j";
  j.convention = model::FrameConvention::kGeneral;
  j.origin.xyz = {numeric(1, 4), 0, 0};
  j.axis = {0, 1, 0};
  j.link.mass = 1;
  model::Motor motor;
  motor.gear_ratio = -7;
  motor.inertia = numeric(1, 1000);
  motor.position = model::ExVec3{0, 0, numeric(1, 8)};
  motor.axis = model::ExVec3{1, 0, 0};
  j.motor = motor;
  m.joints.push_back(j);
  model::Joint bare = j;
  bare.name = "bare";
  bare.motor.reset();
  m.joints.push_back(bare);
  const Chain chain = chain_from_model(m);
  EXPECT_DOUBLE_EQ(chain.joints[0].rotor.gear_ratio, -7.0);
  EXPECT_TRUE(near_relative(chain.joints[0].rotor.position, Eigen::Vector3d(0, 0, 0.125), 0.0));
  EXPECT_TRUE(near_relative(chain.joints[0].rotor.axis, Eigen::Vector3d::UnitX(), 0.0));
  EXPECT_TRUE(near_relative(chain.joints[0].pre.translation(), Eigen::Vector3d(0.25, 0, 0), 0.0));
  EXPECT_TRUE(near_relative(chain.joints[0].axis, Eigen::Vector3d::UnitY(), 0.0));
  EXPECT_EQ(chain.joints[1].rotor.gear_ratio, 0.0);
  EXPECT_EQ(chain.joints[1].rotor.inertia, 0.0);
  EXPECT_EQ(chain.joints[1].rotor.mass, 0.0);
}

TEST(RuntimeChainFromModel, TreeBasePlacementAndFrames) {
  // The planar arm (URDF-style joints) with a third joint on the base, the base turned by pi/2
  // about z and moved, two named frames: parents resolved, the base and the frames rounded, and
  // the arm's dynamics unchanged by the massless extra joint (gravity turned with the base).
  model::RobotModel m = planar_model(model::FrameConvention::kGeneral);
  model::Joint extra = m.joints[0];
  extra.name = "extra";
  extra.parent = model::kBaseLink;
  extra.motor.reset();
  extra.link.mass = 0;
  extra.link.com = {0, 0, 0};
  extra.link.inertia = {model::ExVec3{0, 0, 0}, model::ExVec3{0, 0, 0}, model::ExVec3{0, 0, 0}};
  extra.origin.xyz = {0, 1, 0};
  m.joints.push_back(extra);
  m.base.rotation = {model::ExVec3{0, -1, 0}, model::ExVec3{1, 0, 0}, model::ExVec3{0, 0, 1}};
  m.base.translation = {1, 2, numeric(1, 3)};
  m.gravity = {numeric(981, 100), 0, 0};  // the arm's -y, turned by the base
  model::NamedFrame sensor;
  sensor.name = "sensor";
  sensor.link = 1;
  sensor.placement.translation = {numeric(1, 2), 0, 0};
  model::NamedFrame on_base;
  on_base.name = "on_base";
  m.frames = {sensor, on_base};

  const Chain chain = chain_from_model(m);
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_EQ(chain.parent(0), kBaseLink);
  EXPECT_EQ(chain.parent(1), 0);
  EXPECT_EQ(chain.parent(2), kBaseLink);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  base.translation() = Eigen::Vector3d(1, 2, 1.0 / 3.0);
  EXPECT_TRUE(
      near_relative(Eigen::Matrix4d(chain.base.matrix()), Eigen::Matrix4d(base.matrix()), 0.0));
  ASSERT_EQ(chain.frames.size(), 2u);
  EXPECT_EQ(chain.frames[0].name, "sensor");
  EXPECT_EQ(chain.frames[0].link, 1);
  EXPECT_TRUE(
      near_relative(chain.frames[0].placement.translation(), Eigen::Vector3d(0.5, 0, 0), 0.0));
  EXPECT_EQ(chain.frames[1].link, kBaseLink);

  const PlanarArm p;
  Random rng(43);
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3d q = rng.vector(kPi), qd = rng.vector(3.0), qdd = rng.vector(5.0);
    const Eigen::Vector2d q2 = q.head<2>(), qd2 = qd.head<2>(), qdd2 = qdd.head<2>();
    EXPECT_TRUE(near_relative(Eigen::Vector2d(inverse_dynamics(chain, q, qd, qdd).head<2>()),
                              p.tau(q2, qd2, qdd2), 1e-12));
    // The sensor at the middle of link 2 (URDF frame at joint 2), in the world.
    const Eigen::Vector3d sensor_in_base(std::cos(q[0]) + 0.5 * std::cos(q[0] + q[1]),
                                         std::sin(q[0]) + 0.5 * std::sin(q[0] + q[1]), 0.3);
    EXPECT_TRUE(
        near_relative(frame_pose(chain, q, 0).translation(), base * sensor_in_base, 1e-12, 1.0));
    EXPECT_TRUE(near_relative(Eigen::Matrix4d(frame_pose(chain, q, 1).matrix()),
                              Eigen::Matrix4d(base.matrix()), 0.0));
  }
}

}  // namespace
}  // namespace dyngen::test
