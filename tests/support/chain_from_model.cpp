#include "support/chain_from_model.hpp"

#include <utility>

#include "model/exact_number.hpp"
#include "model/joint_geometry.hpp"

namespace dyngen {

namespace {

Eigen::Vector3d to_vector(const model::ExVec3& v) {
  return {model::to_double(v[0]), model::to_double(v[1]), model::to_double(v[2])};
}

Eigen::Matrix3d to_matrix(const model::ExMat3& m) {
  Eigen::Matrix3d r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r(row, col) = model::to_double(m[row][col]);
  return r;
}

Eigen::Isometry3d to_isometry(const model::ExactTransform& t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = to_matrix(t.rotation);
  r.translation() = to_vector(t.translation);
  return r;
}

}  // namespace

static_assert(model::kBaseLink == kBaseLink, "a parent or frame link on the base maps as is");

Chain chain_from_model(const model::RobotModel& model) {
  Chain chain;
  chain.gravity = to_vector(model.gravity);  // world frame in both
  chain.base = to_isometry(model.base);
  chain.tool = model.tool ? to_isometry(*model.tool) : Eigen::Isometry3d::Identity();
  chain.joints.reserve(model.joints.size());
  for (int i = 0; i < model.dof(); ++i) {
    const model::Joint& joint = model.joints[static_cast<size_t>(i)];
    ChainJoint out;
    out.name = joint.name;
    // Resolved: kPreviousJoint becomes i - 1.
    out.parent = model.parent(i);
    out.kind =
        joint.type == model::JointType::kRevolute ? JointKind::kRevolute : JointKind::kPrismatic;
    const model::JointGeometry geometry = model::joint_geometry(joint);
    out.pre = to_isometry(geometry.pre);
    out.axis = to_vector(geometry.axis);
    out.post = to_isometry(geometry.post);

    out.mass = model::to_double(joint.link.mass);
    out.com = to_vector(joint.link.com);
    out.inertia = to_matrix(joint.link.inertia);

    if (joint.motor) {
      const model::Motor& motor = *joint.motor;
      out.rotor.gear_ratio = model::to_double(motor.gear_ratio);
      out.rotor.inertia = model::to_double(motor.inertia);
      out.rotor.mass = model::to_double(motor.mass);
      out.rotor.transverse_inertia = model::to_double(motor.transverse_inertia);
      out.rotor.position = to_vector(model::motor_position_in_parent(joint));
      out.rotor.axis = to_vector(model::motor_axis_in_parent(joint));
      out.rotor.reflected_only = motor.model == model::RotorModel::kReflected;
    }

    out.viscous = model::to_double(joint.friction.viscous);
    out.coulomb_positive = model::to_double(joint.friction.coulomb_positive);
    if (joint.friction.offset) {
      out.friction_offset = model::to_double(*joint.friction.offset);
      chain.has_friction_offsets = true;
    }
    if (const auto& smooth = joint.friction.smooth) {
      dyngen::SmoothCoulombFriction f;
      f.form = smooth->form == model::SmoothCoulomb::Form::kSigmoid
                   ? dyngen::SmoothCoulombFriction::Form::kSigmoid
                   : dyngen::SmoothCoulombFriction::Form::kTanh;
      f.amplitude = model::to_double(smooth->amplitude);
      f.slope = model::to_double(smooth->slope);
      f.shift = model::to_double(smooth->shift);
      out.smooth_coulomb = f;
    }
    out.coulomb_negative = model::to_double(joint.friction.coulomb_negative);
    chain.joints.push_back(std::move(out));
  }
  chain.frames.reserve(model.frames.size());
  for (const model::NamedFrame& frame : model.frames)
    chain.frames.push_back(Frame{frame.name, frame.link, to_isometry(frame.placement)});
  return chain;
}

}  // namespace dyngen
