// The robot.yaml coupling grammar (model/coupling_expression.hpp): affine combinations of joints
// with exact coefficients; the located messages of the bad forms are in tests/data/bad/coupling_*.
#include <gtest/gtest.h>

#include <set>

#include "model/coupling_expression.hpp"

namespace dyngen::model {
namespace {

AffineCombination parsed(const std::string& text, std::string& problem) {
  static const std::set<std::string> joints = {"theta1p", "theta1pp", "finger", "q2", "j2e", "j1"};
  return parse_affine_combination(
      text, [](const std::string& name) { return joints.count(name) > 0; }, problem);
}

TEST(CouplingExpression, ReadsTermsCoefficientsAndOffsets) {
  std::string problem;
  const AffineCombination a = parsed("theta1pp - theta1p", problem);
  EXPECT_EQ(problem, "");
  ASSERT_EQ(a.terms.size(), 2u);
  EXPECT_EQ(a.terms[0].first, "theta1pp");
  EXPECT_EQ(a.terms[0].second, 1);
  EXPECT_EQ(a.terms[1].first, "theta1p");
  EXPECT_EQ(a.terms[1].second, -1);
  EXPECT_EQ(a.offset, 0);

  const AffineCombination b = parsed("-pi/2 + 3*q2 - 1e-3*finger + 0.25", problem);
  EXPECT_EQ(problem, "");
  ASSERT_EQ(b.terms.size(), 2u);
  EXPECT_EQ(b.terms[0].second, 3);
  EXPECT_EQ(b.terms[1].second, GiNaC::numeric(-1, 1000));
  EXPECT_EQ((b.offset - (-GiNaC::Pi / 2 + GiNaC::numeric(1, 4))).expand(), 0);
}

TEST(CouplingExpression, SumsAJointWrittenTwiceAndReadsSignedCoefficients) {
  std::string problem;
  const AffineCombination a = parsed("q2 + 2*q2 - -1*finger", problem);
  // "- -1*finger" is two signs in a row: refused, not guessed.
  EXPECT_NE(problem, "");
  const AffineCombination b = parsed("q2 + 2*q2 + -1*finger", problem);
  EXPECT_NE(problem, "");
  const AffineCombination c = parsed("q2 + 2*q2 - 0.5*finger", problem);
  EXPECT_EQ(problem, "");
  ASSERT_EQ(c.terms.size(), 2u);
  EXPECT_EQ(c.terms[0].second, 3);
  EXPECT_EQ(c.terms[1].second, GiNaC::numeric(-1, 2));
  (void)a;
  (void)b;
}

// A joint name ending in a digit and "e" is a name, not a number's exponent mark.
TEST(CouplingExpression, ReadsASignAfterAJointNameEndingInE) {
  std::string problem;
  const AffineCombination a = parsed("j2e - j1 + 2.5e-1", problem);
  EXPECT_EQ(problem, "");
  ASSERT_EQ(a.terms.size(), 2u);
  EXPECT_EQ(a.terms[0].first, "j2e");
  EXPECT_EQ(a.terms[1].first, "j1");
  EXPECT_EQ(a.terms[1].second, -1);
  EXPECT_EQ(a.offset, GiNaC::numeric(1, 4));
}

TEST(CouplingExpression, RefusesWhatIsNotAnAffineCombination) {
  for (const std::string text : {"", "  ", "theta1p +", "knee", "theta1p*theta1pp", "2*",
                                 "(theta1p)", "theta1p / 2", "nan*q2", "1e999*q2"}) {
    std::string problem;
    parsed(text, problem);
    EXPECT_NE(problem, "") << "\"" << text << "\"";
  }
}

}  // namespace
}  // namespace dyngen::model
