#include "symbolic/spatial_algebra.hpp"

#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

ExVec3 SpatialAlgebra::vec(const ExVec3& v) const {
  return {simplify_(v[0]), simplify_(v[1]), simplify_(v[2])};
}

ExactTransform SpatialAlgebra::transform(const ExactTransform& a) const {
  ExactTransform t;
  for (int i = 0; i < 3; ++i) t.rotation[i] = vec(a.rotation[i]);
  t.translation = vec(a.translation);
  return t;
}

MotionVector SpatialAlgebra::motion_to_child(const ExactTransform& a, const MotionVector& m) const {
  const ExMat3 et = transpose(a.rotation);
  MotionVector r;
  r.angular = vec(model::multiply(et, m.angular));
  r.linear = vec(model::multiply(et, sub(m.linear, cross(a.translation, m.angular))));
  return r;
}

ForceVector SpatialAlgebra::force_to_parent(const ExactTransform& a, const ForceVector& f) const {
  ForceVector r;
  r.force = vec(model::multiply(a.rotation, f.force));
  r.moment =
      vec(symbolic::add(model::multiply(a.rotation, f.moment), cross(a.translation, r.force)));
  return r;
}

SpatialInertia SpatialAlgebra::moments_to_parent(const ExactTransform& a,
                                                 const SpatialInertia& body) const {
  // h' = E h + m p.
  SpatialInertia r;
  r.mass = body.mass;
  const ExVec3 c = vec(model::multiply(a.rotation, body.first_moment));
  r.first_moment = vec(symbolic::add(c, symbolic::scale(body.mass, a.translation)));
  return r;
}

SpatialInertia SpatialAlgebra::inertia_to_parent(const ExactTransform& a,
                                                 const SpatialInertia& body) const {
  // h' = E h + m p;  I' = E I E^T + m S(p)^T S(p) + 2 (p.c) 1 - p c^T - c p^T with c = E h.
  SpatialInertia r;
  r.mass = body.mass;
  const ExVec3 c = vec(model::multiply(a.rotation, body.first_moment));
  const ExVec3& p = a.translation;
  r.first_moment = vec(symbolic::add(c, symbolic::scale(body.mass, p)));
  ExMat3 ie;  // E I, then (E I) E^T
  for (int i = 0; i < 3; ++i) ie[i] = vec(model::multiply(transpose(body.inertia), a.rotation[i]));
  const ex pc = symbolic::dot(p, c);
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      const ex rotated = symbolic::dot(ie[i], a.rotation[j]);
      const ex shift = body.mass * ((i == j ? symbolic::dot(p, p) : ex(0)) - p[i] * p[j]) +
                       (i == j ? 2 * pc : ex(0)) - p[i] * c[j] - c[i] * p[j];
      r.inertia[i][j] = simplify_((rotated + shift).expand());
      r.inertia[j][i] = r.inertia[i][j];
    }
  return r;
}

MotionVector SpatialAlgebra::add(const MotionVector& a, const MotionVector& b) const {
  return {vec(symbolic::add(a.angular, b.angular)), vec(symbolic::add(a.linear, b.linear))};
}

ForceVector SpatialAlgebra::add(const ForceVector& a, const ForceVector& b) const {
  return {vec(symbolic::add(a.moment, b.moment)), vec(symbolic::add(a.force, b.force))};
}

SpatialInertia SpatialAlgebra::add(const SpatialInertia& a, const SpatialInertia& b) const {
  SpatialInertia r;
  r.mass = simplify_((a.mass + b.mass).expand());
  r.first_moment = vec(symbolic::add(a.first_moment, b.first_moment));
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      r.inertia[i][j] = simplify_((a.inertia[i][j] + b.inertia[i][j]).expand());
      r.inertia[j][i] = r.inertia[i][j];
    }
  return r;
}

MotionVector SpatialAlgebra::scale(const ex& k, const MotionVector& m) const {
  return {vec(symbolic::scale(k, m.angular)), vec(symbolic::scale(k, m.linear))};
}

MotionVector SpatialAlgebra::cross_motion(const MotionVector& v, const MotionVector& m) const {
  MotionVector r;
  r.angular = vec(cross(v.angular, m.angular));
  r.linear = vec(symbolic::add(cross(v.angular, m.linear), cross(v.linear, m.angular)));
  return r;
}

ForceVector SpatialAlgebra::cross_force(const MotionVector& v, const ForceVector& f) const {
  ForceVector r;
  r.moment = vec(symbolic::add(cross(v.angular, f.moment), cross(v.linear, f.force)));
  r.force = vec(cross(v.angular, f.force));
  return r;
}

ForceVector SpatialAlgebra::apply(const SpatialInertia& in, const MotionVector& m) const {
  ForceVector r;
  r.moment =
      vec(symbolic::add(model::multiply(in.inertia, m.angular), cross(in.first_moment, m.linear)));
  r.force =
      vec(symbolic::add(symbolic::scale(in.mass, m.linear), cross(m.angular, in.first_moment)));
  return r;
}

ex SpatialAlgebra::dot(const MotionVector& m, const ForceVector& f) const {
  return simplify_(
      (symbolic::dot(m.angular, f.moment) + symbolic::dot(m.linear, f.force)).expand());
}

}  // namespace dyngen::symbolic
