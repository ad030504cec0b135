// Angles as vendors write them. Exact arithmetic needs pi/2 to be pi/2: only then has a rotation
// the exact zeros the derivation relies on. URDF writers print pi/2 as 1.5707963267948966 or
// 1.57079632679 (printing noise), and some round it to 1.5708 or pi to 3.1416 (3.7e-6 and 7.3e-6
// away). Kept as written, 1.5708 gives rotations whose entries are the rationals of cos(1.5708),
// and generation of a 7-joint arm takes minutes instead of seconds, with larger code.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace dyngen::model {

/// Below this distance from a multiple of pi/12 an angle is that multiple, silently.
constexpr double kPrintingNoiseTolerance = 1e-9;
/// The default --snap-tolerance (rad): rounded angles within it of a multiple of pi/12 are
/// snapped to it with a warning. 1e-4 rad covers the four-decimal roundings vendors publish
/// (1.5708, 3.1416, 0.5236) and nothing a designer would write on purpose.
constexpr double kDefaultSnapTolerance = 1e-4;

struct SnappedAngle {
  GiNaC::ex value;                     ///< the angle to use
  std::optional<std::string> warning;  ///< why the user should look at it, if they should
};

/// `angle` as read from `text`: a multiple of pi/12 within max(tolerance, printing noise) is
/// replaced by that multiple (with a warning when it is farther than printing noise); an angle
/// that stays a non-zero number other than a rational multiple of pi is kept exactly, with a
/// warning that its cosine and sine have no exact form and make generation slow.
SnappedAngle snap_angle(const GiNaC::ex& angle, const std::string& text, double tolerance);

}  // namespace dyngen::model
