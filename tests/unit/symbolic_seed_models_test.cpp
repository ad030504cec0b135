// Exact symbolic checks of the derivation against the worked models of Siciliano et al.,
// *Robotics* (Secs. 7.3, 3.2.2, 3.3.3): the difference between dyngen's result and the book's
// closed form must simplify to exactly 0. Link lengths,
// masses and inertias are GiNaC symbols here, so no numeric coincidence can hide an error.
#include <gtest/gtest.h>

#include "emit/latex_printer.hpp"
#include "model/robot_model.hpp"
#include "model/yaml_loader.hpp"
#include "symbolic/base_parameters.hpp"
#include "symbolic/dynamics.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/readable_trig.hpp"
#include "symbolic/recursive_dynamics.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/singularities.hpp"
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
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols),
                               DynamicParameters::from_model(robot));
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

void ExpectRecursionsEqualClosedForms(const model::RobotModel& robot);

// rotor_model: reflected (the toolboxes' armature): each rotor is k_r^2 I_m on b_ii alone, in
// the closed forms and in both Newton-Euler recursions; none of the full model's I_m2 on b_11 or
// k_r2 I_m2 on b_12.
TEST(SymbolicSeedModels, PlanarTwoLinkArmWithReflectedRotors) {
  const symbol a1("a1"), a2("a2"), l1("l1"), l2("l2"), ml1("ml1"), ml2("ml2"), il1("Il1"),
      il2("Il2"), kr1("kr1"), kr2("kr2"), im1("Im1"), im2("Im2"), g("g");
  model::RobotModel robot;
  robot.name = "planar2";
  robot.gravity = {0, -g, 0};
  robot.joints = {planar_joint("j1", a1, l1, ml1, il1, kr1, im1, 0),
                  planar_joint("j2", a2, l2, ml2, il2, kr2, im2, 0)};
  for (model::Joint& joint : robot.joints) joint.motor->model = model::RotorModel::kReflected;
  const SymbolTable symbols(robot);
  const DynamicParameters parameters = DynamicParameters::from_model(robot);
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols), parameters);
  const ex c2 = symbols.joint(1).c;
  auto zero = [&](const ex& e) { return trig_reduce(e, symbols).is_zero(); };
  const ex b11 =
      il1 + ml1 * l1 * l1 + kr1 * kr1 * im1 + il2 + ml2 * (a1 * a1 + l2 * l2 + 2 * a1 * l2 * c2);
  const ex b12 = il2 + ml2 * (l2 * l2 + a1 * l2 * c2);
  const ex b22 = il2 + ml2 * l2 * l2 + kr2 * kr2 * im2;
  EXPECT_TRUE(zero(dyn.inertia(0, 0) - b11)) << dyn.inertia(0, 0);
  EXPECT_TRUE(zero(dyn.inertia(0, 1) - b12)) << dyn.inertia(0, 1);
  EXPECT_TRUE(zero(dyn.inertia(1, 1) - b22)) << dyn.inertia(1, 1);

  ExpectRecursionsEqualClosedForms(robot);
}

TEST(SymbolicSeedModels, PlanarTwoLinkBdotMinusTwoCIsSkewSymmetric) {
  const symbol a1("a1"), a2("a2"), l1("l1"), l2("l2"), m1("m1"), m2("m2"), i1("I1"), i2("I2"),
      k1("k1"), k2("k2"), im1("Im1"), im2("Im2"), mm1("mm1"), mm2("mm2");
  model::RobotModel robot;
  robot.joints = {planar_joint("j1", a1, l1, m1, i1, k1, im1, mm1),
                  planar_joint("j2", a2, l2, m2, i2, k2, im2, mm2)};
  const SymbolTable symbols(robot);
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols),
                               DynamicParameters::from_model(robot));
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

// The two-link Cartesian arm (Sec. 7.3.1): joint 1 vertical, joint 2 horizontal.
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
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols),
                               DynamicParameters::from_model(robot));
  EXPECT_TRUE((dyn.inertia(0, 0) - (ml1 + mm2 + kr1 * kr1 * im1 + ml2)).expand().is_zero())
      << dyn.inertia(0, 0);
  EXPECT_TRUE(dyn.inertia(0, 1).is_zero()) << dyn.inertia(0, 1);
  EXPECT_TRUE((dyn.inertia(1, 1) - (ml2 + kr2 * kr2 * im2)).expand().is_zero())
      << dyn.inertia(1, 1);
  EXPECT_TRUE((dyn.gravity(0) - (ml1 + mm2 + ml2) * g).expand().is_zero()) << dyn.gravity(0);
  EXPECT_TRUE(dyn.gravity(1).is_zero()) << dyn.gravity(1);
}

/// The anthropomorphic arm (Secs. 2.9, 3.2.2): standard DH, alpha1 = pi/2, lengths a2, a3
/// (symbols).
model::RobotModel anthropomorphic_arm(const ex& a2, const ex& a3) {
  model::RobotModel robot;
  robot.gravity = {0, 0, -symbol("g")};
  const std::vector<ex> a{0, a2, a3}, alpha{GiNaC::Pi / 2, 0, 0};
  for (int i = 0; i < 3; ++i) {
    model::Joint j;
    j.name = "j" + std::to_string(i + 1);
    j.dh.a = a[static_cast<size_t>(i)];
    j.dh.alpha = alpha[static_cast<size_t>(i)];
    const std::string k = std::to_string(i + 1);
    j.link.mass = symbol("m" + k);
    j.link.com = {symbol("cx" + k), symbol("cy" + k), symbol("cz" + k)};
    j.link.inertia = {model::ExVec3{symbol("Ixx" + k), 0, 0},
                      model::ExVec3{0, symbol("Iyy" + k), 0},
                      model::ExVec3{0, 0, symbol("Izz" + k)}};
    robot.joints.push_back(j);
  }
  return robot;
}

// Sec. 3.3.3: det(J_P) = -a2 a3 s3 (a2 c2 + a3 c23) for the anthropomorphic arm.
TEST(SymbolicSeedModels, AnthropomorphicArmPositionJacobianDeterminant) {
  const symbol a2("a2"), a3("a3");
  const model::RobotModel robot = anthropomorphic_arm(a2, a3);
  const SymbolTable symbols(robot);
  const StraightLineProgram program = jacobian_program(robot, symbols);
  GiNaC::matrix jp(3, 3);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      jp(r, c) = program.inline_temporaries(program.outputs()[r * 3 + c]);
  const ex s1 = symbols.joint(0).s, c1 = symbols.joint(0).c, s2 = symbols.joint(1).s,
           c2 = symbols.joint(1).c, s3 = symbols.joint(2).s, c3 = symbols.joint(2).c;
  const ex c23 = c2 * c3 - s2 * s3, s23 = s2 * c3 + c2 * s3;
  // The book's J_P column by column (Sec. 3.2.2).
  const ex expected[3][3] = {
      {-s1 * (a2 * c2 + a3 * c23), -c1 * (a2 * s2 + a3 * s23), -a3 * c1 * s23},
      {c1 * (a2 * c2 + a3 * c23), -s1 * (a2 * s2 + a3 * s23), -a3 * s1 * s23},
      {0, a2 * c2 + a3 * c23, a3 * c23}};
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      EXPECT_TRUE(trig_reduce(jp(r, c) - expected[r][c], symbols).is_zero())
          << r << "," << c << ": " << jp(r, c);
  const ex det = trig_reduce(jp.determinant(), symbols);
  EXPECT_TRUE(trig_reduce(det + a2 * a3 * s3 * (a2 * c2 + a3 * c23), symbols).is_zero()) << det;
}

// The report's singularities: det J_P of the anthropomorphic arm in the book's factors, elbow
// s3 and shoulder a2 c2 + a3 c23 (arm singularities, Sec. 3.3.3), the
// constant -a2 a3; the PUMA 560's 6 x 6 determinant has the wrist factor s5, the elbow factor
// d4 c3 - a3 s3 (up to a constant) and a shoulder factor; the 7-joint Panda has no square form.
TEST(SymbolicSeedModels, SquareJacobianDeterminantInFactors) {
  const symbol a2("a2"), a3("a3");
  const model::RobotModel robot = anthropomorphic_arm(a2, a3);
  const SymbolTable symbols(robot);
  const auto det = square_jacobian_determinant(robot, symbols);
  ASSERT_TRUE(det.has_value());
  EXPECT_EQ(det->matrix, "J_P");
  const ex s2 = symbols.joint(1).s, c2 = symbols.joint(1).c, s3 = symbols.joint(2).s,
           c3 = symbols.joint(2).c;
  const ex shoulder = a2 * c2 + a3 * (c2 * c3 - s2 * s3);
  EXPECT_TRUE(trig_reduce(det->determinant + a2 * a3 * s3 * shoulder, symbols).is_zero());
  ASSERT_EQ(det->factors.size(), 2u);
  ex product = det->constant;
  for (const ex& f : det->factors) product *= f;
  EXPECT_TRUE(trig_reduce(product - det->determinant, symbols).is_zero());
  // Each factor is one of the book's, up to a constant.
  const auto proportional = [&](const ex& f, const ex& g) {
    const ex ratio = GiNaC::normal(trig_reduce(f, symbols) / trig_reduce(g, symbols));
    return !ratio.has(s2) && !ratio.has(c2) && !ratio.has(s3) && !ratio.has(c3);
  };
  EXPECT_TRUE(proportional(det->factors[0], s3) || proportional(det->factors[1], s3));
  EXPECT_TRUE(proportional(det->factors[0], shoulder) || proportional(det->factors[1], shoulder));

  const model::RobotModel puma =
      model::load_robot_yaml(std::string(DYNGEN_SOURCE_DIR) + "/robots/puma560.yaml");
  const SymbolTable puma_symbols(puma);
  const auto puma_det = square_jacobian_determinant(puma, puma_symbols);
  ASSERT_TRUE(puma_det.has_value());
  EXPECT_EQ(puma_det->matrix, "J");
  ASSERT_EQ(puma_det->factors.size(), 3u);
  const ex s5 = puma_symbols.joint(4).s, ps3 = puma_symbols.joint(2).s,
           pc3 = puma_symbols.joint(2).c;
  bool wrist = false, elbow = false;
  for (const ex& f : puma_det->factors) {
    wrist = wrist || (f - s5).is_zero() || (f + s5).is_zero();
    // RTB's PUMA: a3 = 0.0203, d4 = 0.4318, so the elbow factor is 4318 c3 + 203 s3 up to sign
    // and scale (d4 c3 - a3 s3 in the book's frames, whose q3 differs by the sign of the axis).
    elbow = elbow || GiNaC::normal(f / (4318 * pc3 + 203 * ps3)).info(GiNaC::info_flags::rational);
  }
  EXPECT_TRUE(wrist);
  EXPECT_TRUE(elbow);

  const model::RobotModel panda =
      model::load_robot_yaml(std::string(DYNGEN_SOURCE_DIR) + "/robots/panda.yaml");
  EXPECT_FALSE(square_jacobian_determinant(panda, SymbolTable(panda)).has_value());
}

// Bdot - 2C skew-symmetric symbolically for the anthropomorphic arm with symbolic masses,
// centres of mass, inertias and lengths.
TEST(SymbolicSeedModels, AnthropomorphicArmBdotMinusTwoCIsSkewSymmetric) {
  const model::RobotModel robot = anthropomorphic_arm(symbol("a2"), symbol("a3"));
  const SymbolTable symbols(robot);
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols),
                               DynamicParameters::from_model(robot));
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      auto n = [&](int r, int c) {
        ex bdot = 0;
        for (int k = 0; k < 3; ++k) bdot += dyn.inertia_derivative(r, c, k) * symbols.joint(k).qd;
        return bdot - 2 * dyn.coriolis(r, c);
      };
      EXPECT_TRUE(trig_reduce(n(i, j) + n(j, i), symbols).is_zero()) << i << "," << j;
    }
}

// The recursive formulations emitted for large robots (CRBA, Christoffel C by program
// differentiation, Newton-Euler) equal the expanded closed forms exactly, here on the 3D
// anthropomorphic arm with every parameter a symbol.
/// The composite-rigid-body B, the Christoffel C and both Newton-Euler recursions of `robot`
/// equal its closed forms exactly (after trig reduction).
void ExpectRecursionsEqualClosedForms(const model::RobotModel& robot) {
  const int n = robot.dof();
  const SymbolTable symbols(robot);
  const DynamicParameters parameters = DynamicParameters::from_model(robot);
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols), parameters);
  auto closed = [&](const StraightLineProgram& p, const ex& e) {
    return trig_reduce(p.inline_temporaries(e), symbols);
  };
  StraightLineProgram crba, coriolis, rnea, classical;
  const std::vector<ex> b = composite_rigid_body(crba, robot, symbols, parameters);
  const std::vector<ex> c = christoffel_coriolis(coriolis, robot, symbols, parameters);
  std::vector<ex> qd, qdd;
  for (int i = 0; i < n; ++i) {
    qd.push_back(symbols.joint(i).qd);
    qdd.push_back(symbols.joint(i).qdd);
  }
  const std::vector<ex> tau = newton_euler(rnea, robot, symbols, parameters, qd, qdd, true);
  const std::vector<ex> tau_classical =
      newton_euler_classical(classical, robot, symbols, parameters, qd, qdd, true);
  for (int i = 0; i < n; ++i) {
    ex expected_tau = dyn.gravity(i);
    for (int j = 0; j < n; ++j) {
      const size_t k = static_cast<size_t>(i * n + j);
      EXPECT_TRUE(trig_reduce(closed(crba, b[k]) - dyn.inertia(i, j), symbols).is_zero()) << i << j;
      EXPECT_TRUE(trig_reduce(closed(coriolis, c[k]) - dyn.coriolis(i, j), symbols).is_zero())
          << i << j;
      expected_tau += dyn.inertia(i, j) * qdd[static_cast<size_t>(j)] +
                      dyn.coriolis(i, j) * qd[static_cast<size_t>(j)];
    }
    EXPECT_TRUE(
        trig_reduce(closed(rnea, tau[static_cast<size_t>(i)]) - expected_tau, symbols).is_zero())
        << i;
    EXPECT_TRUE(trig_reduce(closed(classical, tau_classical[static_cast<size_t>(i)]) - expected_tau,
                            symbols)
                    .is_zero())
        << i;
  }
}

TEST(SymbolicSeedModels, RecursiveFormulationsEqualClosedFormsExactly) {
  ExpectRecursionsEqualClosedForms(anthropomorphic_arm(symbol("a2"), symbol("a3")));
}

// With the standard parameters as symbols (--symbolic-params) the dynamics are linear in them and,
// with the model's values put back, identical to the dynamics derived from the values directly.
TEST(SymbolicSeedModels, SymbolicParametersReproduceTheModelExactly) {
  model::RobotModel robot = anthropomorphic_arm(symbol("a2"), symbol("a3"));
  for (size_t i = 0; i < robot.joints.size(); ++i) {
    model::Motor motor;  // a rotor with an off-axis centre, so every rotor term is exercised
    motor.gear_ratio = ex(50 + static_cast<int>(i));
    motor.inertia = symbol("Irotor" + std::to_string(i));
    motor.mass = symbol("mrotor" + std::to_string(i));
    motor.transverse_inertia = symbol("Itrotor" + std::to_string(i));
    motor.position = model::ExVec3{ex(1) / 10, 0, ex(1) / 20};
    robot.joints[i].motor = motor;
    robot.joints[i].friction.viscous = symbol("fv" + std::to_string(i));
  }
  const SymbolTable symbols(robot);
  const DynamicParameters numeric = DynamicParameters::from_model(robot);
  const DynamicParameters symbolic = DynamicParameters::symbolic(robot);
  ASSERT_EQ(symbolic.size(), 14 * 3);
  GiNaC::exmap values;
  for (int k = 0; k < symbolic.size(); ++k)
    values[symbolic.symbols()[static_cast<size_t>(k)]] = symbolic.values()[static_cast<size_t>(k)];
  EXPECT_EQ(symbolic.names()[10], "Im1");
  EXPECT_EQ(symbolic.names()[3 * 11 + 1], "Fcp1");

  const JointSpaceDynamics expected(robot, CoupledCoordinates(robot, symbols), numeric);
  const JointSpaceDynamics parametric(robot, CoupledCoordinates(robot, symbols), symbolic);
  StraightLineProgram rnea;
  std::vector<ex> qd, qdd;
  for (int i = 0; i < 3; ++i) {
    qd.push_back(symbols.joint(i).qd);
    qdd.push_back(symbols.joint(i).qdd);
  }
  const std::vector<ex> tau = newton_euler(rnea, robot, symbols, symbolic, qd, qdd, true);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      EXPECT_TRUE(
          trig_reduce(parametric.inertia(i, j).subs(values) - expected.inertia(i, j), symbols)
              .is_zero())
          << i << j;
    EXPECT_TRUE(
        trig_reduce(parametric.gravity(i).subs(values) - expected.gravity(i), symbols).is_zero());
    ex expected_tau = expected.gravity(i);
    for (int j = 0; j < 3; ++j)
      expected_tau += expected.inertia(i, j) * qdd[static_cast<size_t>(j)] +
                      expected.coriolis(i, j) * qd[static_cast<size_t>(j)];
    const ex parametric_tau = rnea.inline_temporaries(tau[static_cast<size_t>(i)]);
    EXPECT_TRUE(trig_reduce(parametric_tau.subs(values) - expected_tau, symbols).is_zero()) << i;
    // Linear in the parameters: every term has degree exactly 1 in them.
    const ex expanded = trig_reduce(parametric_tau, symbols);
    for (const GiNaC::symbol& p : symbolic.symbols()) EXPECT_LE(expanded.degree(p), 1) << p;
  }
}

// The report's display form: the planar arm's gravity reads like the book's (Sec. 7.3.2),
// g_1 = (m_l1 l1 + m_m2 a1 + m_l2 a1) g c1 + m_l2 l2 g c12, and the display form expands back to
// exactly the normal form.
TEST(SymbolicSeedModels, PlanarTwoLinkGravityReadsLikeTheSeed) {
  const symbol a1("a1"), a2("a2"), l1("l1"), l2("l2"), ml1("ml1"), ml2("ml2"), il1("Il1"),
      il2("Il2"), kr1("kr1"), kr2("kr2"), im1("Im1"), im2("Im2"), mm1("mm1"), mm2("mm2"), g("g");
  model::RobotModel robot;
  robot.gravity = {0, -g, 0};
  robot.joints = {planar_joint("j1", a1, l1, ml1, il1, kr1, im1, mm1),
                  planar_joint("j2", a2, l2, ml2, il2, kr2, im2, mm2)};
  const SymbolTable symbols(robot);
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols),
                               DynamicParameters::from_model(robot));
  const ReadableTrig trig(symbols);
  const emit::LatexPrinter latex(symbols, trig);
  const ex g1 = trig.rewrite(dyn.gravity(0)), g2 = trig.rewrite(dyn.gravity(1));
  EXPECT_EQ(latex.print(g2), "g l_{2} m_{l,2} c_{12}");
  EXPECT_EQ(latex.print(g1),
            "a_{1} g m_{l,2} c_{1} + a_{1} g m_{m,2} c_{1} + g l_{1} m_{l,1} c_{1} + "
            "g l_{2} m_{l,2} c_{12}");
  EXPECT_TRUE((trig.normal_form(g1) - dyn.gravity(0)).is_zero());
  EXPECT_TRUE((trig.normal_form(g2) - dyn.gravity(1)).is_zero());
}

// The anthropomorphic arm's Jacobian entries and det(J_P) fold to the book's c_{23}, s_{23}.
TEST(SymbolicSeedModels, AnthropomorphicArmJacobianReadsLikeTheSeed) {
  const symbol a2("a2"), a3("a3");
  const model::RobotModel robot = anthropomorphic_arm(a2, a3);
  const SymbolTable symbols(robot);
  const StraightLineProgram program = jacobian_program(robot, symbols);
  const ReadableTrig trig(symbols);
  const emit::LatexPrinter latex(symbols, trig);
  auto entry = [&](int r, int c) {
    return trig_reduce(
        program.inline_temporaries(program.outputs()[static_cast<size_t>(r * 3 + c)]), symbols);
  };
  EXPECT_EQ(latex.print(trig.rewrite(entry(0, 0))), "-a_{2} c_{2} s_{1} - a_{3} c_{23} s_{1}");
  EXPECT_EQ(latex.print(trig.rewrite(entry(2, 1))), "a_{2} c_{2} + a_{3} c_{23}");
  EXPECT_EQ(latex.print(trig.rewrite(entry(1, 2))), "-a_{3} s_{1} s_{23}");
  GiNaC::matrix jp(3, 3);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) jp(r, c) = entry(static_cast<int>(r), static_cast<int>(c));
  const ex det = trig_reduce(jp.determinant(), symbols);
  const ex shown = trig.rewrite(det);
  EXPECT_EQ(latex.print(shown), "-a_{2} a_{3}^{2} c_{23} s_{3} - a_{2}^{2} a_{3} c_{2} s_{3}");
  EXPECT_TRUE((trig.normal_form(shown) - det).is_zero());
}

// On a real 6-joint arm every entry of B, rewritten for display, still expands to exactly the
// entry (the display form is a different spelling of the same polynomial, never a different one).
TEST(SymbolicSeedModels, DisplayFormIsExactOnPuma560) {
  const model::RobotModel robot =
      model::load_robot_yaml(std::string(DYNGEN_SOURCE_DIR) + "/robots/puma560.yaml");
  const SymbolTable symbols(robot);
  const JointSpaceDynamics dyn(robot, CoupledCoordinates(robot, symbols),
                               DynamicParameters::from_model(robot));
  const ReadableTrig trig(symbols);
  size_t folded = 0;
  for (int i = 0; i < robot.dof(); ++i) {
    for (int j = i; j < robot.dof(); ++j) {
      const ex shown = trig.rewrite(dyn.inertia(i, j));
      EXPECT_LE(term_count(shown), term_count(dyn.inertia(i, j)));
      if (term_count(shown) < term_count(dyn.inertia(i, j))) ++folded;
      EXPECT_TRUE((trig.normal_form(shown) - dyn.inertia(i, j)).is_zero()) << i << j;
    }
    const ex g = trig.rewrite(dyn.gravity(i));
    EXPECT_TRUE((trig.normal_form(g) - dyn.gravity(i)).is_zero()) << i;
  }
  EXPECT_GT(folded, 0u) << "the PUMA's parallel joints 2 and 3 give c_{23} terms";
}

TEST(SymbolicSeedModels, LatexNumbersAreExactWhereShort) {
  using emit::LatexPrinter;
  EXPECT_EQ(LatexPrinter::number(GiNaC::numeric(33, 400)), "0.0825");
  EXPECT_EQ(LatexPrinter::number(GiNaC::numeric(-7)), "-7");
  EXPECT_EQ(LatexPrinter::number(GiNaC::numeric(1, 3)), "\\frac{1}{3}");
  EXPECT_EQ(LatexPrinter::number(GiNaC::numeric(-2, 3)), "-\\frac{2}{3}");
  EXPECT_EQ(LatexPrinter::number(GiNaC::numeric(1, 30000)), "3.33333 \\cdot 10^{-5}");
  EXPECT_EQ(LatexPrinter::number(GiNaC::numeric(123456789, 1000000000)), "0.123457");
}

// The book's planar two-link arm (Sec. 7.3.2; robots/planar2.yaml: a1 = a2 = 1, k_r1 = 100): its 8
// parameters pi_1..pi_8 are dyngen's m1, mx1, Izz1, Im1, m2, mx2, Izz2, Im2, and their regressor
// columns obey y11 = a1 y12 - a1^2 y13, y14 = k_r1^2 y13, y15 = a2 y16 - a2^2 y17 + a1 y12 - a1^2
// y13 (docs/identification.md): exactly the regrouping dyngen finds.
TEST(SymbolicSeedModels, PlanarTwoLinkBaseParametersRegroupTheSeedsParameters) {
  const model::RobotModel robot =
      model::load_robot_yaml(std::string(DYNGEN_SOURCE_DIR) + "/robots/planar2.yaml");
  const SymbolTable symbols(robot);
  const DynamicParameters parameters = DynamicParameters::symbolic(robot, false);
  const BaseParameters base =
      base_parameters(regressor_program(robot, symbols, parameters), symbols, parameters);
  const std::vector<std::string> expected_names = {"mx1R",  "my1",  "Izz1R", "mx2R", "my2",
                                                   "Izz2R", "Im2",  "Fv1",   "Fcp1", "Fcn1",
                                                   "Fv2",   "Fcp2", "Fcn2"};
  EXPECT_EQ(base.names, expected_names);
  auto formula = [&](size_t b) {
    ex f = 0;
    for (const auto& [index, coefficient] : base.combination[b])
      f += coefficient * parameters.symbols()[static_cast<size_t>(index)];
    return f;
  };
  auto p = [&](const std::string& name) -> ex {
    for (int k = 0; k < parameters.size(); ++k)
      if (parameters.names()[static_cast<size_t>(k)] == name)
        return parameters.symbols()[static_cast<size_t>(k)];
    return 0;
  };
  EXPECT_TRUE((formula(0) - (p("mx1") + p("m1") + p("m2"))).is_zero()) << formula(0);
  EXPECT_TRUE((formula(2) - (p("Izz1") - p("m1") + 10000 * p("Im1") - p("m2"))).is_zero())
      << formula(2);
  EXPECT_TRUE((formula(3) - (p("mx2") + p("m2"))).is_zero()) << formula(3);
  EXPECT_TRUE((formula(5) - (p("Izz2") - p("m2"))).is_zero()) << formula(5);
  EXPECT_TRUE((formula(6) - p("Im2")).is_zero()) << formula(6);
}

// The same base set with a1, a2 marked as symbols (--symbolic-params): the regrouping
// coefficients are the seed's formulas in the lengths (the planar arm's a1 = a2 = 1 above hid
// them), right at any length.
TEST(SymbolicSeedModels, PlanarTwoLinkBaseParametersAreFormulasInTheMarkedLengths) {
  model::LoadOptions options;
  options.length_symbols = true;
  const model::RobotModel robot =
      model::load_robot_yaml(std::string(DYNGEN_SOURCE_DIR) + "/robots/planar2.yaml", options);
  const SymbolTable symbols(robot);
  const DynamicParameters parameters = DynamicParameters::symbolic(robot);
  ASSERT_TRUE(parameters.has_lengths());
  const BaseParameters base =
      base_parameters(regressor_program(robot, symbols, parameters), symbols, parameters);
  EXPECT_TRUE(base.formulas_in_lengths);
  auto p = [&](const std::string& name) -> ex {
    for (int k = 0; k < parameters.size(); ++k)
      if (parameters.names()[static_cast<size_t>(k)] == name)
        return parameters.symbols()[static_cast<size_t>(k)];
    ADD_FAILURE() << "no parameter " << name;
    return 0;
  };
  auto formula = [&](size_t b) {
    ex f = 0;
    for (const auto& [index, coefficient] : base.combination[b])
      f += coefficient * parameters.symbols()[static_cast<size_t>(index)];
    return f.expand();
  };
  const ex a1 = p("a1"), a2 = p("a2");
  EXPECT_EQ(base.names[0], "mx1R");
  EXPECT_TRUE((formula(0) - (p("mx1") + a1 * p("m1") + a1 * p("m2"))).expand().is_zero())
      << formula(0);
  EXPECT_TRUE((formula(2) - (p("Izz1") - a1 * a1 * p("m1") + 10000 * p("Im1") - a1 * a1 * p("m2")))
                  .expand()
                  .is_zero())
      << formula(2);
  EXPECT_TRUE((formula(3) - (p("mx2") + a2 * p("m2"))).expand().is_zero()) << formula(3);
  EXPECT_TRUE((formula(5) - (p("Izz2") - a2 * a2 * p("m2"))).expand().is_zero()) << formula(5);
}

}  // namespace
}  // namespace dyngen::symbolic
