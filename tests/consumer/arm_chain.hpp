// robot/arm.yaml as a runtime Chain, built by hand from the same numbers: the independent
// description that the generated models are checked against.
#pragma once

#include <cmath>
#include <dyngen/chain.hpp>

namespace consumer {

/// Standard DH (Siciliano et al., Sec. 2.8): A_i = Rz(q_i) Tx(a_i) Rx(alpha_i), d = theta = 0 here.
inline dyngen::ChainJoint dh_joint(const char* name, double a, double alpha) {
  dyngen::ChainJoint joint;
  joint.name = name;
  joint.axis = Eigen::Vector3d::UnitZ();
  joint.post = Eigen::Translation3d(a, 0, 0) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX());
  return joint;
}

inline dyngen::Chain arm_chain() {
  const double pi = std::acos(-1.0);
  dyngen::Chain chain;
  chain.gravity = Eigen::Vector3d(0, 0, -9.81);

  dyngen::ChainJoint j1 = dh_joint("shoulder_yaw", 0, pi / 2);
  j1.mass = 8;
  j1.com = Eigen::Vector3d(0, -0.15, 0);
  j1.inertia = Eigen::Vector3d(2.0 / 25, 1.0 / 25, 2.0 / 25).asDiagonal();
  j1.viscous = 0.5;
  j1.coulomb_positive = 0.25;
  j1.coulomb_negative = -0.25;

  dyngen::ChainJoint j2 = dh_joint("shoulder_pitch", 0.5, 0);
  j2.mass = 10;
  j2.com = Eigen::Vector3d(-0.25, 0, 0);
  j2.inertia = Eigen::Vector3d(1.0 / 80, 103.0 / 480, 103.0 / 480).asDiagonal();
  j2.rotor.gear_ratio = 100;
  j2.rotor.inertia = 1.0 / 10000;
  j2.rotor.mass = 1.5;
  j2.rotor.transverse_inertia = 1.0 / 20000;
  j2.viscous = 0.75;
  j2.coulomb_positive = 0.3;
  j2.coulomb_negative = -0.4;

  dyngen::ChainJoint j3 = dh_joint("elbow", 0.4, 0);
  j3.mass = 6;
  j3.com = Eigen::Vector3d(-0.2, 0, 0);
  j3.inertia = Eigen::Vector3d(3.0 / 400, 67.0 / 800, 67.0 / 800).asDiagonal();
  j3.rotor.gear_ratio = -50;
  j3.rotor.inertia = 1.0 / 5000;
  j3.rotor.mass = 1;
  j3.rotor.position = Eigen::Vector3d(0, 0, 0.05);

  chain.joints = {j1, j2, j3};
  return chain;
}

/// Largest |a - b| relative to the largest |b| (normwise: entries that are exactly zero in
/// one model are not divided by).
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

}  // namespace consumer
