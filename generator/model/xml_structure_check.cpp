#include "model/xml_structure_check.hpp"

#include <cctype>
#include <cstddef>
#include <string_view>
#include <vector>

namespace dyngen::model {

namespace {

bool is_name_char(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return std::isalnum(u) || c == '_' || c == ':' || c == '-' || c == '.' || u >= 0x80;
}

class XmlStructureScanner {
 public:
  XmlStructureScanner(const std::string& text, const std::string& file)
      : text_(text), file_(file) {}

  void run() {
    bool has_element = false;
    while (pos_ < text_.size()) {
      if (text_[pos_] == '&') {
        reference();
      } else if (text_[pos_] != '<') {
        ++pos_;
      } else if (starts_with("<!--")) {
        skip_past("-->", "comment <!--");
      } else if (starts_with("<![CDATA[")) {
        skip_past("]]>", "CDATA section");
      } else if (starts_with("<?")) {
        skip_past("?>", "processing instruction <?");
      } else if (starts_with("<!")) {
        declaration();
      } else if (starts_with("</")) {
        end_tag();
      } else {
        start_tag();
        has_element = true;
      }
    }
    if (!open_.empty()) {
      const OpenElement& innermost = open_.back();
      fail(innermost.position, "invalid XML: the file ends inside <" + innermost.name +
                                   "> opened here (expected </" + innermost.name + ">)");
    }
    if (!has_element)
      fail(0, "expected a <robot> element at the top of the URDF, got an empty document");
  }

 private:
  struct OpenElement {
    std::string name;
    std::size_t position;
  };

  bool starts_with(std::string_view prefix) const {
    return text_.compare(pos_, prefix.size(), prefix) == 0;
  }

  /// Line and column of a byte offset, counted only when an error is reported.
  SourceLocation location(std::size_t position) const {
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < position && i < text_.size(); ++i)
      if (text_[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    return {file_, line, static_cast<int>(position - line_start) + 1};
  }

  [[noreturn]] void fail(std::size_t position, const std::string& message) const {
    throw InputError(location(position), "", message);
  }

  void skip_past(std::string_view terminator, const std::string& what) {
    const std::size_t start = pos_;
    const std::size_t end = text_.find(terminator, pos_ + 2);
    if (end == std::string::npos)
      fail(start, "invalid XML: the file ends inside the " + what + " opened here (expected " +
                      std::string(terminator) + ")");
    pos_ = end + terminator.size();
  }

  /// <!DOCTYPE ...> with an optional [internal subset].
  void declaration() {
    const std::size_t start = pos_;
    int brackets = 0;
    for (pos_ += 2; pos_ < text_.size(); ++pos_) {
      const char c = text_[pos_];
      if (c == '[') ++brackets;
      if (c == ']') --brackets;
      if (c == '>' && brackets <= 0) {
        ++pos_;
        return;
      }
    }
    fail(start, "invalid XML: the file ends inside the declaration <! opened here (expected >)");
  }

  std::string name_at(std::size_t position) const {
    std::size_t end = position;
    while (end < text_.size() && is_name_char(text_[end])) ++end;
    return text_.substr(position, end - position);
  }

  /// Up to the tag's '>', outside quoted attribute values; true if it is "/>".
  bool skip_tag_body(std::size_t start) {
    char quote = 0;
    for (; pos_ < text_.size(); ++pos_) {
      const char c = text_[pos_];
      if (quote) {
        if (c == quote) quote = 0;
        if (c == '&') {
          reference();
          --pos_;
        }
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        ++pos_;
        return text_[pos_ - 2] == '/';
      } else if (c == '<') {
        break;
      }
    }
    fail(start, "invalid XML: the tag opened here is not closed with >");
  }

  void start_tag() {
    const std::size_t start = pos_;
    const std::string name = name_at(pos_ + 1);
    if (name.empty()) fail(start, "invalid XML: expected an element name after <");
    pos_ += 1 + name.size();
    if (skip_tag_body(start)) return;  // <empty/>
    if (open_.size() >= static_cast<std::size_t>(kMaxXmlDepth))
      fail(start, "invalid XML: elements nested deeper than " + std::to_string(kMaxXmlDepth) +
                      " levels (dyngen's limit; a URDF needs fewer than 10)");
    open_.push_back({name, start});
  }

  void end_tag() {
    const std::size_t start = pos_;
    const std::string name = name_at(pos_ + 2);
    pos_ += 2 + name.size();
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (pos_ >= text_.size() || text_[pos_] != '>')
      fail(start, "invalid XML: the end tag </" + name + " is not closed with >");
    ++pos_;
    if (open_.empty()) fail(start, "invalid XML: </" + name + "> closes no open element");
    if (open_.back().name != name)
      fail(start, "invalid XML: expected </" + open_.back().name + "> (opened at line " +
                      std::to_string(location(open_.back().position).line) + "), got </" + name +
                      ">");
    open_.pop_back();
  }

  /// &name; or &#digits; or &#xhex; (a character reference must name a Unicode code point).
  void reference() {
    const std::size_t start = pos_++;
    if (pos_ < text_.size() && text_[pos_] == '#') {
      ++pos_;
      const bool hex = pos_ < text_.size() && text_[pos_] == 'x';
      if (hex) ++pos_;
      unsigned long value = 0;
      std::size_t digits = 0;
      for (; pos_ < text_.size() && digits <= 8; ++pos_, ++digits) {
        const unsigned char c = static_cast<unsigned char>(text_[pos_]);
        if (hex ? !std::isxdigit(c) : !std::isdigit(c)) break;
        value = value * (hex ? 16 : 10) +
                static_cast<unsigned long>(std::isdigit(c) ? c - '0' : std::tolower(c) - 'a' + 10);
      }
      if (digits == 0 || digits > 8 || pos_ >= text_.size() || text_[pos_] != ';' || value == 0 ||
          value > 0x10FFFF)
        fail(start,
             "invalid XML: malformed character reference (expected &#digits; or "
             "&#xhex; naming a Unicode character)");
      ++pos_;
    }
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::vector<OpenElement> open_;
};

}  // namespace

void check_xml_structure(const std::string& text, const std::string& file) {
  XmlStructureScanner(text, file).run();
}

}  // namespace dyngen::model
