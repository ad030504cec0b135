// Velocity and force manipulability of the planar two-link arm of Siciliano et al., *Robotics*
// (Secs. 3.9, 7.3.2), its transmission ratios and its dynamic manipulability ellipsoid
// (docs/guide.md, "Manipulability").
#include "dyngen/manipulability.hpp"

#include <iostream>

#include "generated/planar2.hpp"

int main() {
  using Arm = dyngen_models::planar2::Model;  // a1 = a2 = 1 m
  const Arm arm;
  const dyngen::JointVector<Arm> q(0.3, 1.2);
  const auto J = dyngen::task_jacobian(arm, q, dyngen::kPlanarPositionTask);  // 2 x 2
  const auto velocity = dyngen::velocity_ellipsoid(J);                        // semi-axes sigma_i
  const auto force = dyngen::force_ellipsoid(J);    // same axes, 1/sigma_i
  std::cout << "w = " << dyngen::manipulability(J)  // = a1 a2 |s2| = 0.932
            << ", sigma = " << velocity.semi_axes.transpose()
            << ", 1/sigma = " << force.semi_axes.transpose() << "\n";
  const Eigen::Vector2d u(1, 0);  // along x
  std::cout << "velocity ratio " << dyngen::velocity_transmission_ratio(J, u) << ", force ratio "
            << dyngen::force_transmission_ratio(J, u) << "\n";
  const auto dynamic =
      dyngen::dynamic_manipulability_ellipsoid(arm, q, dyngen::kPlanarPositionTask);
  std::cout << "dynamic ellipsoid centre " << dynamic.centre.transpose() << "\n";
}
