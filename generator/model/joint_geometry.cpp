#include "model/joint_geometry.hpp"

#include <cmath>
#include <utility>

#include "model/exact_number.hpp"

namespace dyngen::model {

using GiNaC::ex;

namespace {

/// cos and sin of a constant angle, exact where GiNaC knows them (multiples of pi/6 and pi/4,
/// with exact zeros the derivation relies on); for any other angle (0.3 rad, pi/7) the
/// correctly rounded double values as exact rationals. Keeping cos(3/10) as a transcendental
/// constant instead would make every later exact computation (the base parameters' rational
/// samples above all) orders of magnitude slower, for no accuracy the generated double code
/// can show. The YAML and URDF readers share this rule, so the two describe identical models.
std::pair<ex, ex> cos_sin(const ex& angle) {
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  const bool known = !c.has(GiNaC::cos(GiNaC::wild())) && !c.has(GiNaC::sin(GiNaC::wild())) &&
                     !s.has(GiNaC::cos(GiNaC::wild())) && !s.has(GiNaC::sin(GiNaC::wild()));
  if (known || !GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(angle))) return {c, s};
  const double value = to_double(angle);
  return {exact_from_double(std::cos(value)), exact_from_double(std::sin(value))};
}

}  // namespace

ExMat3 rotation_x(const ex& angle) {
  const auto [c, s] = cos_sin(angle);
  return {ExVec3{1, 0, 0}, ExVec3{0, c, -s}, ExVec3{0, s, c}};
}

ExMat3 rotation_y(const ex& angle) {
  const auto [c, s] = cos_sin(angle);
  return {ExVec3{c, 0, s}, ExVec3{0, 1, 0}, ExVec3{-s, 0, c}};
}

ExMat3 rotation_z(const ex& angle) {
  const auto [c, s] = cos_sin(angle);
  return {ExVec3{c, -s, 0}, ExVec3{s, c, 0}, ExVec3{0, 0, 1}};
}

ExMat3 rotation_rpy(const ExVec3& rpy) {
  return multiply(rotation_z(rpy[2]), multiply(rotation_y(rpy[1]), rotation_x(rpy[0])));
}

ExMat3 multiply(const ExMat3& a, const ExMat3& b) {
  ExMat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = (a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j]).expand();
  return r;
}

ExVec3 multiply(const ExMat3& a, const ExVec3& v) {
  ExVec3 r;
  for (int i = 0; i < 3; ++i) r[i] = (a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2]).expand();
  return r;
}

ExactTransform compose(const ExactTransform& a, const ExactTransform& b) {
  ExactTransform r;
  r.rotation = multiply(a.rotation, b.rotation);
  const ExVec3 t = multiply(a.rotation, b.translation);
  for (int i = 0; i < 3; ++i) r.translation[i] = (t[i] + a.translation[i]).expand();
  return r;
}

ExactTransform from_origin(const OriginXyzRpy& origin) {
  ExactTransform t;
  t.rotation = rotation_rpy(origin.rpy);
  t.translation = origin.xyz;
  return t;
}

namespace {

ExactTransform translation(const ex& x, const ex& y, const ex& z) {
  ExactTransform t;
  t.translation = {x, y, z};
  return t;
}

ExactTransform rotation(const ExMat3& r) {
  ExactTransform t;
  t.rotation = r;
  return t;
}

}  // namespace

JointGeometry joint_geometry(const Joint& joint) {
  JointGeometry g;
  const DhParameters& dh = joint.dh;
  switch (joint.convention) {
    case FrameConvention::kStandardDH:
      g.post = compose(compose(rotation(rotation_z(dh.theta)), translation(0, 0, dh.d)),
                       compose(translation(dh.a, 0, 0), rotation(rotation_x(dh.alpha))));
      break;
    case FrameConvention::kModifiedDH:
      g.pre = compose(rotation(rotation_x(dh.alpha)), translation(dh.a, 0, 0));
      g.post = compose(rotation(rotation_z(dh.theta)), translation(0, 0, dh.d));
      break;
    case FrameConvention::kGeneral:
      g.pre = from_origin(joint.origin);
      g.axis = joint.axis;
      break;
  }
  // Fixed joints before this one (merged by assemble_robot) come first, in every convention.
  g.pre = compose(joint.placement, g.pre);
  return g;
}

ExVec3 motor_axis_in_parent(const Joint& joint) {
  if (joint.motor && joint.motor->axis) return *joint.motor->axis;
  const JointGeometry g = joint_geometry(joint);
  return multiply(g.pre.rotation, g.axis);
}

ExVec3 motor_position_in_parent(const Joint& joint) {
  if (joint.motor && joint.motor->position) return *joint.motor->position;
  return joint_geometry(joint).pre.translation;
}

}  // namespace dyngen::model
