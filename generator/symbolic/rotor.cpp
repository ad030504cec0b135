#include "symbolic/rotor.hpp"

#include "model/joint_geometry.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

ex Rotor::reflected_inertia() const { return (gear_ratio * gear_ratio * spin_inertia).expand(); }

model::ExVec3 Rotor::spin_momentum_per_rate() const {
  if (reflected_only) return {0, 0, 0};
  return scale((gear_ratio * spin_inertia).expand(), axis);
}

ex Rotor::joint_torque(const model::ExVec3& parent_angular_acceleration, const ex& qdd) const {
  if (reflected_only) return (reflected_inertia() * qdd).expand();
  return (gear_ratio * spin_inertia * (dot(axis, parent_angular_acceleration) + gear_ratio * qdd))
      .expand();
}

model::ExVec3 Rotor::moment_on_carrier(const model::ExVec3& parent_angular_velocity, const ex& qd,
                                       const ex& qdd) const {
  if (reflected_only) return {0, 0, 0};
  return add(
      scale((gear_ratio * spin_inertia * qdd).expand(), axis),
      scale((gear_ratio * spin_inertia * qd).expand(), cross(parent_angular_velocity, axis)));
}

std::optional<Rotor> rotor_of(const model::Joint& joint, const DynamicParameters& parameters,
                              int i) {
  if (!joint.motor) return std::nullopt;
  return Rotor{joint.motor->gear_ratio, parameters.rotor_inertia(i),
               model::motor_axis_in_parent(joint),
               joint.motor->model == model::RotorModel::kReflected};
}

}  // namespace dyngen::symbolic
