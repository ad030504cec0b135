// The SVG drawing of manipulability ellipses (dyngen/ellipse_svg.hpp): well-formed text, one
// <ellipse> per configuration, semi-axes proportional to the singular values of the planar
// two-link arm in closed form (Siciliano et al., *Robotics*, Sec. 3.9: sigma_1 sigma_2 =
// a1 a2 |s2|; sigma_1^2 + sigma_2^2 = tr(J J^T)), oriented along the principal direction, force
// ellipses reciprocal.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dyngen/ellipse_svg.hpp"
#include "dyngen/kinematics.hpp"

namespace dyngen {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Tags balance (every <x ...> closed by </x> or self-closed), no stray '<' or '>'.
::testing::AssertionResult well_formed(const std::string& text) {
  std::vector<std::string> open;
  size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    const size_t end = text.find('>', i);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed tag at " << i;
    const std::string tag = text.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos)
      return ::testing::AssertionFailure() << "'<' inside a tag at " << i;
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag at " << i;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return ::testing::AssertionFailure() << "mismatched </" << tag.substr(1) << ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
    }
    i = end + 1;
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> not closed";
  return ::testing::AssertionSuccess();
}

/// The attributes of every <ellipse> element, in order.
std::vector<std::map<std::string, std::string>> ellipses(const std::string& svg) {
  std::vector<std::map<std::string, std::string>> out;
  const std::regex element("<ellipse ([^>]*)/>"), attribute("([a-z-]+)=\"([^\"]*)\"");
  for (auto e = std::sregex_iterator(svg.begin(), svg.end(), element); e != std::sregex_iterator();
       ++e) {
    const std::string attributes = (*e)[1];
    std::map<std::string, std::string> map;
    for (auto a = std::sregex_iterator(attributes.begin(), attributes.end(), attribute);
         a != std::sregex_iterator(); ++a)
      map[(*a)[1]] = (*a)[2];
    out.push_back(map);
  }
  return out;
}

/// Singular values of the two-link arm's planar Jacobian in closed form.
Eigen::Vector2d two_link_sigma(double a1, double a2, double q2) {
  const double trace = a1 * a1 + 2 * a2 * a2 + 2 * a1 * a2 * std::cos(q2);
  const double det = a1 * a2 * std::abs(std::sin(q2));
  const double root = std::sqrt(std::max(trace * trace - 4 * det * det, 0.0));
  return {std::sqrt((trace + root) / 2), std::sqrt(std::max((trace - root) / 2, 0.0))};
}

std::vector<Eigen::VectorXd> line(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                  int steps) {
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < steps; ++k) qs.push_back(from + (to - from) * k / (steps - 1.0));
  return qs;
}

TEST(EllipseSvg, WellFormedWithOneEllipsePerStep) {
  const Chain chain = planar_arm_chain({1.0, 1.0});
  const auto qs = line({0.0, 0.3}, {1.5, 2.5}, 7);
  std::ostringstream out;
  write_ellipses_svg(out, chain, qs);
  const std::string svg = out.str();
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(ellipses(svg).size(), qs.size());
  // One arm polyline per step through 4 points (base, elbow, frame 2 = tool, tool).
  const std::regex arm("<polyline class=\"arm\"[^>]*points=\"([^\"]*)\"");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), arm), std::sregex_iterator()), 7);
}

/// rx, ry of each drawn ellipse against scale * pixels_per_metre * (closed-form sigma or
/// 1/sigma), and the drawn first axis against the eigenvector of J J^T.
void expect_axes_match_closed_form(double a1, double a2, EllipseKind kind) {
  const Chain chain = planar_arm_chain({a1, a2});
  const auto qs = line({-0.4, 0.35}, {1.2, 2.8}, 9);
  EllipsePlotOptions options;
  options.kind = kind;
  options.scale = 0.15;
  options.pixels_per_metre = 200;
  std::ostringstream out;
  write_ellipses_svg(out, chain, qs, options);
  const auto found = ellipses(out.str());
  ASSERT_EQ(found.size(), qs.size());
  const double unit = options.scale * options.pixels_per_metre;
  const std::regex rotate("rotate\\(([-0-9.e+]+) ");
  for (size_t k = 0; k < qs.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "step " << k);
    const Eigen::Vector2d sigma = two_link_sigma(a1, a2, qs[k][1]);
    const Eigen::Vector2d semi = kind == EllipseKind::kVelocity ? sigma : sigma.cwiseInverse();
    const double rx = std::stod(found[k].at("rx")), ry = std::stod(found[k].at("ry"));
    EXPECT_NEAR(rx, unit * semi[0], 1e-5 * unit * semi[0]);
    EXPECT_NEAR(ry, unit * semi[1], 1e-5 * unit * semi[1]);
    EXPECT_NEAR(rx / ry, semi[0] / semi[1], 1e-5 * semi[0] / semi[1]);
    // The drawn first axis (SVG angle, y down) is the eigenvector of J J^T for sigma_1^2.
    std::smatch m;
    const std::string transform = found[k].at("transform");
    ASSERT_TRUE(std::regex_search(transform, m, rotate));
    const double angle = -std::stod(m[1]) * kPi / 180;
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    const Eigen::Matrix2d J = geometric_jacobian(chain, qs[k]).topRows<2>();
    EXPECT_NEAR(((J * J.transpose()) * u - sigma[0] * sigma[0] * u).norm(), 0.0, 1e-5);
    EXPECT_EQ(found[k].at("class"), kind == EllipseKind::kVelocity ? "velocity" : "force");
  }
}

TEST(EllipseSvg, VelocityAxesProportionalToSingularValues) {
  expect_axes_match_closed_form(1.0, 1.0, EllipseKind::kVelocity);
  expect_axes_match_closed_form(0.7, 1.3, EllipseKind::kVelocity);
}

TEST(EllipseSvg, ForceAxesReciprocalToSingularValues) {
  expect_axes_match_closed_form(1.0, 1.0, EllipseKind::kForce);
  expect_axes_match_closed_form(0.7, 1.3, EllipseKind::kForce);
}

TEST(EllipseSvg, ArmThroughLinkOrigins) {
  const double a1 = 0.7, a2 = 1.3, q1 = 0.4, q2 = 1.1;
  const auto frames =
      planar_ellipse_frames(planar_arm_chain({a1, a2}), {Eigen::VectorXd(Eigen::Vector2d(q1, q2))});
  ASSERT_EQ(frames.size(), 1u);
  const auto& arm = frames[0].arm;
  ASSERT_EQ(arm.size(), 4u);
  EXPECT_NEAR((arm[0] - Eigen::Vector2d::Zero()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((arm[1] - Eigen::Vector2d(a1 * std::cos(q1), a1 * std::sin(q1))).norm(), 0.0, 1e-15);
  const Eigen::Vector2d tool = arm[1] + a2 * Eigen::Vector2d(std::cos(q1 + q2), std::sin(q1 + q2));
  EXPECT_NEAR((arm[2] - tool).norm(), 0.0, 1e-15);
  EXPECT_NEAR((frames[0].centre - tool).norm(), 0.0, 1e-15);
}

TEST(EllipseSvg, SingularForceEllipseIsClamped) {
  // Stretched arm: 1/sigma_2 = inf; the force ellipse is drawn clamped, still well-formed.
  EllipsePlotOptions options;
  options.kind = EllipseKind::kForce;
  std::ostringstream out;
  write_ellipses_svg(out, planar_arm_chain({1.0, 1.0}), {Eigen::VectorXd(Eigen::Vector2d(0.2, 0))},
                     options);
  const auto found = ellipses(out.str());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].at("class"), "force clamped");
  EXPECT_TRUE(std::isfinite(std::stod(found[0].at("ry"))));
  EXPECT_TRUE(well_formed(out.str()));
}

TEST(EllipseSvg, RejectsBadInput) {
  const Chain chain = planar_arm_chain({1.0, 1.0});
  std::ostringstream out;
  EXPECT_THROW(write_ellipses_svg(out, chain, {}), std::invalid_argument);
  EXPECT_THROW(write_ellipses_svg(out, chain, {Eigen::VectorXd::Zero(3)}), std::invalid_argument);
  EllipsePlotOptions options;
  options.scale = -1;
  EXPECT_THROW(write_ellipses_svg(out, chain, {Eigen::VectorXd::Zero(2)}, options),
               std::invalid_argument);
  EXPECT_TRUE(out.str().empty());  // nothing written on failure
  EXPECT_THROW(planar_arm_chain({}), std::invalid_argument);
  EXPECT_THROW(planar_arm_chain({1.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace dyngen
