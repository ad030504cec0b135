// The composite-rigid-body pass and what is built on it, written once for every formulation:
// the closed forms (dynamics.cpp, simplified to the trigonometric normal form) and the emitted
// programs (recursive_dynamics.cpp, every intermediate named) run the same code with a different
// SpatialAlgebra. Siciliano et al., *Robotics*, Sec. 7.1 (B from the kinetic energy, g from the
// potential energy), in the composite-body form of Featherstone's CRBA.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/rotor.hpp"
#include "symbolic/spatial_algebra.hpp"

namespace dyngen::symbolic {

/// The tree as the recursions read it, joint i in link frame i. A serial chain has
/// parent[i] = i - 1; every recursion below walks parents, so chains are the special case.
struct ChainGeometry {
  std::vector<int> parent;                  ///< joint carrying joint i, or model::kBaseLink
  std::vector<ExactTransform> transform;    ///< A_i: frame i in frame i-1
  std::vector<MotionVector> axis;           ///< S_i in frame i
  std::vector<std::optional<Rotor>> rotor;  ///< of joint i
};

/// The chain of `robot`; with `algebra`, every transform entry passes through it (named once in
/// a program, so that every product reuses it).
ChainGeometry chain_geometry(const model::RobotModel& robot, const SymbolTable& symbols,
                             const DynamicParameters& parameters,
                             const SpatialAlgebra* algebra = nullptr);

/// Which parts of the composites a pass needs.
enum class CompositeParts {
  kAll,                 ///< mass, first moment and inertia tensor
  kMassAndFirstMoment,  ///< what gravity needs (the tensors are what grows with the joints)
};

/// composite[i]: link i and every link it carries (its subtree) with the rotors they carry, in
/// frame i, from the tips down: I^c_i = I_i + sum over the children c of X*_c I^c_c. `keep_going(k,
/// composite[k])` may stop the pass (a size budget): the result is then empty.
std::vector<SpatialInertia> composite_bodies(
    const SpatialAlgebra& algebra, const ChainGeometry& chain, const DynamicParameters& parameters,
    CompositeParts parts = CompositeParts::kAll,
    const std::function<bool(std::size_t k, const SpatialInertia& composite)>& keep_going = {});

/// Gravity in the base frame: the world's gravity turned by the base placement's rotation.
ExVec3 gravity_in_base(const model::RobotModel& robot);

/// Where a term of b_ji comes from.
enum class InertiaTerm {
  kLinks,             ///< S_j . X*... I^c_i S_i: composite i moving with joint i alone
  kReflectedInertia,  ///< k_r^2 I_m of rotor i, on b_ii
  kSpinCoupling,      ///< S_j . X*... k_r I_m z_m of rotor i, j < i
};

/// The terms of B: add(j, i, term, kind) for j an ancestor of i (or i), the links' first (i
/// ascending, j walking down to the base), then the rotors'. The other entries are structurally
/// zero (joints on different branches) and never added. Stops and returns false when `add`
/// returns false.
bool joint_space_inertia_terms(
    const SpatialAlgebra& algebra, const ChainGeometry& chain,
    const std::vector<SpatialInertia>& composite,
    const std::function<bool(std::size_t j, std::size_t i, const GiNaC::ex& term,
                             InertiaTerm kind)>& add);

/// -S_i . (h^c_i x g^i; m^c_i g^i) per joint, g^i = E_i^T g^{parent} (g^0 = `gravity`): the gravity
/// torques before the caller's last simplification (Sec. 7.1.3).
std::vector<GiNaC::ex> composite_gravity_torques(const SpatialAlgebra& algebra,
                                                 const ChainGeometry& chain,
                                                 const std::vector<SpatialInertia>& composite,
                                                 const ExVec3& gravity);

}  // namespace dyngen::symbolic
