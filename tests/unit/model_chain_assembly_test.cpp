// Fixed joints, payloads, overlays, transmissions and `dyngen convert`'s number format: the
// model-layer features a URDF brings. The merging is checked against physics, not against itself:
// a fixed joint must act exactly as a revolute joint locked at q = 0 (zero velocity and
// acceleration), whose link is the fixed body; the runtime Newton-Euler sees both chains.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <string>

#include "dyngen/kinematics.hpp"
#include "dyngen/rnea.hpp"
#include "model/exact_number.hpp"
#include "model/joint_geometry.hpp"
#include "model/urdf_loader.hpp"
#include "model/yaml_loader.hpp"
#include "model/yaml_writer.hpp"
#include "support/chain_from_model.hpp"

namespace {

using dyngen::model::parse_robot_yaml;

// A DH shoulder, a flange with a rotated body, an elbow in general form, a wrist in DH: fixed
// joints between every pair of conventions.
const std::string kWithFixed = R"(name: arm
gravity: [0, -3.2, -9.81]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 0.1, alpha: pi/2, d: 0.3, theta: 0}
    link: {mass: 2, com: [0, -0.1, 0.02], inertia: {xx: 0.02, yy: 0.01, zz: 0.02, xy: 0.001}}
  - name: flange
    type: fixed
    origin: {xyz: [0.05, 0.02, -0.1], rpy: [0.3, pi/4, -pi/3]}
    link: {mass: 0.7, origin: {xyz: [0.01, 0, 0.03], rpy: [0, 0.2, 0]}, inertia: {xx: 0.003, yy: 0.002, zz: 0.004}}
  - name: elbow
    type: revolute
    origin: {xyz: [0.4, 0, 0], rpy: [0, 0, pi/2]}
    axis: [0, 1, 0]
    link: {mass: 1.5, com: [0.2, 0, 0], inertia: {xx: 0.001, yy: 0.02, zz: 0.02}}
  - name: adapter
    type: fixed
    origin: {xyz: [0.3, 0, 0.01], rpy: [pi/2, 0, 0]}
  - name: wrist
    type: revolute
    dh: {a: 0.05, alpha: -pi/2, d: 0.02, theta: pi/6}
    link: {mass: 0.5, com: [0, 0, 0.05], inertia: {xx: 0.001, yy: 0.001, zz: 0.0005}}
tool: {xyz: [0, 0, 0.1], rpy: [0, 0, pi/2]}
payload: {mass: 1.2, com: [0.02, 0, 0.04], inertia: {xx: 0.002, yy: 0.003, zz: 0.002}}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The same robot with every fixed joint a revolute joint (held at 0) and the payload the link of
// a last held joint at the tool frame.
std::string with_held_joints() {
  std::string text = kWithFixed;
  text = replaced(text, "name: flange\n    type: fixed\n",
                  "name: flange\n    type: revolute\n    axis: [0, 0, 1]\n");
  text = replaced(text, "name: adapter\n    type: fixed\n",
                  "name: adapter\n    type: revolute\n    axis: [0, 0, 1]\n    link: {mass: 0, "
                  "com: [0, 0, 0], inertia: {xx: 0, yy: 0, zz: 0}}\n");
  text = replaced(text, "tool: {xyz: [0, 0, 0.1], rpy: [0, 0, pi/2]}\npayload:",
                  "  - name: load\n    type: revolute\n    origin: {xyz: [0, 0, 0.1], rpy: [0, 0, "
                  "pi/2]}\n    axis: [1, 0, 0]\n    link:");
  return text;
}

TEST(ChainAssembly, FixedJointsAndPayloadActAsHeldJoints) {
  const dyngen::Chain fixed = dyngen::chain_from_model(parse_robot_yaml(kWithFixed, "fixed.yaml"));
  const dyngen::Chain held =
      dyngen::chain_from_model(parse_robot_yaml(with_held_joints(), "held.yaml"));
  ASSERT_EQ(fixed.dof(), 3);
  ASSERT_EQ(held.dof(), 6);
  const int moving[3] = {0, 2, 4};  // shoulder, elbow, wrist in the held chain
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(3), qd(3), qdd(3), q6 = Eigen::VectorXd::Zero(6), qd6 = q6, qdd6 = q6;
    for (int i = 0; i < 3; ++i) {
      q[i] = q6[moving[i]] = u(rng);
      qd[i] = qd6[moving[i]] = u(rng);
      qdd[i] = qdd6[moving[i]] = u(rng);
    }
    const Eigen::VectorXd tau = dyngen::inverse_dynamics(fixed, q, qd, qdd);
    const Eigen::VectorXd tau6 = dyngen::inverse_dynamics(held, q6, qd6, qdd6);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(tau[i], tau6[moving[i]], 1e-12 * (1 + std::abs(tau[i]))) << "joint " << i;
    // The tool frame of the fixed chain is the frame of the last held joint.
    const Eigen::Isometry3d pose = dyngen::forward_kinematics(fixed, q);
    const Eigen::Isometry3d pose6 = dyngen::link_pose(held, q6, 6);
    EXPECT_TRUE(pose.isApprox(pose6, 1e-13));
  }
}

TEST(ChainAssembly, OverlayAddsMotorsFrictionAndPayload) {
  dyngen::model::RobotDescription robot =
      dyngen::model::parse_robot_description_yaml(kWithFixed, "fixed.yaml");
  dyngen::model::apply_overlay_yaml(R"(joints:
  elbow:
    motor: {gear_ratio: -50, inertia: 0.0001}
    friction: {viscous: 0.2, coulomb: [0.5, -0.4]}
payload: {mass: 3, com: [0, 0, 0], inertia: {xx: 0, yy: 0, zz: 0}}
gravity: [0, 0, -9.8]
)",
                                    "overlay.yaml", robot);
  const dyngen::model::RobotModel model = dyngen::model::assemble_robot(robot);
  ASSERT_EQ(model.dof(), 3);
  const dyngen::model::Joint& elbow = model.joints[1];
  ASSERT_TRUE(elbow.motor.has_value());
  EXPECT_TRUE((elbow.motor->gear_ratio + 50).is_zero());
  EXPECT_TRUE((elbow.motor->inertia - GiNaC::numeric(1, 10000)).is_zero());
  EXPECT_TRUE((elbow.friction.coulomb_negative + GiNaC::numeric(2, 5)).is_zero());
  EXPECT_TRUE((model.gravity[2] + GiNaC::numeric(49, 5)).is_zero());
  EXPECT_TRUE((model.joints[2].link.mass - GiNaC::numeric(7, 2)).is_zero());  // 0.5 + 3
}

TEST(ChainAssembly, TransmissionsGiveGearRatioAndRotorInertia) {
  const std::string urdf = R"(<robot name="arm">
  <link name="base"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><origin xyz="0 0 0.3" rpy="1.5707963267948966 0 0"/><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="2"/></joint>
  <transmission name="t1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="m1"><mechanicalReduction>-100</mechanicalReduction><motorInertia>0.00012</motorInertia></actuator>
  </transmission>
  <transmission name="t2" type="pr2_mechanism_model/SimpleTransmission">
    <actuator name="m2"/><joint name="j2"/><mechanicalReduction>50.5</mechanicalReduction>
  </transmission>
  <transmission name="elsewhere"><joint name="gripper"/><actuator name="m3"/></transmission>
</robot>
)";
  const dyngen::model::RobotModel model = dyngen::model::parse_robot_urdf(urdf, "arm.urdf");
  ASSERT_EQ(model.dof(), 2);
  ASSERT_TRUE(model.joints[0].motor && model.joints[1].motor);
  EXPECT_TRUE((model.joints[0].motor->gear_ratio + 100).is_zero());
  EXPECT_TRUE((model.joints[0].motor->inertia - GiNaC::numeric(3, 25000)).is_zero());
  EXPECT_TRUE((model.joints[1].motor->gear_ratio - GiNaC::numeric(101, 2)).is_zero());
  EXPECT_TRUE(model.joints[1].motor->inertia.is_zero());
  // Continuous: no position limits; effort 0 is urdfdom's "absent".
  EXPECT_FALSE(model.joints[0].limits.lower.has_value());
  EXPECT_FALSE(model.joints[1].limits.effort.has_value());
  EXPECT_TRUE(model.joints[1].limits.velocity.has_value());
  // The rotor adds k_r^2 I_m to B_11 (Siciliano et al., *Robotics*, Sec. 7.1.1): compare B with
  // and without it.
  const dyngen::Chain with_rotor = dyngen::chain_from_model(model);
  dyngen::model::RobotModel bare = model;
  bare.joints[0].motor.reset();
  const Eigen::VectorXd q = Eigen::Vector2d(0.3, -0.7);
  const double added = (dyngen::mass_matrix(with_rotor, q) -
                        dyngen::mass_matrix(dyngen::chain_from_model(bare), q))(0, 0);
  EXPECT_NEAR(added, 100.0 * 100.0 * 0.00012, 1e-12);
}

TEST(ChainAssembly, AnglesGiNaCCannotEvaluateBecomeRationalDoubles) {
  // cos(3/10) would stay a transcendental constant; the rule gives the double's exact value.
  const dyngen::model::ExMat3 r = dyngen::model::rotation_x(GiNaC::numeric(3, 10));
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(r[1][1]));
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(r[1][1]).is_rational());
  EXPECT_EQ(dyngen::model::to_double(r[1][1]), std::cos(0.3));
  EXPECT_EQ(dyngen::model::to_double(r[2][1]), std::sin(0.3));
  // Multiples of pi GiNaC knows stay exact (sqrt(3)/2 here, exactly 0 for pi/2).
  EXPECT_TRUE(
      (dyngen::model::rotation_z(GiNaC::Pi / 6)[0][0] - GiNaC::sqrt(GiNaC::ex(3)) / 2).is_zero());
  EXPECT_TRUE(dyngen::model::rotation_z(GiNaC::Pi / 2)[0][0].is_zero());
}

TEST(YamlWriter, NumbersReadBackExactly) {
  using GiNaC::numeric;
  const GiNaC::ex values[] = {numeric(0),        numeric(33, 400), numeric(-33, 1000000),
                              numeric(1, 3),     numeric(-7),      -GiNaC::Pi / 2,
                              3 * GiNaC::Pi / 4, GiNaC::Pi,        numeric(12345678901LL, 1000)};
  const std::string expected[] = {"0",     "0.0825", "-0.000033", "1/3",         "-7",
                                  "-pi/2", "3*pi/4", "pi",        "12345678.901"};
  for (size_t i = 0; i < std::size(values); ++i) {
    const std::string text = dyngen::model::exact_number_text(values[i]);
    EXPECT_EQ(text, expected[i]);
    const std::optional<GiNaC::ex> back = dyngen::model::parse_exact_number(text);
    ASSERT_TRUE(back.has_value()) << text;
    EXPECT_TRUE((*back - values[i]).is_zero()) << text;
  }
  EXPECT_THROW(dyngen::model::exact_number_text(GiNaC::sqrt(GiNaC::ex(2))), std::invalid_argument);
}

TEST(YamlWriter, ConvertedDescriptionAssemblesToTheSameModel) {
  // The writer reads back into the same model (the CLI test does this for the sample URDFs).
  const dyngen::model::RobotDescription original =
      dyngen::model::parse_robot_description_yaml(with_held_joints(), "held.yaml");
  // DH joints have no YAML origin form in the writer: use the URDF-like general joints only.
  dyngen::model::RobotDescription general;
  general.name = "g";
  general.gravity = original.gravity;
  for (const auto& j : original.joints)
    if (j.joint.convention == dyngen::model::FrameConvention::kGeneral) general.joints.push_back(j);
  general.payload = dyngen::model::InertialDescription{};
  general.payload->mass = GiNaC::numeric(2);
  const std::string text = dyngen::model::write_robot_yaml(general);
  const dyngen::Chain a = dyngen::chain_from_model(dyngen::model::assemble_robot(general));
  const dyngen::Chain b = dyngen::chain_from_model(parse_robot_yaml(text, "written.yaml"));
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(a.dof(), -1, 1);
  EXPECT_EQ(dyngen::mass_matrix(a, q), dyngen::mass_matrix(b, q)) << text;
  EXPECT_EQ(dyngen::gravity_torque(a, q), dyngen::gravity_torque(b, q)) << text;
}

}  // namespace
