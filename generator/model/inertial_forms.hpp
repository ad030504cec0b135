// The forms in which published mass properties come, converted exactly to the model's own
// (model::LinkInertial: mass, centre of mass, tensor about the centre of mass, link-frame axes).
// Identified models and CAD exports give the tensor about the link-frame origin, and
// identification works with the standard parameter vector of a link (Siciliano et al.,
// *Robotics*, Sec. 7.2.1): pi = [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz], the
// first moments and the tensor about the link-frame origin. Both carry a body into the model's
// form by the parallel-axis theorem, I_C = I_O - m (c^T c E - c c^T), with no loss: the model's
// parameter vector (the regressor's) gives back the published one exactly.
#pragma once

#include <optional>
#include <string>

#include "model/robot_model.hpp"

namespace dyngen::model {

/// Mass properties about the link-frame origin with link-frame axes.
struct InertialAboutFrameOrigin {
  GiNaC::ex mass = 0;
  ExVec3 first_moment{0, 0, 0};  ///< m c (kg m)
  ExMat3 inertia{};              ///< about the origin, tensor elements (I_xy = -∫ x y dm)
};

/// Why `body` has no centre-of-mass form, or nullopt: a massless body with a first moment
/// (no mass distribution has one; the model keeps a body as mass, centre and tensor).
std::optional<std::string> frame_origin_problem(const InertialAboutFrameOrigin& body);

/// `body` as mass, centre of mass and the tensor about it (link-frame axes); for a massless body
/// the tensor is unchanged (it has no centre). Requires !frame_origin_problem(body).
LinkInertial about_centre_of_mass(const InertialAboutFrameOrigin& body);

/// The standard parameter vector's entries in order (m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz)
/// as a body about the frame origin.
InertialAboutFrameOrigin from_standard_parameters(const std::array<GiNaC::ex, 10>& parameters);

}  // namespace dyngen::model
