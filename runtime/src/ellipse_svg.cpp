// The SVG drawings of dyngen/ellipse_svg.hpp: manipulability ellipses of a planar arm along a
// path (Siciliano et al., *Robotics*, Sec. 3.9).
#include "dyngen/ellipse_svg.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dyngen/kinematics.hpp"
#include "dyngen/manipulability.hpp"
#include "dyngen/orientation.hpp"

namespace dyngen {

Chain planar_arm_chain(const std::vector<double>& lengths) {
  if (lengths.empty()) throw std::invalid_argument("a planar arm needs at least one link");
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, -9.81, 0);
  for (size_t i = 0; i < lengths.size(); ++i) {
    if (!(lengths[i] > 0.0) || !std::isfinite(lengths[i]))
      throw std::invalid_argument("link lengths must be positive and finite");
    ChainJoint joint;
    joint.name = "joint" + std::to_string(i + 1);
    joint.post = Eigen::Translation3d(lengths[i], 0, 0);
    chain.joints.push_back(joint);
  }
  return chain;
}

std::vector<PlanarEllipseFrame> planar_ellipse_frames(
    const Chain& chain, const std::vector<Eigen::VectorXd>& configurations,
    const EllipsePlotOptions& options) {
  if (configurations.empty()) throw std::invalid_argument("no configurations to draw");
  if (!(options.scale > 0.0) || !std::isfinite(options.scale))
    throw std::invalid_argument("the ellipse scale must be positive and finite");
  std::vector<PlanarEllipseFrame> frames;
  double reach = 0.0;
  for (const Eigen::VectorXd& q : configurations) {
    if (q.size() != chain.dof())
      throw std::invalid_argument("a configuration has " + std::to_string(q.size()) +
                                  " values for " + std::to_string(chain.dof()) + " joints");
    PlanarEllipseFrame frame;
    for (int i = 0; i <= chain.dof(); ++i)
      frame.arm.push_back(link_pose(chain, q, i).translation().head<2>());
    frame.centre = forward_kinematics(chain, q).translation().head<2>();
    frame.arm.push_back(frame.centre);
    // The planar Jacobian (rows 0-1): over all six rows J J^T of a planar arm is singular.
    const Eigen::Matrix<double, 2, Eigen::Dynamic> J = geometric_jacobian(chain, q).topRows<2>();
    const Ellipsoid<2> e =
        options.kind == EllipseKind::kVelocity ? velocity_ellipsoid(J) : force_ellipsoid(J);
    frame.axis = e.axes.col(0);
    frame.semi_axes = e.semi_axes;
    reach = std::max(reach, (frame.centre - frame.arm.front()).norm());
    frames.push_back(frame);
  }
  const double cap =
      options.max_semi_axis > 0.0 ? options.max_semi_axis : (reach > 0.0 ? 2.0 * reach : 1.0);
  for (PlanarEllipseFrame& frame : frames) {
    for (int i = 0; i < 2; ++i) {
      const double drawn = options.scale * frame.semi_axes[i];
      frame.drawn_semi_axes[i] = std::min(drawn, cap);
      if (!(drawn <= cap)) frame.clamped = true;
    }
  }
  return frames;
}

void write_ellipses_svg(std::ostream& out, const Chain& chain,
                        const std::vector<Eigen::VectorXd>& configurations,
                        const EllipsePlotOptions& options) {
  if (!(options.pixels_per_metre > 0.0) || !std::isfinite(options.pixels_per_metre) ||
      !(options.margin >= 0.0) || !std::isfinite(options.margin))
    throw std::invalid_argument("pixels_per_metre must be positive and margin non-negative");
  const std::vector<PlanarEllipseFrame> frames =
      planar_ellipse_frames(chain, configurations, options);

  // Bounding box of everything drawn (a rotated ellipse's half-extents along x and y).
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const PlanarEllipseFrame& f : frames) {
    for (const Eigen::Vector2d& p : f.arm) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double a = f.drawn_semi_axes[0], b = f.drawn_semi_axes[1], c = f.axis.x(), s = f.axis.y();
    const Eigen::Vector2d half(std::hypot(a * c, b * s), std::hypot(a * s, b * c));
    lo = lo.cwiseMin(f.centre - half);
    hi = hi.cwiseMax(f.centre + half);
  }
  const double ppm = options.pixels_per_metre, margin = options.margin;
  const Eigen::Vector2d size =
      (hi - lo).cwiseMax(1e-3) * ppm + Eigen::Vector2d::Constant(2 * margin);
  // Base x-y (y up) to SVG pixels (y down).
  const auto px = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(margin + (p.x() - lo.x()) * ppm, margin + (hi.y() - p.y()) * ppm);
  };

  std::ostringstream svg;
  svg.imbue(std::locale::classic());  // '.' decimals whatever the global locale
  svg << std::setprecision(7);
  const bool force = options.kind == EllipseKind::kForce;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size.x() << "\" height=\""
      << size.y() << "\" viewBox=\"0 0 " << size.x() << ' ' << size.y() << "\">\n"
      << "  <title>" << (force ? "Force" : "Velocity")
      << " manipulability ellipses of a planar arm along a path</title>\n"
      << "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // The tool path.
  svg << "  <polyline class=\"path\" fill=\"none\" stroke=\"#999999\" stroke-dasharray=\"4 3\" "
         "points=\"";
  for (size_t k = 0; k < frames.size(); ++k) {
    const Eigen::Vector2d p = px(frames[k].centre);
    svg << (k ? " " : "") << p.x() << ',' << p.y();
  }
  svg << "\"/>\n";
  for (size_t k = 0; k < frames.size(); ++k) {
    const PlanarEllipseFrame& f = frames[k];
    svg << "  <g class=\"step\" id=\"step" << k << "\">\n    <polyline class=\"arm\" "
        << "fill=\"none\" stroke=\"#333333\" stroke-width=\"2\" points=\"";
    for (size_t i = 0; i < f.arm.size(); ++i) {
      const Eigen::Vector2d p = px(f.arm[i]);
      svg << (i ? " " : "") << p.x() << ',' << p.y();
    }
    svg << "\"/>\n";
    // Joints: joint i's axis passes through link-frame origin i-1 (standard DH, as drawn here).
    for (size_t i = 0; i + 2 < f.arm.size(); ++i) {
      const Eigen::Vector2d p = px(f.arm[i]);
      svg << "    <circle cx=\"" << p.x() << "\" cy=\"" << p.y()
          << "\" r=\"3\" fill=\"#333333\"/>\n";
    }
    const Eigen::Vector2d c = px(f.centre);
    // SVG angles are clockwise with y down: the base angle of u_1, negated.
    const double degrees = -std::atan2(f.axis.y(), f.axis.x()) * 180.0 / kPi;
    svg << "    <ellipse class=\"" << (force ? "force" : "velocity")
        << (f.clamped ? " clamped" : "") << "\" cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" rx=\""
        << f.drawn_semi_axes[0] * ppm << "\" ry=\"" << f.drawn_semi_axes[1] * ppm
        << "\" transform=\"rotate(" << degrees << ' ' << c.x() << ' ' << c.y()
        << ")\" data-semi-axes=\"" << f.semi_axes[0] << ' ' << f.semi_axes[1]
        << "\" fill=\"none\" stroke=\"" << (force ? "#c0392b" : "#2962ff")
        << "\" stroke-width=\"1.5\"/>\n";
    // The first axis as a segment: visible even when the ellipse is flat (a singularity).
    const Eigen::Vector2d e0 = px(f.centre + f.drawn_semi_axes[0] * f.axis);
    const Eigen::Vector2d e1 = px(f.centre - f.drawn_semi_axes[0] * f.axis);
    svg << "    <line class=\"axis\" x1=\"" << e0.x() << "\" y1=\"" << e0.y() << "\" x2=\""
        << e1.x() << "\" y2=\"" << e1.y() << "\" stroke=\"" << (force ? "#c0392b" : "#2962ff")
        << "\" stroke-width=\"0.5\"/>\n  </g>\n";
  }
  svg << "</svg>\n";
  out << svg.str();
}

}  // namespace dyngen
