#include "dyngen/parameters.hpp"

#include "dyngen/kinematics.hpp"

namespace dyngen {

Eigen::Matrix3d steiner(const Eigen::Vector3d& r) {
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

BodyInertia carried_body(const Chain& chain, int i) {
  const ChainJoint& joint = chain.joints.at(static_cast<size_t>(i));
  BodyInertia body;
  body.mass = joint.mass;
  body.first_moment = joint.mass * joint.com;
  body.inertia_origin = joint.inertia + joint.mass * steiner(joint.com);
  // The rotors of the joints link i carries (joint i+1 for a serial chain), mounted on it.
  for (int child = i + 1; child < chain.dof(); ++child) {
    if (chain.parent(child) != i) continue;
    const RotorParameters& rotor = chain.joints[static_cast<size_t>(child)].rotor;
    body.mass += rotor.mass;
    body.first_moment += rotor.mass * rotor.position;
    body.inertia_origin += detail::rotor_inertia(rotor) + rotor.mass * steiner(rotor.position);
  }
  return body;
}

Eigen::VectorXd standard_parameters(const Chain& chain) {
  const int n = chain.dof();
  Eigen::VectorXd p(n * (kParametersPerLink + kParametersPerJoint) +
                    (chain.has_friction_offsets ? n : 0));
  for (int i = 0; i < n; ++i) {
    const BodyInertia b = carried_body(chain, i);
    const Eigen::Matrix3d& I = b.inertia_origin;
    p.segment<kParametersPerLink>(i * kParametersPerLink) << b.mass, b.first_moment, I(0, 0),
        I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2),
        chain.joints[static_cast<size_t>(i)].rotor.inertia;
  }
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joints[static_cast<size_t>(i)];
    // A smooth Coulomb friction's amplitude takes the place of Fcp, and Fcn is unused (zero).
    if (j.smooth_coulomb)
      p.segment<kParametersPerJoint>(n * kParametersPerLink + i * kParametersPerJoint) << j.viscous,
          j.smooth_coulomb->amplitude, 0.0;
    else
      p.segment<kParametersPerJoint>(n * kParametersPerLink + i * kParametersPerJoint) << j.viscous,
          j.coulomb_positive, j.coulomb_negative;
  }
  if (chain.has_friction_offsets)
    for (int i = 0; i < n; ++i)
      p[n * (kParametersPerLink + kParametersPerJoint) + i] =
          chain.joints[static_cast<size_t>(i)].friction_offset;
  return p;
}

}  // namespace dyngen
