// The smooth Coulomb friction of a joint (model::SmoothCoulomb) as C++: its shape sigma(v), the
// torque being amplitude sigma(v), and the shape's rate dsigma/dv (for the derivatives of the
// dynamics). exp and tanh are called unqualified, like sin and cos, so that autodiff types work;
// the sigmoid's constant term 1 / (1 + exp(-slope shift)) is evaluated here, in double.
#pragma once

#include <string>

#include "model/robot_model.hpp"

namespace dyngen::emit {

/// The `using std::...;` lines a body that calls smooth_coulomb_* needs.
std::string smooth_coulomb_usings(const model::SmoothCoulomb& model);

/// sigma(v) as one C++ expression of T (v: a C++ expression, e.g. "qd[2]").
std::string smooth_coulomb_shape(const model::SmoothCoulomb& model, const std::string& v);

/// Statements declaring `shape` = sigma(v) and `rate` = dsigma/dv (each only where its name is not
/// empty), sharing the one exp or tanh.
std::string smooth_coulomb_locals(const model::SmoothCoulomb& model, const std::string& v,
                                  const std::string& shape, const std::string& rate);

}  // namespace dyngen::emit
