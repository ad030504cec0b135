// Exact symbolic checks of the derivation against the worked models of seed 000: the difference
// between dyngen's result and the seed's closed form must simplify to exactly 0. Link lengths,
// masses and inertias are GiNaC symbols here, so no numeric coincidence can hide an error.
#include <gtest/gtest.h>

#include "model/robot_model.hpp"
#include "symbolic/dynamics.hpp"
#include "symbolic/trig_reduce.hpp"

namespace dyngen::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::symbol;

model::Joint planar_joint(const std::string& name, const ex& a, const ex& l, const ex& m,
                          const ex& inertia_zz, const ex& kr, const ex& im, const ex& mm) {
  model::Joint j;
  j.name = name;
  j.dh.a = a;
  j.link.mass = m;
  j.link.com = {l - a, 0, 0};  // COM at l from the joint, seen from the distal frame
  j.link.inertia = {model::ExVec3{symbol("Ixx_" + name), 0, 0},
                    model::ExVec3{0, symbol("Iyy_" + name), 0}, model::ExVec3{0, 0, inertia_zz}};
  model::Motor motor;
  motor.gear_ratio = kr;
  motor.inertia = im;
  motor.mass = mm;
  j.motor = motor;
  return j;
}

TEST(SymbolicSeedModels, PlanarTwoLinkArmWithMotors) {
  const symbol a1("a1"), a2("a2"), l1("l1"), l2("l2"), ml1("ml1"), ml2("ml2"), il1("Il1"),
      il2("Il2"), kr1("kr1"), kr2("kr2"), im1("Im1"), im2("Im2"), mm1("mm1"), mm2("mm2"), g("g");
  model::RobotModel robot;
  robot.name = "planar2";
  robot.gravity = {0, -g, 0};
  robot.joints = {planar_joint("j1", a1, l1, ml1, il1, kr1, im1, mm1),
                  planar_joint("j2", a2, l2, ml2, il2, kr2, im2, mm2)};
  const SymbolTable symbols(robot);
  const JointSpaceDynamics dyn(robot, symbols);
  const ex c1 = symbols.joint(0).c, s1 = symbols.joint(0).s, c2 = symbols.joint(1).c,
           s2 = symbols.joint(1).s;
  const ex c12 = c1 * c2 - s1 * s2;
  const ex qd1 = symbols.joint(0).qd, qd2 = symbols.joint(1).qd;
  auto zero = [&](const ex& e) { return trig_reduce(e, symbols).is_zero(); };

  const ex b11 = il1 + ml1 * l1 * l1 + kr1 * kr1 * im1 + il2 +
                 ml2 * (a1 * a1 + l2 * l2 + 2 * a1 * l2 * c2) + im2 + mm2 * a1 * a1;
  const ex b12 = il2 + ml2 * (l2 * l2 + a1 * l2 * c2) + kr2 * im2;
  const ex b22 = il2 + ml2 * l2 * l2 + kr2 * kr2 * im2;
  EXPECT_TRUE(zero(dyn.inertia(0, 0) - b11)) << dyn.inertia(0, 0);
  EXPECT_TRUE(zero(dyn.inertia(0, 1) - b12)) << dyn.inertia(0, 1);
  EXPECT_TRUE(zero(dyn.inertia(1, 0) - b12));
  EXPECT_TRUE(zero(dyn.inertia(1, 1) - b22)) << dyn.inertia(1, 1);

  // C = [h qd2, h (qd1 + qd2); -h qd1, 0] with h = -m_l2 a1 l2 s2.
  const ex h = -ml2 * a1 * l2 * s2;
  EXPECT_TRUE(zero(dyn.coriolis(0, 0) - h * qd2));
  EXPECT_TRUE(zero(dyn.coriolis(0, 1) - h * (qd1 + qd2)));
  EXPECT_TRUE(zero(dyn.coriolis(1, 0) + h * qd1));
  EXPECT_TRUE(zero(dyn.coriolis(1, 1)));

  EXPECT_TRUE(
      zero(dyn.gravity(0) - ((ml1 * l1 + mm2 * a1 + ml2 * a1) * g * c1 + ml2 * l2 * g * c12)))
      << dyn.gravity(0);
  EXPECT_TRUE(zero(dyn.gravity(1) - ml2 * l2 * g * c12)) << dyn.gravity(1);
}

TEST(SymbolicSeedModels, PlanarTwoLinkBdotMinusTwoCIsSkewSymmetric) {
  const symbol a1("a1"), a2("a2"), l1("l1"), l2("l2"), m1("m1"), m2("m2"), i1("I1"), i2("I2"),
      k1("k1"), k2("k2"), im1("Im1"), im2("Im2"), mm1("mm1"), mm2("mm2");
  model::RobotModel robot;
  robot.joints = {planar_joint("j1", a1, l1, m1, i1, k1, im1, mm1),
                  planar_joint("j2", a2, l2, m2, i2, k2, im2, mm2)};
  const SymbolTable symbols(robot);
  const JointSpaceDynamics dyn(robot, symbols);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      auto bdot = [&](int r, int c) {
        ex sum = 0;
        for (int k = 0; k < 2; ++k) sum += dyn.inertia_derivative(r, c, k) * symbols.joint(k).qd;
        return sum;
      };
      const ex nij = bdot(i, j) - 2 * dyn.coriolis(i, j);
      const ex nji = bdot(j, i) - 2 * dyn.coriolis(j, i);
      EXPECT_TRUE(trig_reduce(nij + nji, symbols).is_zero()) << i << "," << j;
    }
}

// Seed 000, "Manipolatore cartesiano a due bracci": joint 1 vertical, joint 2 horizontal.
TEST(SymbolicSeedModels, CartesianTwoLinkArm) {
  const symbol ml1("ml1"), ml2("ml2"), mm1("mm1"), mm2("mm2"), kr1("kr1"), kr2("kr2"), im1("Im1"),
      im2("Im2"), g("g");
  model::RobotModel robot;
  robot.gravity = {0, 0, -g};
  model::Joint j1, j2;
  j1.name = "d1";
  j1.type = model::JointType::kPrismatic;
  j1.dh.alpha = -GiNaC::Pi / 2;  // z1 horizontal, along x0
  j1.dh.theta = -GiNaC::Pi / 2;
  j1.link.mass = ml1;
  j2.name = "d2";
  j2.type = model::JointType::kPrismatic;
  j2.link.mass = ml2;
  j1.motor = model::Motor{kr1, im1, mm1, 0, std::nullopt, std::nullopt};
  j2.motor = model::Motor{kr2, im2, mm2, 0, std::nullopt, std::nullopt};
  robot.joints = {j1, j2};
  const SymbolTable symbols(robot);
  const JointSpaceDynamics dyn(robot, symbols);
  EXPECT_TRUE((dyn.inertia(0, 0) - (ml1 + mm2 + kr1 * kr1 * im1 + ml2)).expand().is_zero())
      << dyn.inertia(0, 0);
  EXPECT_TRUE(dyn.inertia(0, 1).is_zero()) << dyn.inertia(0, 1);
  EXPECT_TRUE((dyn.inertia(1, 1) - (ml2 + kr2 * kr2 * im2)).expand().is_zero())
      << dyn.inertia(1, 1);
  EXPECT_TRUE((dyn.gravity(0) - (ml1 + mm2 + ml2) * g).expand().is_zero()) << dyn.gravity(0);
  EXPECT_TRUE(dyn.gravity(1).is_zero()) << dyn.gravity(1);
}

}  // namespace
}  // namespace dyngen::symbolic
