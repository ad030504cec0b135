// The report (emit/report_emitter.hpp) over one Derivation: printed for geometry whose exact
// values hold surds, and consistent with the header derived from the same object.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "emit/report_emitter.hpp"
#include "model/robot_loader.hpp"
#include "symbolic/derivation.hpp"

namespace dyngen::emit {
namespace {

const std::string kQuarterTurn =
    std::string(DYNGEN_SOURCE_DIR) + "/tests/data/good/quarter_turn.yaml";

// A frame turned by pi/4 puts sqrt(2) in J and B; the LaTeX printer used to stop at it with an
// internal error (the Panda URDF's flange is turned by -pi/4).
TEST(Report, PrintsSurdsOfTheExactGeometry) {
  const model::RobotModel robot = model::load_robot(kQuarterTurn, {}, {}, "");
  symbolic::Derivation derivation(robot, false);
  const std::string report = generate_report(derivation, {}, {});
  EXPECT_NE(report.find("\\sqrt{2}"), std::string::npos) << report;
}

// The report reads the derivation the header would: what the header derived is not derived
// again (each derivation step reports once).
TEST(Report, DerivesNothingTheDerivationAlreadyHas) {
  const model::RobotModel robot = model::load_robot(kQuarterTurn, {}, {}, "");
  std::vector<std::string> steps;
  symbolic::Derivation derivation(robot, false,
                                  [&](const std::string& step, double) { steps.push_back(step); });
  derivation.jacobian();
  derivation.base_parameters();
  const std::size_t before = steps.size();
  generate_report(derivation, {}, {});
  for (std::size_t k = before; k < steps.size(); ++k) {
    EXPECT_NE(steps[k], "derive Jacobian");
    EXPECT_NE(steps[k], "derive regressor and base parameters");
  }
  EXPECT_EQ(std::count(steps.begin(), steps.end(), "derive closed forms (g, U)"), 1);
}

}  // namespace
}  // namespace dyngen::emit
