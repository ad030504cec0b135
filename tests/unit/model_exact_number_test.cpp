// parse_exact_number: every accepted form gives the exact value; everything else is rejected.
#include <gtest/gtest.h>

#include <string>

#include "model/exact_number.hpp"

namespace dyngen::model {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::Pi;

::testing::AssertionResult ParsesTo(const std::string& text, const ex& expected) {
  const std::optional<ex> value = parse_exact_number(text);
  if (!value) return ::testing::AssertionFailure() << '"' << text << "\" was rejected";
  if (!(*value - expected).is_zero())
    return ::testing::AssertionFailure()
           << '"' << text << "\" gave " << *value << ", expected " << expected;
  return ::testing::AssertionSuccess();
}

TEST(ExactNumber, Integers) {
  EXPECT_TRUE(ParsesTo("3", 3));
  EXPECT_TRUE(ParsesTo("-2", -2));
  EXPECT_TRUE(ParsesTo("+7", 7));
  EXPECT_TRUE(ParsesTo("0", 0));
  EXPECT_TRUE(ParsesTo("-0", 0));
  EXPECT_TRUE(ParsesTo("007", 7));
}

TEST(ExactNumber, DecimalsAreExactRationals) {
  EXPECT_TRUE(ParsesTo("0.0825", numeric(33, 400)));
  EXPECT_TRUE(ParsesTo("-1.5", numeric(-3, 2)));
  EXPECT_TRUE(ParsesTo("9.81", numeric(981, 100)));
  EXPECT_TRUE(ParsesTo(".5", numeric(1, 2)));
  EXPECT_TRUE(ParsesTo("2.", 2));
  // 0.1 is not representable in binary floating point; here it must be exactly 1/10.
  const ex tenth = *parse_exact_number("0.1");
  EXPECT_TRUE(GiNaC::is_a<numeric>(tenth));
  EXPECT_TRUE(GiNaC::ex_to<numeric>(tenth).is_rational());
  EXPECT_TRUE((3 * tenth - numeric(3, 10)).is_zero());
}

TEST(ExactNumber, DecimalExponents) {
  EXPECT_TRUE(ParsesTo("3.3e-05", numeric(33, 1000000)));
  EXPECT_TRUE(ParsesTo("1e3", 1000));
  EXPECT_TRUE(ParsesTo("1E+2", 100));
  EXPECT_TRUE(ParsesTo("-2.5e-1", numeric(-1, 4)));
  EXPECT_TRUE(ParsesTo("5e0", 5));
}

TEST(ExactNumber, LongDigitStringsStayExact) {
  // Far beyond the range of a 64-bit integer or the precision of a double.
  const std::string digits = "123456789012345678901234567890123456789";
  EXPECT_TRUE(ParsesTo(digits, numeric(digits.c_str())));
  EXPECT_TRUE(ParsesTo("0.000000000000000000000000000001",
                       numeric(1) / numeric("1000000000000000000000000000000")));
  EXPECT_TRUE(ParsesTo("1.0000000000000000000000001", numeric("10000000000000000000000001") /
                                                          numeric("10000000000000000000000000")));
}

TEST(ExactNumber, Fractions) {
  EXPECT_TRUE(ParsesTo("1/3", numeric(1, 3)));
  EXPECT_TRUE(ParsesTo("-7/2", numeric(-7, 2)));
  EXPECT_TRUE(ParsesTo("103/480", numeric(103, 480)));
  EXPECT_TRUE(ParsesTo("4/2", 2));
  EXPECT_TRUE(ParsesTo("1.5/2", numeric(3, 4)));
}

TEST(ExactNumber, MultiplesOfPi) {
  EXPECT_TRUE(ParsesTo("pi", Pi));
  EXPECT_TRUE(ParsesTo("-pi", -Pi));
  EXPECT_TRUE(ParsesTo("pi/2", Pi / 2));
  EXPECT_TRUE(ParsesTo("-pi/2", -Pi / 2));
  EXPECT_TRUE(ParsesTo("3*pi/4", 3 * Pi / 4));
  EXPECT_TRUE(ParsesTo("0.5*pi", Pi / 2));
  EXPECT_TRUE(ParsesTo("2*pi/3", 2 * Pi / 3));
  EXPECT_TRUE(ParsesTo("3 * pi / 4", 3 * Pi / 4));
  // Exactness is the point: cos(pi/2) must be 0, not 6e-17.
  EXPECT_TRUE(ex(GiNaC::cos(*parse_exact_number("pi/2"))).is_zero());
  EXPECT_TRUE((ex(GiNaC::sin(*parse_exact_number("-pi/2"))) + 1).is_zero());
}

TEST(ExactNumber, RejectsNanAndInfinities) {
  for (const char* text : {"nan", ".nan", "NaN", ".NaN", "inf", "-inf", ".inf", "-.inf", "+.inf",
                           "Infinity", "1e10001"})
    EXPECT_FALSE(parse_exact_number(text)) << text;
}

TEST(ExactNumber, RejectsDivisionByZero) {
  EXPECT_FALSE(parse_exact_number("1/0"));
  EXPECT_FALSE(parse_exact_number("pi/0"));
  EXPECT_FALSE(parse_exact_number("3/0.0"));
}

TEST(ExactNumber, RejectsGarbage) {
  for (const char* text :
       {"",    " ",    "abc",  "1.2.3", "--1",     "+-1",   "1e", "1e+",  "e5",   ".",
        "2pi", "pi2",  "pi*2", "Pi",    "PI",      "1/3/4", "1/", "/2",   "0x10", "1,5",
        "3 4", "true", "~",    "1 m",   "sqrt(2)", "*pi",   "2*", "pi/-2"})
    EXPECT_FALSE(parse_exact_number(text)) << '"' << text << '"';
}

}  // namespace
}  // namespace dyngen::model
