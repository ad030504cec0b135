#include "symbolic/dynamic_parameters.hpp"

#include "model/joint_geometry.hpp"
#include "symbolic/symbol_names.hpp"
#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;
using model::ExMat3;
using model::ExVec3;

namespace {

/// The body's inertia about the frame origin from its COM tensor (Steiner / parallel axes).
RigidBodyInertia body_about_origin(const ex& mass, const ExVec3& com, const ExMat3& inertia_com) {
  RigidBodyInertia b;
  b.mass = mass;
  b.first_moment = scale(mass, com);
  b.inertia = add(inertia_com, scale(mass, steiner(com)));
  return b;
}

/// Link `link` with the rotors it carries: those of the joints it carries (Siciliano et al.,
/// *Robotics*, Sec. 7.1.1: the rotor of joint k is mounted on k's parent link).
RigidBodyInertia link_with_carried_rotors(const model::RobotModel& robot, int link) {
  const model::Joint& joint = robot.joints[static_cast<size_t>(link)];
  RigidBodyInertia body = body_about_origin(joint.link.mass, joint.link.com, joint.link.inertia);
  for (int k = link + 1; k < robot.dof(); ++k) {
    const model::Joint& carried = robot.joints[static_cast<size_t>(k)];
    if (robot.parent(k) != link || !carried.motor) continue;
    // A reflected rotor is only k_r^2 I_m on b_kk: no body on the carrier.
    if (carried.motor->model == model::RotorModel::kReflected) continue;
    // The rotor is axisymmetric: I_t (1 - z z^T) + I_m z z^T about its centre.
    const ExVec3 z = model::motor_axis_in_parent(carried);
    ExMat3 tensor;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        tensor[i][j] = (carried.motor->transverse_inertia * ((i == j ? 1 : 0) - z[i] * z[j]) +
                        carried.motor->inertia * z[i] * z[j])
                           .expand();
    const RigidBodyInertia rotor =
        body_about_origin(carried.motor->mass, model::motor_position_in_parent(carried), tensor);
    body.mass = (body.mass + rotor.mass).expand();
    body.first_moment = add(body.first_moment, rotor.first_moment);
    body.inertia = add(body.inertia, rotor.inertia);
  }
  return body;
}

/// The 11 link entries of the standard vector, in order.
std::vector<ex> link_entries(const RigidBodyInertia& b, const ex& rotor) {
  const ExMat3& i = b.inertia;
  return {b.mass,  b.first_moment[0], b.first_moment[1], b.first_moment[2], i[0][0], i[0][1],
          i[0][2], i[1][1],           i[1][2],           i[2][2],           rotor};
}

constexpr const auto& kLinkNames = symbol_names::kLinkParameters;
constexpr const auto& kJointNames = symbol_names::kJointParameters;
static_assert(kLinkNames.size() == static_cast<size_t>(DynamicParameters::kPerLink) &&
              kJointNames.size() == static_cast<size_t>(DynamicParameters::kPerJoint));

}  // namespace

DynamicParameters DynamicParameters::from_model(const model::RobotModel& robot) {
  DynamicParameters p;
  const size_t n = robot.joints.size();
  for (size_t i = 0; i < n; ++i) {
    const model::Joint& joint = robot.joints[i];
    p.bodies_.push_back(link_with_carried_rotors(robot, static_cast<int>(i)));
    p.rotors_.push_back(joint.motor ? joint.motor->inertia : ex(0));
    const model::Friction& f = joint.friction;
    const ex offset = f.offset ? *f.offset : ex(0);
    p.has_offsets_ = p.has_offsets_ || f.offset.has_value();
    if (f.smooth)
      p.friction_.push_back({f.viscous, f.smooth->amplitude, 0, f.smooth, offset});
    else
      p.friction_.push_back(
          {f.viscous, f.coulomb_positive, f.coulomb_negative, std::nullopt, offset});
  }
  for (size_t i = 0; i < n; ++i) {
    const std::vector<ex> entries = link_entries(p.bodies_[i], p.rotors_[i]);
    for (int k = 0; k < kPerLink; ++k) {
      p.names_.push_back(kLinkNames[k] + std::to_string(i + 1));
      p.values_.push_back(entries[static_cast<size_t>(k)]);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const JointFriction& f = p.friction_[i];
    const ex entries[kPerJoint] = {f.viscous, f.coulomb_positive, f.coulomb_negative};
    for (int k = 0; k < kPerJoint; ++k) {
      const char* name = f.smooth && k == 1 ? symbol_names::kSmoothAmplitude : kJointNames[k];
      p.names_.push_back(name + std::to_string(i + 1));
      p.values_.push_back(entries[k]);
    }
  }
  if (p.has_offsets_)
    for (size_t i = 0; i < n; ++i) {
      p.names_.push_back(symbol_names::kFrictionOffset + std::to_string(i + 1));
      p.values_.push_back(p.friction_[i].offset);
    }
  return p;
}

DynamicParameters DynamicParameters::symbolic(const model::RobotModel& robot, bool with_lengths) {
  DynamicParameters p = from_model(robot);
  for (const std::string& name : p.names_) p.symbols_.emplace_back(name);
  const size_t n = robot.joints.size();
  auto sym = [&](size_t index) -> ex { return p.symbols_[index]; };
  for (size_t i = 0; i < n; ++i) {
    const size_t base = i * kPerLink;
    RigidBodyInertia& b = p.bodies_[i];
    b.mass = sym(base);
    b.first_moment = {sym(base + 1), sym(base + 2), sym(base + 3)};
    b.inertia = {ExVec3{sym(base + 4), sym(base + 5), sym(base + 6)},
                 ExVec3{sym(base + 5), sym(base + 7), sym(base + 8)},
                 ExVec3{sym(base + 6), sym(base + 8), sym(base + 9)}};
    // A joint without a motor has no rotor term at all; its Im entry is an unused parameter.
    p.rotors_[i] = robot.joints[i].motor ? sym(base + 10) : ex(0);
    const size_t f = n * kPerLink + i * kPerJoint;
    const bool smooth = p.friction_[i].smooth.has_value();
    const ex offset = p.has_offsets_
                          ? sym(static_cast<size_t>(p.friction_offset_index(static_cast<int>(i))))
                          : ex(0);
    p.friction_[i] = {sym(f), sym(f + 1), smooth ? ex(0) : sym(f + 2), p.friction_[i].smooth,
                      offset};
  }
  // The marked lengths follow the standard vector; the values of the standard parameters may
  // depend on them (a rotor placed at a joint origin), so they are evaluated with their values.
  GiNaC::exmap length_values;
  for (const model::LengthParameter& length : robot.lengths) {
    length_values[length.symbol] = length.value;
    if (!with_lengths) continue;
    p.symbols_.push_back(length.symbol);
    p.names_.push_back(length.symbol.get_name());
    p.values_.push_back(length.value);
  }
  for (ex& value : p.values_) value = value.subs(length_values);
  return p;
}

}  // namespace dyngen::symbolic
