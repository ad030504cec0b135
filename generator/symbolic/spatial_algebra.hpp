// Spatial (6D) vector algebra over exact expressions, in the style of Featherstone's
// "Rigid Body Dynamics Algorithms": motion vectors (omega; v_O), force vectors (n_O; f) and
// rigid-body inertias (m, first moment h = m c, inertia about the origin), all expressed in one
// link frame. Every operation passes each result component through a Simplifier, which is either
// "reduce to the trig normal form" (closed forms) or "name as an intermediate" (emitted code).
#pragma once

#include <functional>

#include "model/joint_geometry.hpp"

namespace dyngen::symbolic {

using model::ExactTransform;
using model::ExMat3;
using model::ExVec3;

using Simplifier = std::function<GiNaC::ex(const GiNaC::ex&)>;

struct MotionVector {
  ExVec3 angular{0, 0, 0};
  ExVec3 linear{0, 0, 0};  ///< velocity (or spatial acceleration) of the frame origin
};

struct ForceVector {
  ExVec3 moment{0, 0, 0};  ///< about the frame origin
  ExVec3 force{0, 0, 0};
};

struct SpatialInertia {
  GiNaC::ex mass = 0;
  ExVec3 first_moment{0, 0, 0};
  ExMat3 inertia{};  ///< about the frame origin (symmetric)
};

class SpatialAlgebra {
 public:
  explicit SpatialAlgebra(Simplifier simplify) : simplify_(std::move(simplify)) {}

  ExVec3 vec(const ExVec3& v) const;
  /// The transform with every entry simplified (named once, reused by every product).
  ExactTransform transform(const ExactTransform& a) const;

  /// A places frame i in frame i-1: m given in frame i-1, returned in frame i.
  MotionVector motion_to_child(const ExactTransform& a, const MotionVector& m) const;
  /// f given in frame i, returned in frame i-1.
  ForceVector force_to_parent(const ExactTransform& a, const ForceVector& f) const;
  /// Body inertia given in frame i, returned in frame i-1.
  SpatialInertia inertia_to_parent(const ExactTransform& a, const SpatialInertia& body) const;
  /// The same for the mass and first moment only (the tensor is left zero).
  SpatialInertia moments_to_parent(const ExactTransform& a, const SpatialInertia& body) const;

  MotionVector add(const MotionVector& a, const MotionVector& b) const;
  ForceVector add(const ForceVector& a, const ForceVector& b) const;
  SpatialInertia add(const SpatialInertia& a, const SpatialInertia& b) const;
  MotionVector scale(const GiNaC::ex& k, const MotionVector& m) const;

  /// v x m (motion cross product) and v x* f (force cross product).
  MotionVector cross_motion(const MotionVector& v, const MotionVector& m) const;
  ForceVector cross_force(const MotionVector& v, const ForceVector& f) const;
  /// I m: the momentum of the body moving with twist m.
  ForceVector apply(const SpatialInertia& inertia, const MotionVector& m) const;
  /// m . f (power).
  GiNaC::ex dot(const MotionVector& m, const ForceVector& f) const;

 private:
  Simplifier simplify_;
};

}  // namespace dyngen::symbolic
