// SVG drawings of the manipulability ellipses of a planar arm along a path, like the figures of the
// two-link planar arm's velocity and force ellipses in Siciliano et al., *Robotics*, Sec. 3.9: for
// each configuration the arm (a polyline through the link-frame origins and the tool) and,
// centred at the tool, the velocity ellipse (semi-axes sigma_i along the left singular vectors u_i
// of the planar 2 x n Jacobian, rows 0-1) or the force ellipse (same axes, semi-axes 1/sigma_i:
// the kineto-static duality).
//
// It takes a Chain, not a Model: a generated Model gives only the tool pose, and the drawing needs
// every link origin (dyngen::link_pose). The arm is assumed to move in the base x-y plane (other
// chains are drawn in projection, with the x-y rows of their Jacobian). Compiled in the runtime
// library (runtime/src/ellipse_svg.cpp).
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <vector>

#include "dyngen/chain.hpp"

namespace dyngen {

enum class EllipseKind { kVelocity, kForce };

struct EllipsePlotOptions {
  EllipseKind kind = EllipseKind::kVelocity;
  /// Drawn length, m, per unit of semi-axis (sigma in m/s per rad/s; 1/sigma in N per N m), so
  /// that the ellipses compare with the arm's size. Every ellipse uses the same scale: their axes
  /// stay proportional to the singular values.
  double scale = 0.2;
  /// Longest drawn semi-axis, m: a force ellipse is unbounded at a singularity (1/sigma = inf) and
  /// is drawn clamped (class "clamped"). 0: twice the farthest the tool gets from the base.
  double max_semi_axis = 0.0;
  double pixels_per_metre = 150.0;
  double margin = 20.0;  ///< px around the drawing
};

/// What is drawn for one configuration, in the base x-y plane (m).
struct PlanarEllipseFrame {
  std::vector<Eigen::Vector2d> arm;  ///< link-frame origins 0..n, then the tool origin
  Eigen::Vector2d centre;            ///< tool origin
  Eigen::Vector2d axis;              ///< unit direction of the first semi-axis (u_1)
  Eigen::Vector2d semi_axes;         ///< unscaled: (sigma_1, sigma_2) or (1/sigma_1, 1/sigma_2)
  Eigen::Vector2d drawn_semi_axes;   ///< scale * semi_axes, clamped to max_semi_axis, m
  bool clamped = false;
};

/// A planar n-link arm for drawing: revolute joints about z, standard DH A_i = Rz(q_i) Tx(a_i)
/// (q = 0 stretched along x), massless. Throws std::invalid_argument unless every length is
/// positive and finite and there is at least one.
Chain planar_arm_chain(const std::vector<double>& lengths);

/// The frames drawn by write_ellipses_svg. Throws std::invalid_argument for no configurations, a
/// configuration of the wrong size, or a non-positive scale.
std::vector<PlanarEllipseFrame> planar_ellipse_frames(
    const Chain& chain, const std::vector<Eigen::VectorXd>& configurations,
    const EllipsePlotOptions& options = {});

/// Writes an SVG document (text starting with "<svg") of the arm at every configuration, the tool
/// path, and one <ellipse> per configuration centred at the tool; x to the right, y up. Each
/// ellipse carries its unscaled semi-axes in data-semi-axes. Throws as planar_ellipse_frames.
void write_ellipses_svg(std::ostream& out, const Chain& chain,
                        const std::vector<Eigen::VectorXd>& configurations,
                        const EllipsePlotOptions& options = {});

}  // namespace dyngen
