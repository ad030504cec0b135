#include "symbolic/composite_bodies.hpp"

#include "symbolic/kinematics.hpp"
#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

ChainGeometry chain_geometry(const model::RobotModel& robot, const SymbolTable& symbols,
                             const DynamicParameters& parameters, const SpatialAlgebra* algebra) {
  ChainGeometry chain;
  for (int i = 0; i < robot.dof(); ++i) {
    const model::Joint& joint = robot.joints[static_cast<size_t>(i)];
    chain.parent.push_back(robot.parent(i));
    const ExactTransform a = link_transform(joint, symbols.joint(i));
    chain.transform.push_back(algebra ? algebra->transform(a) : a);
    const MotionAxis axis = motion_axis_in_link(joint);
    chain.axis.push_back({axis.angular, axis.linear});
    chain.rotor.push_back(rotor_of(joint, parameters, i));
  }
  return chain;
}

ExVec3 gravity_in_base(const model::RobotModel& robot) {
  ExVec3 g = model::multiply(transpose(robot.base.rotation), robot.gravity);
  for (ex& component : g) component = component.expand();
  return g;
}

std::vector<SpatialInertia> composite_bodies(
    const SpatialAlgebra& algebra, const ChainGeometry& chain, const DynamicParameters& parameters,
    CompositeParts parts,
    const std::function<bool(std::size_t k, const SpatialInertia& composite)>& keep_going) {
  const size_t n = chain.transform.size();
  std::vector<SpatialInertia> composite(n);
  for (size_t k = n; k-- > 0;) {
    composite[k] = parameters.carried_body(static_cast<int>(k));
    for (size_t c = k + 1; c < n; ++c) {
      if (chain.parent[c] != static_cast<int>(k)) continue;
      const ExactTransform& a = chain.transform[c];
      composite[k] = algebra.add(composite[k], parts == CompositeParts::kAll
                                                   ? algebra.inertia_to_parent(a, composite[c])
                                                   : algebra.moments_to_parent(a, composite[c]));
    }
    if (keep_going && !keep_going(k, composite[k])) return {};
  }
  return composite;
}

bool joint_space_inertia_terms(const SpatialAlgebra& algebra, const ChainGeometry& chain,
                               const std::vector<SpatialInertia>& composite,
                               const std::function<bool(std::size_t j, std::size_t i,
                                                        const ex& term, InertiaTerm kind)>& add) {
  const size_t n = chain.transform.size();
  // F = I^c_i S_i is the momentum of composite i moving with joint i alone; its power on S_j
  // (after carrying it down to frame j) is b_ji.
  for (size_t i = 0; i < n; ++i) {
    ForceVector f = algebra.apply(composite[i], chain.axis[i]);
    for (int j = static_cast<int>(i); j >= 0; j = chain.parent[static_cast<size_t>(j)]) {
      const size_t at = static_cast<size_t>(j);
      if (!add(at, i, algebra.dot(chain.axis[at], f), InertiaTerm::kLinks)) return false;
      if (chain.parent[at] >= 0) f = algebra.force_to_parent(chain.transform[at], f);
    }
  }
  // The rotors' spin (rotor.hpp): reflected inertia on b_ii, and the momentum k_r I_m z_m per
  // unit qd_i, on the parent link, carried down to each joint below.
  for (size_t i = 0; i < n; ++i) {
    const std::optional<Rotor>& rotor = chain.rotor[i];
    if (!rotor) continue;
    if (!add(i, i, rotor->reflected_inertia(), InertiaTerm::kReflectedInertia)) return false;
    ForceVector spin;
    spin.moment = rotor->spin_momentum_per_rate();
    for (int j = chain.parent[i]; j >= 0; j = chain.parent[static_cast<size_t>(j)]) {
      const size_t at = static_cast<size_t>(j);
      if (!add(at, i, algebra.dot(chain.axis[at], spin), InertiaTerm::kSpinCoupling)) return false;
      if (chain.parent[at] >= 0) spin = algebra.force_to_parent(chain.transform[at], spin);
    }
  }
  return true;
}

std::vector<ex> composite_gravity_torques(const SpatialAlgebra& algebra, const ChainGeometry& chain,
                                          const std::vector<SpatialInertia>& composite,
                                          const ExVec3& gravity) {
  std::vector<ex> g;
  std::vector<ExVec3> gravity_in(composite.size());
  for (size_t i = 0; i < composite.size(); ++i) {
    const int parent = chain.parent[i];
    const ExVec3& above = parent < 0 ? gravity : gravity_in[static_cast<size_t>(parent)];
    gravity_in[i] = algebra.vec(model::multiply(transpose(chain.transform[i].rotation), above));
    const ExVec3& gravity_in_link = gravity_in[i];
    ForceVector w;
    w.force = scale(composite[i].mass, gravity_in_link);
    w.moment = cross(composite[i].first_moment, gravity_in_link);
    g.push_back(-algebra.dot(chain.axis[i], w));
  }
  return g;
}

}  // namespace dyngen::symbolic
