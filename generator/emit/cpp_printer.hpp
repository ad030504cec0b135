// dyngen's own C++ printer for GiNaC expressions. GiNaC's print order follows hash values and
// changes between runs, and print_csrc writes pow(x,2.0); this printer sorts the terms and
// factors of every sum and product by their printed text, writes small integer powers as
// products, and writes every constant as T(<shortest round-trip double>), so the same expression
// always prints the same bytes and a float instantiation never promotes to double.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <stdexcept>
#include <string>

#include "model/signed_sum.hpp"

namespace dyngen::emit {

/// Operation counts of straight-line code, as reported in the generated comments.
struct OpCount {
  long multiplications = 0;
  long additions = 0;  ///< additions and subtractions
  long divisions = 0;
  long trig = 0;  ///< sin/cos calls
  long total() const { return multiplications + additions + divisions + trig; }
  OpCount& operator+=(const OpCount& o);
};

/// A constant of the generated code that is not finite in double. The input limits
/// (model/exact_number.hpp) keep every derived constant finite; this is the last guard that no
/// header with `T(inf)` is ever written.
class NonFiniteConstant : public std::range_error {
 public:
  using std::range_error::range_error;
};

class CppPrinter {
 public:
  /// `names` maps a GiNaC symbol's name to the C++ text that reads it (e.g. "qd1" -> "qd[0]");
  /// symbols without an entry print under their own name.
  explicit CppPrinter(std::map<std::string, std::string> names) : names_(std::move(names)) {}

  std::string print(const GiNaC::ex& e) const;
  /// The cost of evaluating `e` as printed.
  static OpCount count(const GiNaC::ex& e);

  /// "T(0.0825)", "T(2)": the shortest text that reads back as the same double.
  static std::string literal(double value);
  /// k*name as a term of model::signed_sum: "name" for |k| = 1, else "<literal |k|>*name".
  static model::SignedTerm scaled(double k, const std::string& name);
  /// The shortest decimal text that reads back as the same double ("0.0825", "2"). Throws
  /// NonFiniteConstant for inf and NaN, which no C++ literal spells: the header would not compile.
  static std::string number(double value);

 private:
  struct Term {
    bool negative;
    std::string body;
  };
  Term print_term(const GiNaC::ex& e) const;
  std::string print_factor(const GiNaC::ex& e) const;

  std::map<std::string, std::string> names_;
};

/// True when `e` contains no symbol (a number, Pi, sqrt(2), cos(1/3), ...).
bool is_constant(const GiNaC::ex& e);

}  // namespace dyngen::emit
