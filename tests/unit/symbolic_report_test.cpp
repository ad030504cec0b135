// The report (emit/report_emitter.hpp) over one Derivation: printed for geometry whose exact
// values hold surds, and sharing the closed-form B with the header without changing it.
#include <gtest/gtest.h>

#include <string>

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

// The report derives B in closed form without a budget; the header asks for it with one. The
// answer to the budgeted question must not depend on who derived B first, or the header would
// change with --report: once B is derived, a budget it exceeds still gets "no".
TEST(Report, ClosedFormBudgetAnswersAlikeWhoeverDerivedFirst) {
  const model::RobotModel robot = model::load_robot(kQuarterTurn, {}, {}, "");
  symbolic::Derivation fresh(robot, false);
  EXPECT_FALSE(fresh.closed_form_inertia(1));
  symbolic::Derivation reported(robot, false);
  generate_report(reported, {}, {});
  EXPECT_TRUE(reported.closed_forms().has_inertia());
  EXPECT_FALSE(reported.closed_form_inertia(1));
  EXPECT_TRUE(reported.closed_form_inertia(1000000));
  EXPECT_TRUE(fresh.closed_form_inertia(1000000));
}

}  // namespace
}  // namespace dyngen::emit
