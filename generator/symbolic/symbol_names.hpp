// The names of the symbolic layer's own symbols, defined once: the joint symbols (q1, qd1, qdd1,
// s1, c1, up1, down1: joint_symbols.cpp), the standard dynamic parameters (m1, mx1, ..., Im1,
// Fv1, Fcp1, Fcn1: dynamic_parameters.cpp), the temporaries of programs and of shared products
// (t0, u0) and the generated code's own identifiers (params, T). A symbol that the robot file
// names (a marked length, docs/robot-format.md) must not take one of them.
#pragma once

#include <array>
#include <string>

#include "model/robot_model.hpp"

namespace dyngen::symbolic::symbol_names {

// Each is followed by the joint's (1-based) or the temporary's (0-based) index.
inline constexpr const char* kPosition = "q";
inline constexpr const char* kVelocity = "qd";
inline constexpr const char* kAcceleration = "qdd";
inline constexpr const char* kSine = "s";
inline constexpr const char* kCosine = "c";
inline constexpr const char* kMovingPositive = "up";
inline constexpr const char* kMovingNegative = "down";
inline constexpr const char* kSmoothCoulomb = "sf";
inline constexpr const char* kSmoothCoulombRate = "sfd";
/// Per joint with a smooth Coulomb friction, the name of its amplitude in place of Fcp.
inline constexpr const char* kSmoothAmplitude = "Fs";
/// Per joint, the friction offset (when the file gives one to some joint).
inline constexpr const char* kFrictionOffset = "Fo";
inline constexpr const char* kTemporary = "t";
inline constexpr const char* kSharedProduct = "u";
/// Per link i: [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz, Im] (dynamic_parameters.hpp).
inline constexpr std::array<const char*, 11> kLinkParameters = {
    "m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz", "Im"};
/// Per joint i: [Fv, Fcp, Fcn].
inline constexpr std::array<const char*, 3> kJointParameters = {"Fv", "Fcp", "Fcn"};

/// Whether `name` is one of the names above (a prefix and a decimal index), "params" or "T".
bool is_reserved(const std::string& name);

/// Throws model::InputError at the `symbol:` of the first marked length of `robot` whose name is
/// reserved.
void check_length_symbols(const model::RobotModel& robot);

}  // namespace dyngen::symbolic::symbol_names
