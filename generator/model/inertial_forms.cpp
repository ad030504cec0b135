#include "model/inertial_forms.hpp"

#include "model/vector_algebra.hpp"

namespace dyngen::model {

using GiNaC::ex;

std::optional<std::string> frame_origin_problem(const InertialAboutFrameOrigin& body) {
  if (!body.mass.is_zero()) return std::nullopt;
  for (const ex& moment : body.first_moment)
    if (!moment.is_zero())
      return "expected a zero first moment for a massless body (m c = 0 when m = 0), got a "
             "non-zero one";
  return std::nullopt;
}

LinkInertial about_centre_of_mass(const InertialAboutFrameOrigin& body) {
  LinkInertial result;
  result.mass = body.mass;
  if (body.mass.is_zero()) {
    result.inertia = body.inertia;
    return result;
  }
  for (int i = 0; i < 3; ++i) result.com[i] = (body.first_moment[i] / body.mass).expand();
  // Parallel axes: I_O = I_C + m (c^T c E - c c^T).
  const ExMat3 shift = scale(body.mass, steiner(result.com));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) result.inertia[i][j] = (body.inertia[i][j] - shift[i][j]).expand();
  return result;
}

InertialAboutFrameOrigin from_standard_parameters(const std::array<ex, 10>& p) {
  InertialAboutFrameOrigin body;
  body.mass = p[0];
  body.first_moment = {p[1], p[2], p[3]};
  body.inertia = {ExVec3{p[4], p[5], p[6]}, ExVec3{p[5], p[7], p[8]}, ExVec3{p[6], p[8], p[9]}};
  return body;
}

}  // namespace dyngen::model
