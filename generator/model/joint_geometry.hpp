// One uniform shape for the three frame conventions, so that everything downstream (symbolic
// derivation, the numeric checker, the tests) handles a single case:
//
//   A_i(q_i) = Pre_i * Motion(axis_i, q_i) * Post_i
//
// where Pre_i and Post_i are fixed rigid transforms and Motion is a rotation about (revolute) or a
// translation along (prismatic) the unit axis, given in the joint frame (the frame after Pre_i).
//   standard DH:  Pre = I,                Motion about z, Post = Rz(theta) Tz(d) Tx(a) Rx(alpha)
//   modified DH:  Pre = Rx(alpha) Tx(a),  Motion about z, Post = Rz(theta) Tz(d)
//   general:      Pre = Trans(xyz) RPY,   Motion about axis, Post = I
// and every Pre is preceded by the joint's placement (the fixed joints merged before it).
// (Rz(theta) and Tz(d) commute with a motion about z, which is why the DH offsets go into Post.)
#pragma once

#include "model/robot_model.hpp"

namespace dyngen::model {

struct JointGeometry {
  ExactTransform pre;
  ExVec3 axis{0, 0, 1};
  ExactTransform post;
};

JointGeometry joint_geometry(const Joint& joint);

/// Rx(angle), Ry, Rz and R = Rz(yaw) Ry(pitch) Rx(roll), exact (GiNaC evaluates cos(pi/2) to 0).
ExMat3 rotation_x(const GiNaC::ex& angle);
ExMat3 rotation_y(const GiNaC::ex& angle);
ExMat3 rotation_z(const GiNaC::ex& angle);
ExMat3 rotation_rpy(const ExVec3& rpy);

ExMat3 multiply(const ExMat3& a, const ExMat3& b);
ExVec3 multiply(const ExMat3& a, const ExVec3& v);
ExactTransform compose(const ExactTransform& a, const ExactTransform& b);
ExactTransform from_origin(const OriginXyzRpy& origin);

/// The rotor spin axis and centre of a joint's motor, in the parent link frame (defaults applied).
ExVec3 motor_axis_in_parent(const Joint& joint);
ExVec3 motor_position_in_parent(const Joint& joint);

}  // namespace dyngen::model
