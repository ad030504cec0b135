// Whether an inertia tensor belongs to a physical body, with a message that says why not. Shared
// by the YAML and URDF readers, which report it at the field the tensor came from.
#pragma once

#include <optional>
#include <string>

#include "model/robot_model.hpp"

namespace dyngen::model {

/// nullopt for a symmetric tensor about the centre of mass that is positive semi-definite and,
/// when `check_triangle_inequality`, has principal moments with I1 + I2 >= I3; otherwise the
/// complaint ("expected ..., but ..."). The triangle inequality is skipped for massless links:
/// a lumped rotational inertia on a link whose mass is not modelled (the PUMA's link 1 in
/// Armstrong, Khatib and Burdick) is common and harmless.
std::optional<std::string> inertia_problem(const ExMat3& inertia, bool check_triangle_inequality);

/// Exact sign for rationals; anything else (multiples of pi, minors mixing them) is evaluated.
int sign_of(const GiNaC::ex& value);

}  // namespace dyngen::model
