#include "model/coupling_expression.hpp"

#include <cctype>

#include "model/exact_number.hpp"

namespace dyngen::model {

namespace {

bool is_identifier(const std::string& word) {
  if (word.empty() || !(std::isalpha(static_cast<unsigned char>(word[0])) || word[0] == '_'))
    return false;
  for (const char ch : word)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

std::string trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

/// The signed terms of `text`, split at the + and - that join terms (not the sign of an
/// exponent, as in 3.3e-05, nor one right after '*' or '/'). A term is left empty where a sign
/// follows another or ends the text, for the caller to report.
/// Whether `text` ends in a number's exponent mark ("2.5e", not the joint name "j2e"), so that a
/// sign after it belongs to the number.
bool ends_in_exponent_mark(const std::string& text) {
  if (text.size() < 2 || (text.back() != 'e' && text.back() != 'E')) return false;
  size_t start = text.size() - 1;
  bool digit = false;
  while (start > 0 &&
         (std::isdigit(static_cast<unsigned char>(text[start - 1])) || text[start - 1] == '.')) {
    digit = digit || text[start - 1] != '.';
    --start;
  }
  if (!digit) return false;
  const unsigned char before = start > 0 ? static_cast<unsigned char>(text[start - 1]) : ' ';
  return !std::isalnum(before) && before != '_';
}

std::vector<std::pair<int, std::string>> signed_terms(const std::string& text) {
  std::vector<std::pair<int, std::string>> terms;
  int sign = 1;
  bool leading = true;  // nothing but spaces and at most one sign read so far
  std::string current;
  for (const char ch : text) {
    const std::string before = trimmed(current);
    const bool exponent = ends_in_exponent_mark(before);
    const bool after_operator = !before.empty() && (before.back() == '*' || before.back() == '/');
    if ((ch != '+' && ch != '-') || exponent || after_operator) {
      current += ch;
      continue;
    }
    if (before.empty() && leading) {
      if (ch == '-') sign = -sign;
      leading = false;
      continue;
    }
    terms.emplace_back(sign, before);
    sign = ch == '-' ? -1 : 1;
    leading = false;
    current.clear();
  }
  terms.emplace_back(sign, trimmed(current));
  return terms;
}

}  // namespace

AffineCombination parse_affine_combination(const std::string& text,
                                           const std::function<bool(const std::string&)>& is_joint,
                                           std::string& problem) {
  AffineCombination result;
  problem.clear();
  if (trimmed(text).empty()) {
    problem =
        "expected an affine combination of joints such as \"theta1 - theta2 + pi/2\", got "
        "an empty text";
    return {};
  }
  for (const auto& [sign, term] : signed_terms(text)) {
    if (term.empty()) {
      problem = "a term is missing (two signs in a row, or a sign at the end) in \"" + text + "\"";
      return {};
    }
    const size_t star = term.rfind('*');
    const std::string name = trimmed(star == std::string::npos ? term : term.substr(star + 1));
    if (is_identifier(name) && name != "pi") {
      if (!is_joint(name)) {
        problem = "\"" + name + "\" is not a joint of this file";
        return {};
      }
      GiNaC::ex coefficient = 1;
      if (star != std::string::npos) {
        const std::string factor = trimmed(term.substr(0, star));
        const std::optional<GiNaC::ex> value = parse_exact_number(factor);
        if (!value || number_limit_problem(factor)) {
          problem = "expected an exact number before \"*" + name + "\", got \"" + factor + "\"";
          return {};
        }
        coefficient = *value;
      }
      auto same = result.terms.begin();
      while (same != result.terms.end() && same->first != name) ++same;
      if (same == result.terms.end())
        result.terms.emplace_back(name, sign * coefficient);
      else
        same->second += sign * coefficient;
      continue;
    }
    const std::optional<GiNaC::ex> value = parse_exact_number(term);
    if (!value || number_limit_problem(term)) {
      problem = "expected a joint name, an exact number or <number>*<joint>, got \"" + term + "\"";
      return {};
    }
    result.offset += sign * *value;
  }
  return result;
}

}  // namespace dyngen::model
