// A parameter set that exists only in the link-frame form (tests/data/forms/panda_visp_ros.yaml:
// the Panda's identified tensors read about the link-frame origin; about the centre of mass they
// are not physical, and the file says physical_consistency: false). The header generated from it
// must be the --symbolic-params header of the same file evaluated at the published standard
// vector [m, m c, I_O] of every link, read from the file here with yaml-cpp (not with dyngen's
// reader, which made the headers): the numbers it holds and the functions, relative 1e-12.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "panda_visp_ros.hpp"
#include "panda_visp_ros_params.hpp"

namespace {

namespace numeric = dyngen_models::panda_visp_ros;
namespace with_params = dyngen_models::panda_visp_ros_params;

constexpr int kDof = numeric::kDof;
constexpr int kEntriesPerLink = 11;   // m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz, Im
constexpr int kFrictionPerJoint = 3;  // Fv, Fcp, Fcn: zero, the file has no friction
static_assert(with_params::kNumParams == kDof * (kEntriesPerLink + kFrictionPerJoint),
              "no marked lengths: the links' entries, then the friction coefficients");

/// The published vector as the file writes it: per link m, m c and the tensor about the
/// link-frame origin (inertia_about: link_frame), no rotor; no friction.
std::vector<double> published_vector() {
  const YAML::Node robot = YAML::LoadFile(DYNGEN_PUBLISHED_FILE);
  std::vector<double> params;
  for (const YAML::Node& joint : robot["joints"]) {
    const YAML::Node link = joint["link"];
    EXPECT_EQ(link["inertia_about"].as<std::string>(), "link_frame");
    const double m = link["mass"].as<double>();
    params.push_back(m);
    for (int i = 0; i < 3; ++i) params.push_back(m * link["com"][i].as<double>());
    const YAML::Node tensor = link["inertia"];
    const auto element = [&](const char* key) {
      return tensor[key] ? tensor[key].as<double>() : 0.0;
    };
    for (const char* key : {"xx", "xy", "xz", "yy", "yz", "zz"}) params.push_back(element(key));
    params.push_back(0.0);  // no motor
  }
  params.resize(params.size() + kDof * kFrictionPerJoint, 0.0);
  return params;
}

double relative_error(const double* actual, const double* expected, int n) {
  double error = 0, scale = 0;
  for (int i = 0; i < n; ++i) {
    error = std::max(error, std::fabs(actual[i] - expected[i]));
    scale = std::max(scale, std::fabs(expected[i]));
  }
  return scale == 0 ? error : error / scale;
}

TEST(PublishedLinkFrameParameters, TheHeaderHoldsThePublishedVector) {
  const std::vector<double> published = published_vector();
  ASSERT_EQ(published.size(), static_cast<size_t>(with_params::kNumParams));
  for (int k = 0; k < with_params::kNumParams; ++k)
    EXPECT_NEAR(with_params::kParams[k], published[k], 1e-15 * std::fabs(published[k]))
        << with_params::kParamNames[k];
}

TEST(PublishedLinkFrameParameters, NumericHeaderIsTheParameterHeaderAtThePublishedVector) {
  const std::vector<double> params = published_vector();
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < 100; ++s) {
    double q[kDof], qd[kDof], qdd[kDof];
    for (int i = 0; i < kDof; ++i)
      q[i] = 3 * unit(rng), qd[i] = 2 * unit(rng), qdd[i] = 5 * unit(rng);
    double tau[kDof], tau_p[kDof], g[kDof], g_p[kDof], b[kDof * kDof], b_p[kDof * kDof];
    numeric::inverse_dynamics(q, qd, qdd, tau);
    with_params::inverse_dynamics(params.data(), q, qd, qdd, tau_p);
    numeric::gravity(q, g);
    with_params::gravity(params.data(), q, g_p);
    numeric::mass_matrix(q, b);
    with_params::mass_matrix(params.data(), q, b_p);
    EXPECT_LE(relative_error(tau, tau_p, kDof), 1e-12) << "inverse_dynamics, state " << s;
    EXPECT_LE(relative_error(g, g_p, kDof), 1e-12) << "gravity, state " << s;
    EXPECT_LE(relative_error(b, b_p, kDof * kDof), 1e-12) << "mass_matrix, state " << s;
  }
}

TEST(PublishedLinkFrameParameters, TheBannerNamesTheBodiesKeptAsWritten) {
  std::ifstream header(DYNGEN_PUBLISHED_HEADER);
  ASSERT_TRUE(header) << DYNGEN_PUBLISHED_HEADER;
  std::string banner, line;
  while (std::getline(header, line) && line.rfind("//", 0) == 0) banner += line + "\n";
  EXPECT_NE(banner.find("Mass properties kept as written although not physical"), std::string::npos)
      << banner;
  // Links 2 to 6 of this reading are not physical; links 1 and 7 are.
  for (int link = 0; link < kDof; ++link) {
    const bool listed =
        banner.find("joints[" + std::to_string(link) + "].link") != std::string::npos;
    EXPECT_EQ(listed, link >= 1 && link <= 5) << "joints[" << link << "].link\n" << banner;
  }
}

}  // namespace
