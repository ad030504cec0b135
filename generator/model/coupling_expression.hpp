// The text of a joint coupling in robot.yaml: an affine combination of joint coordinates with
// exact coefficients, e.g. "theta1pp - theta1p" (the parallelogram arm's closure, Siciliano et
// al., *Robotics*, Sec. 7.3.3), "pi - theta2p", "0.5*finger + 0.01". A deliberately small
// grammar (no parentheses, no products of joints): a coupling is affine, and a reader of hostile
// input must neither recurse nor accept what it cannot represent.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace dyngen::model {

struct AffineCombination {
  /// (joint name, exact coefficient), in the order first written; a name written twice is summed.
  std::vector<std::pair<std::string, GiNaC::ex>> terms;
  GiNaC::ex offset = 0;  ///< the sum of the constant terms, exact
};

/// Parses `text`: terms joined by + and -, each an exact number (model/exact_number.hpp: "0.3",
/// "pi/2", "3*pi/4"), a joint name, or "<number>*<joint name>". `is_joint` tells joint names
/// from other words. Returns the combination, or sets `problem` to what is wrong (for a located
/// error) and returns an empty one.
AffineCombination parse_affine_combination(const std::string& text,
                                           const std::function<bool(const std::string&)>& is_joint,
                                           std::string& problem);

}  // namespace dyngen::model
