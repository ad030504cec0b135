// libFuzzer target: overlay text -> apply_overlay_yaml() on a copy of a fixed, valid robot ->
// assemble_robot(). The robot is parsed once; its moving joints carry the names the overlays in
// the repository use (UR5's shoulder_pan_joint and elbow_joint, the PUMA's joint1 and joint2),
// so that the seeds reach the motor, friction and limits readers. Run with scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_target.hpp"
#include "model/yaml_loader.hpp"

namespace {

constexpr const char* kRobot = R"(name: overlay_base
gravity: [0, 0, -9.81]
joints:
  - name: shoulder_pan_joint
    type: revolute
    dh: {a: 0, alpha: pi/2, d: 0.089159, theta: 0}
    link: {mass: 3.7, com: [0, -0.02, 0], inertia: {xx: 0.01, yy: 0.01, zz: 0.0067}}
  - name: elbow_joint
    type: revolute
    origin: {xyz: [0.425, 0, 0], rpy: [0, 0, pi/2]}
    axis: [0, 0, 1]
    link: {mass: 2.3, com: [0.2, 0, 0], inertia: {xx: 0.002, yy: 0.03, zz: 0.03}}
    motor: {gear_ratio: 100, inertia: 0.0001}
  - name: flange
    type: fixed
    origin: {xyz: [0, 0, 0.05], rpy: [0, 0, 0]}
    link: {mass: 0.2, com: [0, 0, 0.01], inertia: {xx: 0.0001, yy: 0.0001, zz: 0.0001}}
  - name: joint1
    type: prismatic
    mdh: {a: 0.1, alpha: -pi/2, d: 0, theta: 0}
    link: {mass: 1, com: [0, 0, -0.1], inertia: {xx: 0.004, yy: 0.004, zz: 0.001}}
    limits: {lower: 0, upper: 0.3, velocity: 0.5, effort: 200}
  - name: joint2
    type: revolute
    dh: {a: 0, alpha: 0, d: 0.1, theta: 0}
    link: {mass: 0.5, com: [0, 0, 0.02], inertia: {xx: 0.0005, yy: 0.0005, zz: 0.0002}}
    friction: {viscous: 0.1, coulomb: 0.2}
tool: {xyz: [0, 0, 0.05], rpy: [0, 0, 0]}
)";

/// Parsed once; an InputError here is a bug of the harness and escapes (outside run_reader).
const dyngen::model::RobotDescription& base_robot() {
  static const dyngen::model::RobotDescription robot =
      dyngen::model::parse_robot_description_yaml(kRobot, "overlay_base.yaml");
  return robot;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const dyngen::model::RobotDescription& base = base_robot();
  return dyngen::fuzz::run_reader(data, size, [&](const std::string& text) {
    dyngen::model::RobotDescription robot = base;
    dyngen::model::apply_overlay_yaml(text, "fuzz_overlay.yaml", robot);
    dyngen::fuzz::check_model(dyngen::model::assemble_robot(robot));
  });
}
