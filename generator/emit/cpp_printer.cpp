#include "emit/cpp_printer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "model/exact_number.hpp"

namespace dyngen::emit {

using GiNaC::ex;

OpCount& OpCount::operator+=(const OpCount& o) {
  multiplications += o.multiplications;
  additions += o.additions;
  divisions += o.divisions;
  trig += o.trig;
  return *this;
}

bool is_constant(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return false;
  for (size_t i = 0; i < e.nops(); ++i)
    if (!is_constant(e.op(i))) return false;
  return true;
}

std::string CppPrinter::number(double value) {
  if (!std::isfinite(value))
    throw NonFiniteConstant(
        "a constant of the generated code is " + std::string(std::isnan(value) ? "NaN" : "inf") +
        " in double; the robot file's numbers are too large (docs/robot-format.md, \"Input "
        "limits\")");
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string CppPrinter::literal(double value) { return "T(" + number(value) + ")"; }

model::SignedTerm CppPrinter::scaled(double k, const std::string& name) {
  return {k < 0, std::fabs(k) == 1.0 ? name : literal(std::fabs(k)) + "*" + name};
}

namespace {

bool is_small_integer_power(const ex& e, long& exponent) {
  if (!GiNaC::is_a<GiNaC::power>(e)) return false;
  const ex n = e.op(1);
  if (!GiNaC::is_a<GiNaC::numeric>(n) || !GiNaC::ex_to<GiNaC::numeric>(n).is_integer())
    return false;
  exponent = GiNaC::ex_to<GiNaC::numeric>(n).to_long();
  return true;
}

double constant_value(const ex& e) { return model::to_double(e); }

}  // namespace

std::string CppPrinter::print_factor(const ex& e) const {
  if (GiNaC::is_a<GiNaC::add>(e)) return "(" + print(e) + ")";
  long exponent = 0;
  if (is_small_integer_power(e, exponent) && !is_constant(e)) {
    const std::string base = print_factor(e.op(0));
    const long n = std::labs(exponent);
    std::string product = base;
    for (long k = 1; k < n; ++k) product += "*" + base;
    if (exponent < 0) return "(T(1)/(" + product + "))";
    return product;
  }
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::mul>(e) || is_constant(e))
    return print(e);
  throw std::logic_error("cpp_printer: unsupported expression in generated code");
}

CppPrinter::Term CppPrinter::print_term(const ex& e) const {
  if (is_constant(e)) {
    const double v = constant_value(e);
    return {std::signbit(v) && v != 0.0, literal(std::fabs(v))};
  }
  if (!GiNaC::is_a<GiNaC::mul>(e)) return {false, print_factor(e)};
  double coefficient = 1.0;
  std::vector<std::string> factors;
  for (size_t i = 0; i < e.nops(); ++i) {
    const ex f = e.op(i);
    if (is_constant(f))
      coefficient *= constant_value(f);
    else
      factors.push_back(print_factor(f));
  }
  std::sort(factors.begin(), factors.end());
  std::string body;
  const bool negative = coefficient < 0;
  if (std::fabs(coefficient) != 1.0) body = literal(std::fabs(coefficient));
  for (const std::string& f : factors) body += (body.empty() ? "" : "*") + f;
  return {negative, body};
}

std::string CppPrinter::print(const ex& e) const {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    const auto found = names_.find(name);
    return found == names_.end() ? name : found->second;
  }
  if (is_constant(e)) {
    const double v = constant_value(e);
    return v < 0 ? "-" + literal(-v) : literal(v);
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::vector<Term> terms;
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(print_term(e.op(i)));
    std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
      return a.body != b.body ? a.body < b.body : a.negative < b.negative;
    });
    std::string out;
    for (size_t i = 0; i < terms.size(); ++i) {
      if (i == 0)
        out += terms[i].negative ? "-" : "";
      else
        out += terms[i].negative ? " - " : " + ";
      // Long sums are wrapped so that the generated code stays readable in an editor.
      if (i > 0 && i % 4 == 0) out += "\n      ";
      out += terms[i].body;
    }
    return out;
  }
  const Term t = print_term(e);
  return (t.negative ? "-" : "") + t.body;
}

OpCount CppPrinter::count(const ex& e) {
  OpCount c;
  if (is_constant(e) || GiNaC::is_a<GiNaC::symbol>(e)) return c;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    c.additions += static_cast<long>(e.nops()) - 1;
    for (size_t i = 0; i < e.nops(); ++i) c += count(e.op(i));
    return c;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    long factors = 0;
    for (size_t i = 0; i < e.nops(); ++i) {
      const ex f = e.op(i);
      if (is_constant(f)) {
        const double v = constant_value(f);
        if (std::fabs(v) != 1.0) ++factors;
      } else {
        ++factors;
        c += count(f);
      }
    }
    c.multiplications += std::max(0L, factors - 1);
    return c;
  }
  long exponent = 0;
  if (is_small_integer_power(e, exponent)) {
    c += count(e.op(0));
    c.multiplications += std::labs(exponent) - 1;
    if (exponent < 0) ++c.divisions;
    return c;
  }
  throw std::logic_error("cpp_printer: unsupported expression in generated code");
}

}  // namespace dyngen::emit
