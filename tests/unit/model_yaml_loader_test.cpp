// load_robot_yaml / parse_robot_yaml: the good path fills the exact model; every kind of bad
// input gives an InputError with the right field path, line, column and explanation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "model/yaml_loader.hpp"
#include "symbolic/joint_symbols.hpp"

namespace dyngen::model {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::Pi;

namespace fs = std::filesystem;

constexpr const char* kFileName = "robot.yaml";

bool Equal(const ex& a, const ex& b) { return (a - b).expand().is_zero(); }

::testing::AssertionResult Equal3(const ExVec3& actual, const ExVec3& expected) {
  for (int i = 0; i < 3; ++i)
    if (!Equal(actual[i], expected[i]))
      return ::testing::AssertionFailure()
             << "component " << i << " is " << actual[i] << ", expected " << expected[i];
  return ::testing::AssertionSuccess();
}

/// Parses `text` and checks that it fails with exactly this field, position and message part.
::testing::AssertionResult FailsWith(const std::string& text, const std::string& field, int line,
                                     int column, const std::string& phrase) {
  try {
    parse_robot_yaml(text, kFileName);
  } catch (const InputError& error) {
    const std::string prefix = std::string(kFileName) + ":" + std::to_string(line) + ":" +
                               std::to_string(column) + ": error: ";
    const std::string what = error.what();
    if (error.field() != field || error.location().file != kFileName ||
        error.location().line != line || error.location().column != column ||
        error.message().find(phrase) == std::string::npos || what.rfind(prefix, 0) != 0 ||
        what.find(phrase) == std::string::npos)
      return ::testing::AssertionFailure()
             << "got     " << what << "\n  (field \"" << error.field() << "\")\nexpected " << prefix
             << field << ": ...\"" << phrase << "\"...";
    return ::testing::AssertionSuccess();
  } catch (const std::exception& other) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << other.what();
  }
  return ::testing::AssertionFailure() << "was accepted";
}

// Three lines of a valid header; the joint list follows from line 4.
std::string Robot(const std::string& joints) {
  return "name: arm\n"
         "gravity: [0, 0, -9.81]\n"
         "joints:\n" +
         joints;
}

// A valid joint (4 lines) to put before or after the one under test.
const std::string kGoodJoint =
    "  - name: j0\n"
    "    type: revolute\n"
    "    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n"
    "    link: {mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n";

// A joint whose link block is `link` (given from line 7 on, indented by 4).
std::string JointWithLink(const std::string& link) {
  return Robot(
      "  - name: j0\n"
      "    type: revolute\n"
      "    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n" +
      link);
}

// A valid joint followed by `extra` keys (from line 8 on, indented by 4).
std::string JointWith(const std::string& extra) { return Robot(kGoodJoint + extra); }

// ---------------------------------------------------------------------------------------------
// The good path.

const char* const kCompleteRobot = R"(# every feature of the format
name: demo_arm
gravity: [0, 0, -9.81]
joints:
  - name: base_yaw
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.0825, theta: 0}
    link:
      mass: 3.3e-05
      com: [0, 1/3, -0.1]
      inertia: {xx: 0.02, yy: 0.03, zz: 0.04, xy: -0.001, yz: 0.002}
    motor:
      gear_ratio: -100
      inertia: 1.2e-4
      mass: 0.5
      transverse_inertia: 1e-5
      position: [0, 0, 0.1]
      axis: [0, 0, 1]
    friction: {viscous: 0.5, coulomb: 0.3}
    limits: {lower: -pi, upper: pi, velocity: 3*pi/4, effort: 100}
  - name: elbow
    type: revolute
    mdh: {a: 0.4, alpha: -pi/2, d: 0, theta: pi/2}
    link:
      mass: 2
      com: [0.2, 0, 0]
      inertia: [[0.01, 0, 0], [0, 0.02, 0.001], [0, 0.001, 0.02]]
    motor: {gear_ratio: 50, inertia: 0}
    friction: {coulomb: [0.395, -0.435]}
  - name: slide
    type: prismatic
    origin: {xyz: [0.1, 0, 0], rpy: [0, pi/2, 0]}
    axis: [0.6, 0.8, 0]
    link:
      mass: 1
      com: [0, 0, 0]
      inertia: {xx: 0, yy: 0, zz: 0}
    limits: {lower: 0, upper: "0.5"}
tool: {xyz: [0, 0, 0.1], rpy: [0, 0, pi]}
)";

TEST(YamlLoader, CompleteRobotIsReadExactly) {
  const RobotModel robot = parse_robot_yaml(kCompleteRobot, "complete.yaml");
  EXPECT_EQ(robot.name, "demo_arm");
  EXPECT_EQ(robot.source_file, "complete.yaml");
  EXPECT_TRUE(Equal3(robot.gravity, {0, 0, numeric(-981, 100)}));
  ASSERT_EQ(robot.dof(), 3);

  const Joint& base = robot.joints[0];
  EXPECT_EQ(base.name, "base_yaw");
  EXPECT_EQ(base.type, JointType::kRevolute);
  EXPECT_EQ(base.convention, FrameConvention::kStandardDH);
  EXPECT_TRUE(Equal(base.dh.a, 0));
  EXPECT_TRUE(Equal(base.dh.alpha, Pi / 2));
  EXPECT_TRUE(Equal(base.dh.d, numeric(33, 400)));
  EXPECT_TRUE(Equal(base.dh.theta, 0));
  EXPECT_EQ(base.location.file, "complete.yaml");
  EXPECT_EQ(base.location.line, 5);
  EXPECT_EQ(base.location.column, 5);
  EXPECT_TRUE(Equal(base.link.mass, numeric(33, 1000000)));
  EXPECT_TRUE(Equal3(base.link.com, {0, numeric(1, 3), numeric(-1, 10)}));
  EXPECT_TRUE(Equal3(base.link.inertia[0], {numeric(1, 50), numeric(-1, 1000), 0}));
  EXPECT_TRUE(Equal3(base.link.inertia[1], {numeric(-1, 1000), numeric(3, 100), numeric(1, 500)}));
  EXPECT_TRUE(Equal3(base.link.inertia[2], {0, numeric(1, 500), numeric(1, 25)}));
  ASSERT_TRUE(base.motor.has_value());
  EXPECT_TRUE(Equal(base.motor->gear_ratio, -100));
  EXPECT_TRUE(Equal(base.motor->inertia, numeric(12, 100000)));
  EXPECT_TRUE(Equal(base.motor->mass, numeric(1, 2)));
  EXPECT_TRUE(Equal(base.motor->transverse_inertia, numeric(1, 100000)));
  ASSERT_TRUE(base.motor->position.has_value());
  EXPECT_TRUE(Equal3(*base.motor->position, {0, 0, numeric(1, 10)}));
  ASSERT_TRUE(base.motor->axis.has_value());
  EXPECT_TRUE(Equal3(*base.motor->axis, {0, 0, 1}));
  EXPECT_TRUE(Equal(base.friction.viscous, numeric(1, 2)));
  EXPECT_TRUE(Equal(base.friction.coulomb_positive, numeric(3, 10)));
  EXPECT_TRUE(Equal(base.friction.coulomb_negative, numeric(-3, 10)));
  ASSERT_TRUE(base.limits.lower && base.limits.upper && base.limits.velocity && base.limits.effort);
  EXPECT_TRUE(Equal(*base.limits.lower, -Pi));
  EXPECT_TRUE(Equal(*base.limits.upper, Pi));
  EXPECT_TRUE(Equal(*base.limits.velocity, 3 * Pi / 4));
  EXPECT_TRUE(Equal(*base.limits.effort, 100));

  const Joint& elbow = robot.joints[1];
  EXPECT_EQ(elbow.name, "elbow");
  EXPECT_EQ(elbow.convention, FrameConvention::kModifiedDH);
  EXPECT_TRUE(Equal(elbow.dh.a, numeric(2, 5)));
  EXPECT_TRUE(Equal(elbow.dh.alpha, -Pi / 2));
  EXPECT_TRUE(Equal(elbow.dh.d, 0));
  EXPECT_TRUE(Equal(elbow.dh.theta, Pi / 2));
  EXPECT_EQ(elbow.location.line, 21);
  EXPECT_TRUE(Equal3(elbow.link.inertia[1], {0, numeric(1, 50), numeric(1, 1000)}));
  EXPECT_TRUE(Equal3(elbow.link.inertia[2], {0, numeric(1, 1000), numeric(1, 50)}));
  ASSERT_TRUE(elbow.motor.has_value());
  EXPECT_TRUE(Equal(elbow.motor->gear_ratio, 50));
  EXPECT_TRUE(Equal(elbow.motor->inertia, 0));
  EXPECT_TRUE(Equal(elbow.motor->mass, 0));  // defaults
  EXPECT_TRUE(Equal(elbow.motor->transverse_inertia, 0));
  EXPECT_FALSE(elbow.motor->position.has_value());
  EXPECT_FALSE(elbow.motor->axis.has_value());
  EXPECT_TRUE(Equal(elbow.friction.viscous, 0));
  EXPECT_TRUE(Equal(elbow.friction.coulomb_positive, numeric(395, 1000)));
  EXPECT_TRUE(Equal(elbow.friction.coulomb_negative, numeric(-435, 1000)));
  EXPECT_FALSE(elbow.limits.lower || elbow.limits.upper || elbow.limits.velocity ||
               elbow.limits.effort);

  const Joint& slide = robot.joints[2];
  EXPECT_EQ(slide.type, JointType::kPrismatic);
  EXPECT_EQ(slide.convention, FrameConvention::kGeneral);
  EXPECT_TRUE(Equal3(slide.origin.xyz, {numeric(1, 10), 0, 0}));
  EXPECT_TRUE(Equal3(slide.origin.rpy, {0, Pi / 2, 0}));
  EXPECT_TRUE(Equal3(slide.axis, {numeric(3, 5), numeric(4, 5), 0}));
  EXPECT_FALSE(slide.motor.has_value());
  EXPECT_TRUE(Equal3(slide.link.inertia[0], {0, 0, 0}));   // a point mass
  EXPECT_TRUE(Equal(*slide.limits.upper, numeric(1, 2)));  // quoted numbers are numbers too
  EXPECT_FALSE(slide.limits.velocity.has_value());

  ASSERT_TRUE(robot.tool.has_value());
  EXPECT_TRUE(Equal3(robot.tool->translation, {0, 0, numeric(1, 10)}));
  // rpy [0, 0, pi]: Rz(pi), exactly.
  EXPECT_TRUE(Equal3(robot.tool->rotation[0], {-1, 0, 0}));
  EXPECT_TRUE(Equal3(robot.tool->rotation[1], {0, -1, 0}));
  EXPECT_TRUE(Equal3(robot.tool->rotation[2], {0, 0, 1}));
}

TEST(YamlLoader, OriginKeysDefaultToZeroAndToolIsOptional) {
  const RobotModel robot = parse_robot_yaml(Robot("  - name: j0\n"
                                                  "    type: revolute\n"
                                                  "    origin: {}\n"
                                                  "    axis: [0, -1, 0]\n"
                                                  "    link: {mass: 1, com: [0, 0, 0], inertia: "
                                                  "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n"),
                                            kFileName);
  ASSERT_EQ(robot.dof(), 1);
  EXPECT_TRUE(Equal3(robot.joints[0].origin.xyz, {0, 0, 0}));
  EXPECT_TRUE(Equal3(robot.joints[0].origin.rpy, {0, 0, 0}));
  EXPECT_TRUE(Equal3(robot.joints[0].axis, {0, -1, 0}));
  EXPECT_FALSE(robot.tool.has_value());
}

TEST(YamlLoader, SourceShaIsSha256OfTheBytes) {
  // Lengths 247, 248, 255, 256, 311, 312 bytes cover every SHA-256 padding case (55, 56, 63
  // and 0 bytes mod 64); the digests are from sha256sum.
  const std::string base =
      "name: pendulum\ngravity: [0, 0, -9.81]\njoints:\n  - name: shoulder\n    type: revolute\n"
      "    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}\n    link: {mass: 2, com: [-0.25, 0, 0], "
      "inertia: {xx: 0, yy: 0.0417, zz: 0.0417}}\n";
  ASSERT_EQ(base.size(), 209u);
  const std::vector<std::pair<std::size_t, std::string>> cases = {
      {247, "c39dd000d86a2d8569b9e262dfe9ea5dd770da609104918f82245b85771cbca7"},
      {248, "aeecefc690feaba5f6ed122015b49c42e5d0be78425f692ab91a2e7cf16251f2"},
      {255, "d99bd25e6ded83ff916fa4ba12bee5c80e1510563dd877c62d32ec3d3a6d616b"},
      {256, "abf2d8eb7421488f3df9ba626b5f763f6e3aed5e8538ef7b0474ea4512b189cd"},
      {311, "c24f140e988ad75fb93b0c13887c2eed1bb1e4f0c3803bafe24fe8f821944350"},
      {312, "4845f390536d3b4dc1a4bb5c39fd9b4dfc8d9e75c38abf4ed2a07c4ec67c86ce"}};
  for (const auto& [length, digest] : cases) {
    const std::string text = base + "#" + std::string(length - base.size() - 2, 'x') + "\n";
    ASSERT_EQ(text.size(), length);
    EXPECT_EQ(parse_robot_yaml(text, kFileName).source_sha256, digest) << length << " bytes";
  }
}

// ---------------------------------------------------------------------------------------------
// The mass-property forms (docs/robot-format.md, "link") and physical_consistency.

// One revolute joint whose link is `link` (a flow mapping), and `top` before the joints.
std::string OneLink(const std::string& link, const std::string& top = "") {
  return "name: arm\n"
         "gravity: [0, 0, -9.81]\n" +
         top +
         "joints:\n"
         "  - name: j0\n"
         "    type: revolute\n"
         "    dh: {a: 0.3, alpha: 0, d: 0, theta: 0}\n"
         "    link: " +
         link + "\n";
}

::testing::AssertionResult SameBody(const LinkInertial& a, const LinkInertial& b) {
  if (!Equal(a.mass, b.mass)) return ::testing::AssertionFailure() << "mass differs";
  if (::testing::AssertionResult r = Equal3(a.com, b.com); !r) return r << " (com)";
  for (int i = 0; i < 3; ++i)
    if (::testing::AssertionResult r = Equal3(a.inertia[i], b.inertia[i]); !r)
      return r << " (inertia row " << i << ")";
  return ::testing::AssertionSuccess();
}

TEST(YamlLoaderForms, LinkFrameAndParameterFormsAreTheCentreOfMassFormExactly) {
  // m = 2, c = (0.1, -0.2, 0.3), I_C with products; I_O = I_C + m (c^T c E - c c^T).
  const RobotModel com = parse_robot_yaml(
      OneLink("{mass: 2, com: [0.1, -0.2, 0.3], inertia: {xx: 0.05, yy: 0.06, zz: 0.07, xy: "
              "0.001, xz: -0.002, yz: 0.003}}"),
      kFileName);
  const RobotModel about_origin = parse_robot_yaml(
      OneLink("{mass: 2, com: [0.1, -0.2, 0.3], inertia_about: link_frame, inertia: {xx: 0.31, "
              "yy: 0.26, zz: 0.17, xy: 0.041, xz: -0.062, yz: 0.123}}"),
      kFileName);
  const RobotModel vector = parse_robot_yaml(
      OneLink("{parameters: [2, 0.2, -0.4, 0.6, 0.31, 0.041, -0.062, 0.26, 0.123, 0.17]}"),
      kFileName);
  EXPECT_TRUE(SameBody(about_origin.joints[0].link, com.joints[0].link));
  EXPECT_TRUE(SameBody(vector.joints[0].link, com.joints[0].link));
  EXPECT_TRUE(Equal(vector.joints[0].link.com[1], numeric(-1, 5)));  // my / m exactly
  EXPECT_TRUE(com.unchecked_bodies.empty());
}

TEST(YamlLoaderForms, AMasslessBodyIsTheSameAboutAnyPoint) {
  const RobotModel model =
      parse_robot_yaml(OneLink("{parameters: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0.35]}"), kFileName);
  EXPECT_TRUE(model.joints[0].link.mass.is_zero());
  EXPECT_TRUE(Equal(model.joints[0].link.inertia[2][2], numeric(7, 20)));
}

TEST(YamlLoaderForms, PhysicalConsistencyFalseKeepsABodyAsWrittenWithAWarning) {
  // About its centre of mass this tensor is diag(0.01, 0.05, 0.01): I1 + I2 < I3.
  const std::string link =
      "{parameters: [1, 0.2, 0, 0, 0.01, 0, 0, 0.09, 0, 0.05], physical_consistency: false}";
  const RobotDescription description = parse_robot_description_yaml(OneLink(link), kFileName);
  ASSERT_EQ(description.warnings.size(), 1u);
  EXPECT_EQ(description.warnings[0].field, "joints[0].link.parameters");
  EXPECT_NE(description.warnings[0].message.find("kept as written although not physical"),
            std::string::npos)
      << description.warnings[0].message;
  const RobotModel model = assemble_robot(description);
  EXPECT_EQ(model.unchecked_bodies, std::vector<std::string>{"joints[0].link"});
  EXPECT_TRUE(Equal(model.joints[0].link.inertia[2][2], numeric(1, 100)));
  // The same with the file's key; without either it is an error naming both ways out.
  const std::string checked_link = "{parameters: [1, 0.2, 0, 0, 0.01, 0, 0, 0.09, 0, 0.05]}";
  EXPECT_NO_THROW(
      parse_robot_yaml(OneLink(checked_link, "physical_consistency: false\n"), kFileName));
  EXPECT_TRUE(FailsWith(OneLink(checked_link), "joints[0].link.parameters", 7, 24,
                        "(physical_consistency: false accepts a published set as written)"));
  // A link's own key wins over the file's.
  EXPECT_TRUE(FailsWith(
      OneLink("{parameters: [1, 0.2, 0, 0, 0.01, 0, 0, 0.09, 0, 0.05], physical_consistency: "
              "true}",
              "physical_consistency: false\n"),
      "joints[0].link.parameters", 8, 24, "triangle inequality"));
}

TEST(YamlLoaderForms, APhysicalBodyUnderTheOptOutIsNotListed) {
  const RobotModel model =
      parse_robot_yaml(OneLink("{mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}",
                               "physical_consistency: false\n"),
                       kFileName);
  EXPECT_TRUE(model.unchecked_bodies.empty());
}

TEST(YamlLoaderForms, MergedBodiesAreCheckedUnlessOneOfThemIsKeptAsWritten) {
  const std::string chain =
      "  - name: j0\n"
      "    type: revolute\n"
      "    dh: {a: 0.3, alpha: 0, d: 0, theta: 0}\n"
      "    link: {mass: 1, com: [0, 0, 0], inertia: {xx: 0, yy: 0, zz: 0}}\n"
      "  - name: bracket\n"
      "    type: fixed\n"
      "    link: {mass: 0, com: [0, 0, 0], inertia: {xx: 0, yy: 0.35, zz: 0}";
  EXPECT_TRUE(FailsWith(Robot(chain + "}\n"), "joints[1].link", 10, 11,
                        "merged with the link it is fixed to, the body is not physical"));
  const RobotModel kept =
      parse_robot_yaml(Robot(chain + ", physical_consistency: false}\n"), kFileName);
  EXPECT_TRUE(Equal(kept.joints[0].link.inertia[1][1], numeric(7, 20)));
}

TEST(YamlLoaderForms, MotorSideFrictionIsCarriedThroughTheGear) {
  // k_r = -50: the Coulomb torques scale by |k_r| and keep the joint's direction (the Robotics
  // Toolbox's Link.friction); the offset, a motor torque, by k_r.
  const RobotModel reversed = parse_robot_yaml(
      OneLink("{mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n"
              "    motor: {gear_ratio: -50, inertia: 1e-4}\n"
              "    friction: {side: motor, viscous: 0.001, coulomb: [0.02, -0.03], offset: 0.01}"),
      kFileName);
  const Friction& f = reversed.joints[0].friction;
  EXPECT_TRUE(Equal(f.viscous, numeric(5, 2)));            // k_r^2 B_m
  EXPECT_TRUE(Equal(f.coulomb_positive, 1));               // |k_r| T_c+
  EXPECT_TRUE(Equal(f.coulomb_negative, numeric(-3, 2)));  // |k_r| T_c-
  ASSERT_TRUE(f.offset.has_value());
  EXPECT_TRUE(Equal(*f.offset, numeric(-1, 2)));  // k_r F_o
  const RobotModel symmetric =
      parse_robot_yaml(OneLink("{mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n"
                               "    friction: {coulomb: 0.01, side: motor}\n"
                               "    motor: {gear_ratio: 100, inertia: 1e-4}"),
                       kFileName);
  EXPECT_TRUE(Equal(symmetric.joints[0].friction.coulomb_positive, 1));
  EXPECT_TRUE(Equal(symmetric.joints[0].friction.coulomb_negative, -1));
  const RobotModel joint_side =
      parse_robot_yaml(OneLink("{mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n"
                               "    friction: {coulomb: 0.01, side: joint}"),
                       kFileName);
  EXPECT_TRUE(Equal(joint_side.joints[0].friction.coulomb_positive, numeric(1, 100)));
}

TEST(YamlLoader, LoadsTheMinimalFileFromDisk) {
  const std::string path = std::string(DYNGEN_SOURCE_DIR) + "/tests/data/good/minimal.yaml";
  const RobotModel robot = load_robot_yaml(path);
  EXPECT_EQ(robot.source_file, path);
  EXPECT_EQ(robot.source_sha256.size(), 64u);
  EXPECT_EQ(robot.name, "pendulum");
  ASSERT_EQ(robot.dof(), 1);
  EXPECT_TRUE(Equal(robot.joints[0].dh.a, numeric(1, 2)));
  EXPECT_TRUE(Equal(robot.joints[0].link.inertia[1][1], numeric(417, 10000)));
}

TEST(YamlLoader, LoadsEverySampleRobot) {
  const fs::path robots = fs::path(DYNGEN_SOURCE_DIR) / "robots";
  if (!fs::is_directory(robots)) GTEST_SKIP() << "no robots/ directory";
  for (const auto& entry : fs::directory_iterator(robots)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    try {
      const RobotModel robot = load_robot_yaml(entry.path().string());
      EXPECT_EQ(robot.name, entry.path().stem().string()) << "name must equal the file's stem";
    } catch (const InputError& error) {
      ADD_FAILURE() << error.what();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Files that cannot be read, or are not text.

class YamlLoaderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("dyngen_model_test_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = (directory_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  fs::path directory_;
};

TEST_F(YamlLoaderFiles, MissingFile) {
  const std::string path = (directory_ / "no_such_robot.yaml").string();
  try {
    load_robot_yaml(path);
    FAIL() << "a missing file was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.location().file, path);
    EXPECT_EQ(error.field(), "");
    EXPECT_EQ(std::string(error.what()),
              path + ": error: cannot open the robot file: No such file or directory");
  }
}

TEST_F(YamlLoaderFiles, DirectoryInsteadOfFile) {
  try {
    load_robot_yaml(directory_.string());
    FAIL() << "a directory was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("it is a directory"), std::string::npos);
  }
}

TEST_F(YamlLoaderFiles, BinaryFileWithNulBytes) {
  const std::string path = Write("binary.yaml", std::string("\x7f"
                                                            "ELF\x02\x01\x01\0\0\0",
                                                            10));
  try {
    load_robot_yaml(path);
    FAIL() << "a binary file was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ":1:8: error: not a text file: found a NUL byte (expected UTF-8 YAML)");
  }
}

TEST_F(YamlLoaderFiles, InvalidUtf8) {
  // A Latin-1 "é" (0xe9) on line 2, after a valid UTF-8 "é" on line 1.
  const std::string path = Write("latin1.yaml", "# caf\xc3\xa9\nname: caf\xe9\n");
  try {
    load_robot_yaml(path);
    FAIL() << "invalid UTF-8 was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(
        std::string(error.what()),
        path + ":2:10: error: not a text file: invalid UTF-8 byte 0xe9 (expected UTF-8 YAML)");
  }
}

TEST(YamlLoaderText, Utf8EdgeCases) {
  // Overlong encodings, surrogates, code points above U+10FFFF and truncated sequences.
  for (const std::string bad : {"\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80",
                                "\xf8\x88\x80\x80\x80", "\xe2\x82", "\x80"})
    EXPECT_TRUE(FailsWith("name: x\n# " + bad + "\n", "", 2, 3, "invalid UTF-8")) << bad;
  // Valid multi-byte text (in a comment and in a string) is fine up to the YAML checks.
  EXPECT_TRUE(FailsWith("# \xe2\x82\xac \xf0\x9f\xa4\x96\nname: \"r\xc3\xb6\x62ot\"\n", "name", 2,
                        7, "expected a C++ identifier"));
}

// ---------------------------------------------------------------------------------------------
// YAML structure.

TEST(YamlLoaderErrors, SyntaxError) {
  EXPECT_TRUE(
      FailsWith("name: arm\ngravity: [0, 0, -9.81\njoints: []\n", "", 3, 7, "invalid YAML: "));
  EXPECT_TRUE(FailsWith("name: arm\n  gravity: 1\n", "", 2, 10, "invalid YAML: illegal map value"));
}

TEST(YamlLoaderErrors, EmptyDocument) {
  EXPECT_TRUE(FailsWith("", "", 1, 1, "got an empty document"));
  EXPECT_TRUE(FailsWith("# only a comment\n", "", 1, 1, "got an empty document"));
}

TEST(YamlLoaderErrors, MoreThanOneDocument) {
  EXPECT_TRUE(FailsWith(JointWith("") + "---\nname: second\n", "", 8, 1,
                        "expected a single YAML document, found 2"));
}

TEST(YamlLoaderErrors, TopLevelNotAMapping) {
  EXPECT_TRUE(
      FailsWith("- name: arm\n", "", 1, 1,
                "expected a mapping with keys name, gravity, joints (and optional base, tool, "
                "payload, frames, loops, actuated, physical_consistency, rotor_model), got a list "
                "of 1 item"));
  EXPECT_TRUE(FailsWith("just a sentence\n", "", 1, 1, "got \"just a sentence\""));
}

TEST(YamlLoaderErrors, UnknownKeys) {
  EXPECT_TRUE(
      FailsWith(JointWith("") + "colour: red\n", "colour", 8, 1,
                "unknown key \"colour\" (allowed keys: name, gravity, base, joints, tool, payload, "
                "frames, loops, actuated, physical_consistency, rotor_model)"));
  EXPECT_TRUE(FailsWith(JointWith("    mass: 3\n"), "joints[0].mass", 8, 5,
                        "unknown key \"mass\" (allowed keys: name, type, parent, dh, mdh, "
                        "origin, axis, link, motor, friction, limits, coupling)"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    dh: {a: 0, alpha: 0, d: 0, theta: 0, offset: 0}\n"),
                        "joints[0].dh.offset", 6, 42,
                        "unknown key \"offset\" (allowed keys: a, alpha, d, theta)"));
  EXPECT_TRUE(FailsWith(JointWithLink("    link: {mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: "
                                      "1, zz: 1}, volume: 2}\n"),
                        "joints[0].link.volume", 7, 69,
                        "unknown key \"volume\" (allowed keys: mass, com, origin, inertia, "
                        "inertia_about, parameters, physical_consistency)"));
  EXPECT_TRUE(FailsWith(JointWithLink("    link: {mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: "
                                      "1, zz: 1, ixy: 0}}\n"),
                        "joints[0].link.inertia.ixy", 7, 68,
                        "unknown key \"ixy\" (allowed keys: xx, yy, zz, xy, xz, yz)"));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 1, inertia: 0, ratio: 2}\n"),
                        "joints[0].motor.ratio", 8, 40,
                        "unknown key \"ratio\" (allowed keys: gear_ratio, inertia, mass, "
                        "transverse_inertia, position, axis)"));
  EXPECT_TRUE(FailsWith(
      JointWith("    friction: {viscous: 1, static: 2}\n"), "joints[0].friction.static", 8, 28,
      "unknown key \"static\" (allowed keys: viscous, coulomb, smooth, offset, side)"));
  EXPECT_TRUE(FailsWith(JointWith("    limits: {min: 0}\n"), "joints[0].limits.min", 8, 14,
                        "unknown key \"min\" (allowed keys: lower, upper, velocity, effort)"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    origin: {xyz: [0, 0, 0], quat: [1, 0, 0, 0]}\n"
                              "    axis: [0, 0, 1]\n"),
                        "joints[0].origin.quat", 6, 30,
                        "unknown key \"quat\" (allowed keys: xyz, rpy)"));
  EXPECT_TRUE(FailsWith(JointWith("") + "tool: {xyz: [0, 0, 0], frame: base}\n", "tool.frame", 8,
                        24, "unknown key \"frame\" (allowed keys: xyz, rpy)"));
}

TEST(YamlLoaderErrors, DuplicateKey) {
  EXPECT_TRUE(FailsWith(JointWith("") + "name: again\n", "name", 8, 1,
                        "duplicate key \"name\" (first given at line 1)"));
}

TEST(YamlLoaderErrors, KeyThatIsNotAName) {
  EXPECT_TRUE(FailsWith(JointWith("") + "? [a, b]\n: 1\n", "", 8, 3,
                        "expected a key name, got a list of 2 items as a key"));
}

TEST(YamlLoaderErrors, MissingRequiredKeys) {
  // A missing key is reported at the mapping that should contain it.
  EXPECT_TRUE(FailsWith("gravity: [0, 0, -9.81]\njoints: []\n", "name", 1, 1,
                        "missing required key \"name\""));
  EXPECT_TRUE(
      FailsWith("name: arm\njoints: []\n", "gravity", 1, 1, "missing required key \"gravity\""));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, 0, -9.81]\n", "joints", 1, 1,
                        "missing required key \"joints\""));
  EXPECT_TRUE(FailsWith(Robot("  - type: revolute\n"), "joints[0].name", 4, 5,
                        "missing required key \"name\""));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n"),
                        "joints[0].type", 4, 5,
                        "missing required key \"type\" (revolute, prismatic or fixed)"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n"),
                        "joints[0].link", 4, 5, "missing required key \"link\""));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n    dh: {a: 0, alpha: 0, d: 0}\n"),
                        "joints[0].dh.theta", 6, 9,
                        "missing required key \"theta\" (all four of a, alpha, d, theta are "
                        "required; write 0 explicitly)"));
  EXPECT_TRUE(
      FailsWith(Robot("  - name: j0\n    type: revolute\n    mdh: {alpha: 0, d: 0, theta: 0}\n"),
                "joints[0].mdh.a", 6, 10, "missing required key \"a\""));
  EXPECT_TRUE(
      FailsWith(JointWithLink("    link: {com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n"),
                "joints[0].link.mass", 7, 11, "missing required key \"mass\""));
  EXPECT_TRUE(FailsWith(JointWithLink("    link: {mass: 1, inertia: {xx: 1, yy: 1, zz: 1}}\n"),
                        "joints[0].link.com", 7, 11, "missing required key \"com\""));
  EXPECT_TRUE(FailsWith(JointWithLink("    link: {mass: 1, com: [0, 0, 0]}\n"),
                        "joints[0].link.inertia", 7, 11, "missing required key \"inertia\""));
  EXPECT_TRUE(
      FailsWith(JointWithLink("    link: {mass: 1, com: [0, 0, 0], inertia: {xx: 1, zz: 1}}\n"),
                "joints[0].link.inertia.yy", 7, 46,
                "missing required key \"yy\" (the moments xx, yy, zz are required; "
                "omitted products are 0)"));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {inertia: 0}\n"), "joints[0].motor.gear_ratio", 8, 12,
                        "missing required key \"gear_ratio\""));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 1}\n"), "joints[0].motor.inertia", 8, 12,
                        "missing required key \"inertia\""));
}

TEST(YamlLoaderErrors, WrongNodeTypes) {
  EXPECT_TRUE(
      FailsWith("name: [arm]\n", "name", 1, 7,
                "expected a C++ identifier ([A-Za-z_][A-Za-z0-9_]*), got a list of 1 item"));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: {x: 0}\n", "gravity", 2, 10,
                        "expected a list of 3 numbers [gx, gy, gz] (m/s^2), got a mapping"));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, 0, -9.81]\njoints: {j0: 1}\n", "joints", 3, 9,
                        "expected a non-empty list of joints, got a mapping"));
  EXPECT_TRUE(FailsWith(Robot("  - j0\n"), "joints[0]", 4, 5,
                        "expected a joint mapping {name, type, dh | mdh | origin + axis, link, "
                        "...}, got \"j0\""));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: [revolute]\n"), "joints[0].type", 5, 11,
                        "expected revolute, prismatic or fixed, got a list of 1 item"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n    dh: [0, 0, 0, 0]\n"),
                        "joints[0].dh", 6, 9,
                        "expected a mapping {a, alpha, d, theta}, got a list of 4 items"));
  EXPECT_TRUE(FailsWith(JointWithLink("    link: 1\n"), "joints[0].link", 7, 11,
                        "expected a mapping {mass, com, inertia}, {mass, origin, inertia} or "
                        "{parameters: [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]}, got \"1\""));
  EXPECT_TRUE(
      FailsWith(JointWithLink("    link:\n"), "joints[0].link", 7, 5,
                "expected a mapping {mass, com, inertia}, {mass, origin, inertia} or {parameters: "
                "[m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]}, got an empty value"));
  EXPECT_TRUE(FailsWith(JointWithLink("    link: {mass: [1], com: [0, 0, 0], inertia: {xx: 1, "
                                      "yy: 1, zz: 1}}\n"),
                        "joints[0].link.mass", 7, 18, "expected a number"));
  EXPECT_TRUE(FailsWith(JointWithLink("    link: {mass: 1, com: [0, 0, 0], inertia: 1}\n"),
                        "joints[0].link.inertia", 7, 46,
                        "expected an inertia tensor: a mapping {xx, yy, zz, xy, xz, yz} or a 3x3 "
                        "nested list, got \"1\""));
  EXPECT_TRUE(FailsWith(JointWith("    motor: 5\n"), "joints[0].motor", 8, 12,
                        "expected a mapping {gear_ratio, inertia, mass, transverse_inertia, "
                        "position, axis}, got \"5\""));
  EXPECT_TRUE(FailsWith(
      JointWith("    friction: [1, 2]\n"), "joints[0].friction", 8, 15,
      "expected a mapping {viscous, coulomb or smooth, offset, side}, got a list of 2 items"));
  EXPECT_TRUE(FailsWith(JointWith("    friction: {coulomb: {pos: 1}}\n"),
                        "joints[0].friction.coulomb", 8, 25,
                        "expected a number or a list [F_pos, F_neg], got a mapping"));
  EXPECT_TRUE(
      FailsWith(JointWith("    limits: [0, 1]\n"), "joints[0].limits", 8, 13,
                "expected a mapping {lower, upper, velocity, effort}, got a list of 2 items"));
  EXPECT_TRUE(
      FailsWith(JointWith("") + "tool: [0, 0, 1]\n", "tool", 8, 7,
                "expected a mapping {xyz: [x, y, z], rpy: [r, p, y]}, got a list of 3 items"));
}

// ---------------------------------------------------------------------------------------------
// Numbers.

TEST(YamlLoaderErrors, NumbersThatAreNotNumbers) {
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, 0, .nan]\n", "gravity[2]", 2, 17,
                        "expected a finite number, got .nan (NaN and infinities are not allowed)"));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, -.inf, 0]\n", "gravity[1]", 2, 14,
                        "expected a finite number, got -.inf"));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, 0, \"inf\"]\n", "gravity[2]", 2, 17,
                        "expected a finite number, got inf"));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, 0, -9.81m]\n", "gravity[2]", 2, 17,
                        "expected a number (integer, decimal, fraction such as 1/3, or multiple "
                        "of pi such as 3*pi/4), got \"-9.81m\""));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, 0, 1/0]\n", "gravity[2]", 2, 17,
                        "expected a number, got 1/0 (division by zero)"));
  // yaml-cpp reads an empty flow entry as an empty value; it is reported at the list.
  EXPECT_TRUE(
      FailsWith("name: arm\ngravity: [0, , 0]\n", "gravity[1]", 2, 10, "got an empty value"));
  EXPECT_TRUE(FailsWith("name: arm\ngravity:\n  - 0\n  -\n  - 0\n", "gravity[1]", 3, 3,
                        "expected a number (integer, decimal, fraction such as 1/3, or multiple "
                        "of pi such as 3*pi/4), got an empty value"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    dh: {a: 0, alpha: 90deg, d: 0, theta: 0}\n"),
                        "joints[0].dh.alpha", 6, 23, "got \"90deg\""));
}

// ---------------------------------------------------------------------------------------------
// Top level.

TEST(YamlLoaderErrors, NameNotAnIdentifier) {
  EXPECT_TRUE(FailsWith("name: 3dof\n", "name", 1, 7,
                        "expected a C++ identifier ([A-Za-z_][A-Za-z0-9_]*), got \"3dof\""));
  EXPECT_TRUE(FailsWith("name: my-robot\n", "name", 1, 7, "got \"my-robot\""));
  EXPECT_TRUE(FailsWith("name: \"\"\n", "name", 1, 7, "got \"\""));
  EXPECT_TRUE(FailsWith("name: class\n", "name", 1, 7,
                        "expected a C++ identifier, got the C++ keyword \"class\""));
}

TEST(YamlLoaderErrors, GravityNotThreeNumbers) {
  EXPECT_TRUE(
      FailsWith("name: arm\ngravity: [0, -9.81]\n", "gravity", 2, 10,
                "expected a list of 3 numbers [gx, gy, gz] (m/s^2), got a list of 2 items"));
  EXPECT_TRUE(FailsWith("name: arm\ngravity: -9.81\n", "gravity", 2, 10, "got \"-9.81\""));
}

TEST(YamlLoaderErrors, EmptyJointList) {
  EXPECT_TRUE(FailsWith("name: arm\ngravity: [0, 0, -9.81]\njoints: []\n", "joints", 3, 9,
                        "expected a non-empty list of joints, got an empty list"));
}

// ---------------------------------------------------------------------------------------------
// Joints.

TEST(YamlLoaderErrors, DuplicateJointNames) {
  EXPECT_TRUE(FailsWith(Robot(kGoodJoint + kGoodJoint), "joints[1].name", 8, 11,
                        "duplicate joint name \"j0\" (already used by joints[0] at line 4)"));
}

TEST(YamlLoaderErrors, JointNameNotAnIdentifier) {
  EXPECT_TRUE(FailsWith(Robot("  - name: joint 1\n"), "joints[0].name", 4, 11,
                        "expected a C++ identifier ([A-Za-z_][A-Za-z0-9_]*), got \"joint 1\""));
  EXPECT_TRUE(FailsWith(Robot("  - name: int\n"), "joints[0].name", 4, 11, "the C++ keyword"));
}

TEST(YamlLoaderErrors, JointTypeNotRevoluteOrPrismatic) {
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: rotary\n"), "joints[0].type", 5, 11,
                        "expected revolute, prismatic or fixed, got \"rotary\""));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: Revolute\n"), "joints[0].type", 5, 11,
                        "got \"Revolute\""));
}

TEST(YamlLoaderErrors, FrameConventionNoneOrSeveral) {
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n    link: {}\n"), "joints[0]", 4,
                        5, "expected exactly one of dh, mdh or origin + axis, found none"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n"
                              "    mdh: {a: 0, alpha: 0, d: 0, theta: 0}\n"),
                        "joints[0].mdh", 7, 5,
                        "expected exactly one of dh, mdh or origin + axis, found dh and mdh"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    axis: [0, 0, 1]\n"
                              "    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n"),
                        "joints[0].axis", 6, 5, "found dh and origin + axis"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    mdh: {a: 0, alpha: 0, d: 0, theta: 0}\n"
                              "    origin: {}\n    axis: [0, 0, 1]\n"),
                        "joints[0].origin", 7, 5, "found mdh and origin + axis"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n    origin: {}\n"),
                        "joints[0].axis", 4, 5,
                        "missing required key \"axis\" (origin + axis go together)"));
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n    axis: [1, 0, 0]\n"),
                        "joints[0].origin", 4, 5,
                        "missing required key \"origin\" (origin + axis go together; write "
                        "origin: {} for the identity)"));
}

std::string JointWithAxis(const std::string& axis) {
  return Robot("  - name: j0\n    type: prismatic\n    origin: {}\n    axis: " + axis + "\n");
}

TEST(YamlLoaderErrors, AxisZeroOrNotExactlyUnit) {
  EXPECT_TRUE(FailsWith(JointWithAxis("[0, 0, 0]"), "joints[0].axis", 7, 11,
                        "expected a unit vector, got the zero vector [0, 0, 0]"));
  EXPECT_TRUE(FailsWith(JointWithAxis("[0, 0.0, -0]"), "joints[0].axis", 7, 11, "zero vector"));
  EXPECT_TRUE(FailsWith(JointWithAxis("[1, 1, 0]"), "joints[0].axis", 7, 11,
                        "expected a unit vector (x^2 + y^2 + z^2 == 1 exactly), got [1, 1, 0] "
                        "with x^2 + y^2 + z^2 = 2"));
  // Rounded components are not exactly unit: 0.7071^2 * 2 = 99998082/100000000.
  EXPECT_TRUE(FailsWith(JointWithAxis("[0.7071, 0.7071, 0]"), "joints[0].axis", 7, 11,
                        "with x^2 + y^2 + z^2 = 49999041/50000000"));
  EXPECT_TRUE(FailsWith(JointWithAxis("[0, 0, 2]"), "joints[0].axis", 7, 11, "= 4"));
  EXPECT_TRUE(FailsWith(JointWithAxis("[0, 1]"), "joints[0].axis", 7, 11,
                        "expected a list of 3 numbers [x, y, z], got a list of 2 items"));
  // Exactly unit axes with rational components are fine.
  EXPECT_NO_THROW(parse_robot_yaml(JointWithAxis("[0.6, 0, -0.8]") +
                                       "    link: {mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: "
                                       "1, zz: 1}}\n",
                                   kFileName));
}

TEST(YamlLoaderErrors, OriginVectorsOfWrongLength) {
  EXPECT_TRUE(FailsWith(Robot("  - name: j0\n    type: revolute\n"
                              "    origin: {xyz: [0, 0, 0, 1]}\n    axis: [0, 0, 1]\n"),
                        "joints[0].origin.xyz", 6, 19,
                        "expected a list of 3 numbers [x, y, z] (m), got a list of 4 items"));
  EXPECT_TRUE(
      FailsWith(Robot("  - name: j0\n    type: revolute\n"
                      "    origin: {rpy: [pi]}\n    axis: [0, 0, 1]\n"),
                "joints[0].origin.rpy", 6, 19,
                "expected a list of 3 numbers [roll, pitch, yaw] (rad), got a list of 1 item"));
}

// ---------------------------------------------------------------------------------------------
// Links.

std::string Link(const std::string& mass, const std::string& com, const std::string& inertia) {
  return JointWithLink("    link:\n      mass: " + mass + "\n      com: " + com +
                       "\n      inertia: " + inertia + "\n");
}

TEST(YamlLoaderErrors, MassNegative) {
  EXPECT_TRUE(FailsWith(Link("-3", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 1}"), "joints[0].link.mass", 8,
                        13, "expected a non-negative number (kg), got -3"));
  // A massless link is fine while it (or a link after it) has an inertia to move...
  EXPECT_NO_THROW(parse_robot_yaml(Link("0", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 1}"), kFileName));
  // ... even one no mass distribution has (lumped rotational inertia, the PUMA's link 1) ...
  EXPECT_NO_THROW(parse_robot_yaml(Link("0", "[0, 0, 0]", "{xx: 0, yy: 0, zz: 0.35}"), kFileName));
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: 0, yy: 0, zz: 0.35}"),
                        "joints[0].link.inertia", 10, 16, "triangle inequality"));
  // ... but a joint that moves nothing at all makes B(q) singular.
  EXPECT_TRUE(FailsWith(Link("0", "[0, 0, 0]", "{xx: 0, yy: 0, zz: 0}"), "joints[0]", 4, 5,
                        "joint \"j0\" moves no mass and no inertia"));
  EXPECT_TRUE(FailsWith(Link("-pi", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 1}"), "joints[0].link.mass", 8,
                        13, "got -pi"));
}

TEST(YamlLoaderErrors, ComOfWrongLength) {
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0]", "{xx: 1, yy: 1, zz: 1}"), "joints[0].link.com", 9, 12,
                        "expected a list of 3 numbers [x, y, z] (m), got a list of 2 items"));
}

TEST(YamlLoaderErrors, InertiaListShape) {
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "[[1, 0, 0], [0, 1, 0]]"), "joints[0].link.inertia",
                        10, 16, "expected a 3x3 nested list (3 rows), got a list of 2 items"));
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "[[1, 0, 0], [0, 1], [0, 0, 1]]"),
                        "joints[0].link.inertia[1]", 10, 28,
                        "expected a row of 3 numbers, got a list of 2 items"));
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "[1, 1, 1]"), "joints[0].link.inertia[0]", 10, 17,
                        "expected a row of 3 numbers, got \"1\""));
}

TEST(YamlLoaderErrors, InertiaNotSymmetric) {
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "[[1, 0.1, 0], [0.2, 1, 0], [0, 0, 1]]"),
                        "joints[0].link.inertia[1][0]", 10, 31,
                        "expected a symmetric tensor, got [1][0] = 0.2 but [0][1] = 0.1"));
  // Equal values written differently are symmetric.
  EXPECT_NO_THROW(
      parse_robot_yaml(Link("1", "[0, 0, 0]", "[[1, 0.5, 0], [1/2, 1, 0], [0, 0, 1]]"), kFileName));
}

TEST(YamlLoaderErrors, InertiaNotPositiveSemiDefinite) {
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: -0.1, yy: 1, zz: 1}"),
                        "joints[0].link.inertia", 10, 16,
                        "expected a positive semi-definite tensor, but its smallest principal "
                        "moment is -0.1 kg m^2 (10% of the largest principal moment, 1)"));
  // Every diagonal entry is positive, but a product of inertia is too large: only the 2x2
  // minor over {xx, yy} shows it.
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 1.5, xy: 2}"),
                        "joints[0].link.inertia", 10, 16,
                        "its smallest principal moment is -1 kg m^2"));
  // All 2x2 minors are >= 0 but the determinant is negative (eigenvalues -1, 2, 2).
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 1, xy: -1, xz: -1, yz: -1}"),
                        "joints[0].link.inertia", 10, 16,
                        "its smallest principal moment is -1 kg m^2 (50% of the largest principal "
                        "moment, 2)"));
  // A non-leading minor: the leading ones are 1 and 0, the one over {yy, zz} is negative.
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "[[1, 1, 0], [1, 1, 0.5], [0, 0.5, 0.1]]"),
                        "joints[0].link.inertia", 10, 16, "its smallest principal moment is -"));
}

TEST(YamlLoaderErrors, InertiaViolatesTriangleInequality) {
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 3}"), "joints[0].link.inertia",
                        10, 16,
                        "expected principal moments satisfying the triangle inequality I1 + I2 >= "
                        "I3 (no mass distribution has this inertia), but the principal moments are "
                        "1, 1, 3: I1 + I2 - I3 = -1 kg m^2 (33.3% of the largest principal moment, "
                        "3)"));
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: 0.1, yy: 0.5, zz: 0.3}"),
                        "joints[0].link.inertia", 10, 16,
                        "the principal moments are 0.1, 0.3, 0.5: I1 + I2 - I3 = -0.1 kg m^2"));
  // Not diagonal: the principal moments are 0, 2 and 4 (about axes (1,1,0), (1,-1,0), z).
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 4, xy: -1}"),
                        "joints[0].link.inertia", 10, 16,
                        "triangle inequality I1 + I2 >= I3 (no mass distribution has this "
                        "inertia), but the principal moments are 0, 2, 4: I1 + I2 - I3 = -2"));
  // The boundary (a thin rod: I1 + I2 = I3 exactly) and a point mass are realizable.
  EXPECT_NO_THROW(parse_robot_yaml(Link("1", "[0, 0, 0]", "{xx: 1, yy: 1, zz: 2}"), kFileName));
  EXPECT_NO_THROW(parse_robot_yaml(Link("1", "[0, 0, 0]", "{xx: 0, yy: 0, zz: 0}"), kFileName));
}

TEST(YamlLoaderErrors, InertiaWithNonRationalEntriesIsCheckedNumerically) {
  EXPECT_NO_THROW(
      parse_robot_yaml(Link("1", "[0, 0, 0]", "{xx: pi/10, yy: pi/10, zz: 0.3}"), kFileName));
  EXPECT_TRUE(FailsWith(Link("1", "[0, 0, 0]", "{xx: pi/10, yy: pi/10, zz: 0.7}"),
                        "joints[0].link.inertia", 10, 16, "I1 + I2 - I3 = -0.0717 kg m^2"));
}

// ---------------------------------------------------------------------------------------------
// Motors, friction, limits, tool.

TEST(YamlLoaderErrors, MotorValues) {
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 0, inertia: 1e-4}\n"),
                        "joints[0].motor.gear_ratio", 8, 25,
                        "expected a non-zero number (gear ratio k_r), got 0"));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 100, inertia: -1e-4}\n"),
                        "joints[0].motor.inertia", 8, 39,
                        "expected a non-negative number (kg m^2), got -1e-4"));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 100, inertia: 0, mass: -0.5}\n"),
                        "joints[0].motor.mass", 8, 48,
                        "expected a non-negative number (kg), got -0.5"));
  EXPECT_TRUE(
      FailsWith(JointWith("    motor: {gear_ratio: 100, inertia: 0, transverse_inertia: -1/3}\n"),
                "joints[0].motor.transverse_inertia", 8, 62,
                "expected a non-negative number (kg m^2), got -1/3"));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 1, inertia: 0, axis: [0, 0, 0]}\n"),
                        "joints[0].motor.axis", 8, 46,
                        "expected a unit vector, got the zero vector"));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 1, inertia: 0, axis: [0, 0.5, 0.5]}\n"),
                        "joints[0].motor.axis", 8, 46,
                        "expected a unit vector (x^2 + y^2 + z^2 == 1 exactly), got [0, 0.5, 0.5] "
                        "with x^2 + y^2 + z^2 = 1/2"));
  EXPECT_TRUE(FailsWith(JointWith("    motor: {gear_ratio: 1, inertia: 0, position: [0, 0]}\n"),
                        "joints[0].motor.position", 8, 50,
                        "expected a list of 3 numbers [x, y, z] (m), got a list of 2 items"));
}

TEST(YamlLoaderErrors, FrictionValues) {
  EXPECT_TRUE(FailsWith(JointWith("    friction: {viscous: -0.1}\n"), "joints[0].friction.viscous",
                        8, 25, "expected a non-negative number (N m s/rad), got -0.1"));
  EXPECT_TRUE(FailsWith(JointWith("    friction: {coulomb: -0.3}\n"), "joints[0].friction.coulomb",
                        8, 25, "expected a non-negative number (N m), got -0.3"));
  EXPECT_TRUE(FailsWith(JointWith("    friction: {coulomb: [-0.4, -0.4]}\n"),
                        "joints[0].friction.coulomb[0]", 8, 26,
                        "expected a non-negative number (friction for qd > 0), got -0.4"));
  EXPECT_TRUE(FailsWith(JointWith("    friction: {coulomb: [0.4, 0.4]}\n"),
                        "joints[0].friction.coulomb[1]", 8, 31,
                        "expected a non-positive number (friction for qd < 0), got 0.4"));
  EXPECT_TRUE(FailsWith(JointWith("    friction: {coulomb: [0.4]}\n"), "joints[0].friction.coulomb",
                        8, 25, "expected a number or a list [F_pos, F_neg], got a list of 1 item"));
}

TEST(YamlLoaderErrors, LimitValues) {
  EXPECT_TRUE(FailsWith(JointWith("    limits: {lower: 1, upper: -1}\n"), "joints[0].limits.upper",
                        8, 31, "expected lower < upper, got lower = 1, upper = -1"));
  EXPECT_TRUE(FailsWith(JointWith("    limits: {lower: pi/2, upper: 0.5*pi}\n"),
                        "joints[0].limits.upper", 8, 34,
                        "expected lower < upper, got lower = pi/2, upper = 0.5*pi"));
  EXPECT_TRUE(FailsWith(JointWith("    limits: {velocity: 0}\n"), "joints[0].limits.velocity", 8,
                        24, "expected a positive number (rad/s or m/s), got 0"));
  EXPECT_TRUE(FailsWith(JointWith("    limits: {effort: -10}\n"), "joints[0].limits.effort", 8, 22,
                        "expected a positive number (N m or N), got -10"));
  EXPECT_TRUE(FailsWith(JointWith("    limits: {lower: low}\n"), "joints[0].limits.lower", 8, 21,
                        "got \"low\""));
  // Only one bound, or bounds mixing pi and rationals, are fine.
  EXPECT_NO_THROW(parse_robot_yaml(JointWith("    limits: {upper: 1}\n"), kFileName));
  EXPECT_NO_THROW(
      parse_robot_yaml(JointWith("    limits: {lower: -3.14, upper: pi}\n"), kFileName));
}

TEST(YamlLoaderErrors, ToolValues) {
  EXPECT_TRUE(
      FailsWith(JointWith("") + "tool: {rpy: [0, 0]}\n", "tool.rpy", 8, 13,
                "expected a list of 3 numbers [roll, pitch, yaw] (rad), got a list of 2 items"));
  EXPECT_TRUE(FailsWith(JointWith("") + "tool: {xyz: [0, 0, zero]}\n", "tool.xyz[2]", 8, 20,
                        "got \"zero\""));
}

TEST(YamlLoaderErrors, ErrorsInLaterJointsUseTheirIndex) {
  EXPECT_TRUE(FailsWith(
      Robot(kGoodJoint + "  - name: j1\n    type: revolute\n"
                         "    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n"
                         "    link: {mass: -1, com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n"),
      "joints[1].link.mass", 11, 18, "expected a non-negative number (kg), got -1"));
}

// ---------------------------------------------------------------------------------------------
// Every file in tests/data/bad/ fails with the message its first line announces: when loaded,
// or, for a length symbol that takes one of dyngen's own names, when the symbolic layer (which
// defines those names, symbolic/symbol_names.hpp) receives the model.

TEST(YamlLoaderBadFiles, EachFailsWithItsExpectedMessage) {
  const fs::path bad = fs::path(DYNGEN_SOURCE_DIR) / "tests" / "data" / "bad";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(bad)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(entry.path());
    std::string first_line;
    std::getline(in, first_line);
    const std::string kMarker = "# expect: ";
    ASSERT_EQ(first_line.rfind(kMarker, 0), 0u) << "first line must be \"# expect: ...\"";
    const std::string expected = first_line.substr(kMarker.size());
    ASSERT_FALSE(expected.empty());
    try {
      const RobotModel robot = load_robot_yaml(entry.path().string());
      const symbolic::SymbolTable symbols(robot);
      ADD_FAILURE() << "was accepted";
    } catch (const InputError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find(expected), std::string::npos) << what;
      EXPECT_EQ(what.rfind(entry.path().string() + ":", 0), 0u) << what;
      EXPECT_GT(error.location().line, 0) << what;
      EXPECT_GT(error.location().column, 0) << what;
    }
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

}  // namespace
}  // namespace dyngen::model
