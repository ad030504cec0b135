#include "emit/latex_printer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "model/exact_number.hpp"

namespace dyngen::emit {

using GiNaC::ex;

namespace {

/// "Ixx1" -> I_{xx,1}, "a2" -> a_{2}, "m1" -> m_{1}, "g" -> g.
std::string subscripted(const std::string& name) {
  size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  if (digits == 0 || digits == name.size()) {
    if (name.size() == 1) return name;
    return "\\mathit{" + name + "}";
  }
  const std::string letters = name.substr(0, digits), number = name.substr(digits);
  if (letters.size() == 1) return letters + "_{" + number + "}";
  return letters.substr(0, 1) + "_{" + letters.substr(1) + "," + number + "}";
}

bool terminating_decimal(GiNaC::numeric denominator) {
  for (const int p : {2, 5})
    while (GiNaC::irem(denominator, p).is_zero()) denominator = denominator / p;
  return denominator == 1;
}

}  // namespace

std::string LatexPrinter::number(const GiNaC::numeric& value) {
  if (!value.is_rational()) return fmt::format("{:.6g}", value.to_double());
  if (value.is_integer() && GiNaC::abs(value) < GiNaC::numeric(1000000000))
    return fmt::format("{}", value.to_long());
  const GiNaC::numeric num = value.numer(), den = value.denom();
  if (terminating_decimal(den)) {
    // Exact when short: 33/400 -> 0.0825.
    for (int places = 1; places <= 8; ++places) {
      const GiNaC::numeric scaled = value * GiNaC::numeric(10).power(places);
      if (scaled.is_integer() && GiNaC::abs(scaled) < GiNaC::numeric(1000000000))
        return fmt::format("{:.{}f}", value.to_double(), places);
    }
  }
  if (GiNaC::abs(num) < 1000 && den < 1000)
    return fmt::format("{}\\frac{{{}}}{{{}}}", num.is_negative() ? "-" : "",
                       GiNaC::abs(num).to_long(), den.to_long());
  const std::string text = fmt::format("{:.6g}", value.to_double());
  const size_t e = text.find('e');
  if (e == std::string::npos) return text;
  return text.substr(0, e) + " \\cdot 10^{" + std::to_string(std::stoi(text.substr(e + 1))) + "}";
}

/// A follower's angle, sum_k a_k q_k + offset, in LaTeX.
std::string LatexPrinter::exact(const GiNaC::ex& value) {
  if (GiNaC::is_a<GiNaC::numeric>(value)) return number(GiNaC::ex_to<GiNaC::numeric>(value));
  std::ostringstream text;
  text << GiNaC::latex << value;
  return text.str();
}

model::SignedTerm LatexPrinter::signed_constant(const GiNaC::ex& value) {
  // Compared as a double: GiNaC's `value < 0` is false for a non-numeric constant (-pi/2).
  const bool negative = model::to_double(value) < 0;
  return {negative, exact(negative ? -value : value)};
}

model::SignedTerm LatexPrinter::scaled(const GiNaC::ex& k, const std::string& name) {
  model::SignedTerm term = signed_constant(k);
  if (term.magnitude == "1")
    term.magnitude = name;
  else
    term.magnitude += " " + name;
  return term;
}

std::string LatexPrinter::follower_angle(const symbolic::AngleFollower& f) const {
  std::vector<model::SignedTerm> terms;
  for (const auto& [joint, coefficient] : f.terms)
    terms.push_back(scaled(coefficient, fmt::format("q_{{{}}}", joint + 1)));
  if (!f.offset.is_zero()) terms.push_back(signed_constant(f.offset));
  return model::signed_sum(terms);
}

std::string LatexPrinter::symbol(const std::string& name, int& rank) const {
  bool is_cosine = false;
  const std::string angle = trig_.angle_of(name, is_cosine);
  if (!angle.empty()) {
    rank = 1;
    return fmt::format("{}_{{{}}}", is_cosine ? "c" : "s", angle);
  }
  for (const symbolic::AngleFollower& f : symbols_.followers())
    if (name == f.s.get_name() || name == f.c.get_name()) {
      rank = 1;
      return fmt::format("\\{}({})", name == f.s.get_name() ? "sin" : "cos", follower_angle(f));
    }
  for (int i = 0; i < symbols_.dof(); ++i) {
    const symbolic::JointSymbols& js = symbols_.joint(i);
    rank = 2;
    if (name == js.q.get_name()) return fmt::format("q_{{{}}}", i + 1);
    if (name == js.qd.get_name()) return fmt::format("\\dot{{q}}_{{{}}}", i + 1);
    if (name == js.qdd.get_name()) return fmt::format("\\ddot{{q}}_{{{}}}", i + 1);
  }
  rank = 0;
  return subscripted(name);
}

LatexPrinter::Factor LatexPrinter::factor(const ex& e) const {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    Factor f{0, ""};
    f.text = symbol(GiNaC::ex_to<GiNaC::symbol>(e).get_name(), f.rank);
    return f;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::symbol>(e.op(0)) &&
      GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
    Factor f = factor(e.op(0));
    f.text += "^{" + number(GiNaC::ex_to<GiNaC::numeric>(e.op(1))) + "}";
    return f;
  }
  // A surd of the exact geometry: sqrt(2) from a frame turned by pi/4, as 2^(1/2) or 2^(-1/2).
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(0)) &&
      GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
    const std::string base = number(GiNaC::ex_to<GiNaC::numeric>(e.op(0)));
    const GiNaC::numeric exponent = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
    if (exponent == GiNaC::numeric(1, 2)) return {0, "\\sqrt{" + base + "}"};
    if (exponent == GiNaC::numeric(-1, 2)) return {0, "\\frac{1}{\\sqrt{" + base + "}}"};
    return {0, base + "^{" + number(exponent) + "}"};
  }
  if (GiNaC::is_a<GiNaC::add>(e)) return {0, "\\left(" + print(e) + "\\right)"};
  std::ostringstream text;
  text << e;
  throw std::logic_error("latex_printer: unsupported factor " + text.str());
}

std::string LatexPrinter::print(const ex& expression, int terms_per_line) const {
  const ex e = expression.expand();
  if (e.is_zero()) return "0";
  struct Term {
    bool negative;
    std::string coefficient, body;
    size_t factors;
  };
  std::vector<Term> terms;
  const size_t count = GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
  for (size_t t = 0; t < count; ++t) {
    const ex term = GiNaC::is_a<GiNaC::add>(e) ? e.op(t) : e;
    GiNaC::numeric coefficient = 1;
    std::vector<Factor> factors;
    const size_t parts = GiNaC::is_a<GiNaC::mul>(term) ? term.nops() : 1;
    for (size_t p = 0; p < parts; ++p) {
      const ex f = GiNaC::is_a<GiNaC::mul>(term) ? term.op(p) : term;
      if (GiNaC::is_a<GiNaC::numeric>(f))
        coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
      else
        factors.push_back(factor(f));
    }
    std::sort(factors.begin(), factors.end(), [](const Factor& a, const Factor& b) {
      if (a.rank != b.rank) return a.rank < b.rank;
      std::string x = a.text, y = b.text;
      std::replace(x.begin(), x.end(), '}', '\x01');
      std::replace(y.begin(), y.end(), '}', '\x01');
      return x < y;
    });
    std::string body;
    for (const Factor& f : factors) body += (body.empty() ? "" : " ") + f.text;
    const GiNaC::numeric magnitude = GiNaC::abs(coefficient);
    std::string c = magnitude == 1 && !body.empty() ? "" : number(magnitude);
    terms.push_back({coefficient.is_negative(), c, body, factors.size()});
  }
  // "}" sorts before digits, so that c_{1} comes before c_{12}.
  auto key = [](std::string text) {
    std::replace(text.begin(), text.end(), '}', '\x01');
    return text;
  };
  std::sort(terms.begin(), terms.end(), [&](const Term& a, const Term& b) {
    if (a.factors != b.factors) return a.factors < b.factors;
    if (a.body != b.body) return key(a.body) < key(b.body);
    return a.coefficient < b.coefficient;
  });
  std::string out;
  for (size_t i = 0; i < terms.size(); ++i) {
    if (i > 0 && terms_per_line > 0 && i % static_cast<size_t>(terms_per_line) == 0)
      out += " \\\\\n  &";
    if (i == 0)
      out += terms[i].negative ? "-" : "";
    else
      out += terms[i].negative ? " - " : " + ";
    const std::string& c = terms[i].coefficient;
    out += c + (c.empty() || terms[i].body.empty() ? "" : " ") + terms[i].body;
  }
  return out;
}

}  // namespace dyngen::emit
