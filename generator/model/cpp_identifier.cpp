#include "model/cpp_identifier.hpp"

#include <algorithm>
#include <set>

namespace dyngen::model {

bool is_cpp_keyword(const std::string& word) {
  static const std::set<std::string> kKeywords = {
      "alignas",       "alignof",     "and",
      "and_eq",        "asm",         "auto",
      "bitand",        "bitor",       "bool",
      "break",         "case",        "catch",
      "char",          "char8_t",     "char16_t",
      "char32_t",      "class",       "compl",
      "concept",       "const",       "consteval",
      "constexpr",     "constinit",   "const_cast",
      "continue",      "co_await",    "co_return",
      "co_yield",      "decltype",    "default",
      "delete",        "do",          "double",
      "dynamic_cast",  "else",        "enum",
      "explicit",      "export",      "extern",
      "false",         "float",       "for",
      "friend",        "goto",        "if",
      "inline",        "int",         "long",
      "mutable",       "namespace",   "new",
      "noexcept",      "not",         "not_eq",
      "nullptr",       "operator",    "or",
      "or_eq",         "private",     "protected",
      "public",        "register",    "reinterpret_cast",
      "requires",      "return",      "short",
      "signed",        "sizeof",      "static",
      "static_assert", "static_cast", "struct",
      "switch",        "template",    "this",
      "thread_local",  "throw",       "true",
      "try",           "typedef",     "typeid",
      "typename",      "union",       "unsigned",
      "using",         "virtual",     "void",
      "volatile",      "wchar_t",     "while",
      "xor",           "xor_eq"};
  return kKeywords.count(word) > 0;
}

bool is_identifier(const std::string& word) {
  if (word.empty()) return false;
  const auto is_alpha = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
  };
  if (!is_alpha(word[0])) return false;
  return std::all_of(word.begin(), word.end(),
                     [&](char c) { return is_alpha(c) || (c >= '0' && c <= '9'); });
}

std::string to_identifier(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
      c = '_';
  if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out.insert(0, "_");
  if (is_cpp_keyword(out)) out += "_";
  return out;
}

bool is_qualified_name(const std::string& name) {
  for (size_t start = 0;;) {
    const size_t end = name.find("::", start);
    const std::string part = name.substr(start, end == std::string::npos ? end : end - start);
    if (!is_identifier(part) || is_cpp_keyword(part)) return false;
    if (end == std::string::npos) return true;
    start = end + 2;
  }
}

}  // namespace dyngen::model
