#include "model/exact_number.hpp"

#include <cln/integer.h>
#include <cln/integer_io.h>

#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <regex>
#include <string_view>

namespace dyngen::model {

namespace {

// Decimal exponents beyond this are rejected: no physical quantity needs them (doubles end at
// 1e-324), and 10^(10^9) would exhaust memory long before it became a useful error message.
constexpr long kMaxDecimalExponent = 400;

/// A cursor over the text; every parse_* function either consumes a complete token or leaves
/// the position unchanged and returns nullopt.
class Scanner {
 public:
  explicit Scanner(const std::string& text) : text_(text) {}

  bool at_end() const { return pos_ == text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  bool consume(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  bool consume(const char* word) {
    const std::string_view w(word);
    if (text_.compare(pos_, w.size(), w) != 0) return false;
    pos_ += w.size();
    return true;
  }
  void skip_spaces() {
    while (peek() == ' ' || peek() == '\t') ++pos_;
  }
  std::string digits() {
    const std::size_t start = pos_;
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::size_t position() const { return pos_; }
  void rewind(std::size_t pos) { pos_ = pos; }

 private:
  const std::string& text_;
  std::size_t pos_ = 0;
};

cln::cl_I integer_from_digits(const std::string& digits) {
  if (digits.empty()) return 0;
  return cln::read_integer(10, 0, digits.c_str(), 0, digits.size());
}

/// An unsigned decimal as in YAML 1.2's float: ( "." d+ | d+ ( "." d* )? ) ( [eE] [-+]? d+ )?,
/// converted exactly: mantissa digits over a power of ten.
std::optional<GiNaC::numeric> parse_unsigned_decimal(Scanner& in) {
  const std::size_t start = in.position();
  std::string integer_part = in.digits();
  std::string fraction_part;
  if (in.consume('.')) fraction_part = in.digits();
  if (integer_part.empty() && fraction_part.empty()) {
    in.rewind(start);
    return std::nullopt;
  }
  long exponent = 0;
  const std::size_t before_exponent = in.position();
  if (in.consume('e') || in.consume('E')) {
    bool negative = false;
    if (in.consume('-'))
      negative = true;
    else
      in.consume('+');
    const std::string exponent_digits = in.digits();
    if (exponent_digits.empty()) {
      // "2e" or "2e+" is not a number; leave the 'e' for the caller to reject as garbage.
      in.rewind(before_exponent);
    } else {
      const std::size_t first_significant = exponent_digits.find_first_not_of('0');
      const std::string significant = first_significant == std::string::npos
                                          ? std::string("0")
                                          : exponent_digits.substr(first_significant);
      if (significant.size() > 5 || std::stol(significant) > kMaxDecimalExponent) {
        in.rewind(start);
        return std::nullopt;
      }
      exponent = negative ? -std::stol(significant) : std::stol(significant);
    }
  }
  const cln::cl_I mantissa = integer_from_digits(integer_part + fraction_part);
  exponent -= static_cast<long>(fraction_part.size());
  // expt_pos requires a positive exponent.
  const cln::cl_I scale =
      exponent == 0 ? cln::cl_I(1) : cln::expt_pos(cln::cl_I(10), cln::cl_I(std::labs(exponent)));
  if (exponent >= 0) return GiNaC::numeric(mantissa * scale);
  return GiNaC::numeric(mantissa) / GiNaC::numeric(scale);
}

}  // namespace

std::optional<GiNaC::ex> parse_exact_number(const std::string& text) {
  // Grammar (spaces allowed around '*' and '/', and around the whole number):
  //   number := [+-] ( decimal [ "*" "pi" ] | "pi" ) [ "/" decimal ]
  Scanner in(text);
  in.skip_spaces();
  bool negative = false;
  if (in.consume('-'))
    negative = true;
  else
    in.consume('+');

  GiNaC::ex value;
  if (in.consume("pi")) {
    value = GiNaC::Pi;
  } else {
    const std::optional<GiNaC::numeric> coefficient = parse_unsigned_decimal(in);
    if (!coefficient) return std::nullopt;
    value = *coefficient;
    const std::size_t before_times = in.position();
    in.skip_spaces();
    if (in.consume('*')) {
      in.skip_spaces();
      if (!in.consume("pi")) return std::nullopt;
      value = *coefficient * GiNaC::Pi;
    } else {
      in.rewind(before_times);
    }
  }

  in.skip_spaces();
  if (in.consume('/')) {
    in.skip_spaces();
    const std::optional<GiNaC::numeric> denominator = parse_unsigned_decimal(in);
    if (!denominator || denominator->is_zero()) return std::nullopt;
    value = value / *denominator;
  }
  in.skip_spaces();
  if (!in.at_end()) return std::nullopt;  // trailing garbage, "pi2", "2pi", "nan", ...
  return negative ? -value : value;
}

std::optional<std::string> number_limit_problem(const std::string& text) {
  if (text.size() > kMaxNumberCharacters)
    return "expected a number of at most " + std::to_string(kMaxNumberCharacters) +
           " characters, got one of " + std::to_string(text.size()) +
           " (dyngen's input limit: exact arithmetic on longer numbers makes generation slow)";
  const std::optional<GiNaC::ex> value = parse_exact_number(text);
  if (!value) {
    // A decimal whose exponent is beyond kMaxDecimalExponent is a number, just out of range.
    static const std::regex kDecimalWithExponent(R"(\s*[+-]?(\d+\.?\d*|\.\d+)[eE]([+-]?)\d+\s*)");
    std::smatch match;
    if (!std::regex_match(text, match, kDecimalWithExponent)) return std::nullopt;
    if (match[2] == "-")
      return "expected 0 or a magnitude of at least 1e-" + std::to_string(kMaxDecimalExponent) +
             ", got " + text + " (dyngen's input limit)";
    return "expected a magnitude of at most 1e6, got " + text + " (dyngen's input limit)";
  }
  const double magnitude = std::fabs(to_double(*value));
  if (magnitude > kMaxMagnitude)
    return "expected a magnitude of at most 1e6, got " + text +
           " (dyngen's input limit for every quantity: larger constants overflow float in the "
           "generated code)";
  return std::nullopt;
}

}  // namespace dyngen::model
