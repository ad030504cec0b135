#include "emit/template_renderer.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace dyngen::emit {

std::string default_template_directory() {
  if (const char* dir = std::getenv("DYNGEN_TEMPLATE_DIR"); dir != nullptr && *dir != '\0')
    return dir;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "templates";
  return (exe.parent_path().parent_path() / "share" / "dyngen" / "templates").string();
}

std::string render_template(const std::string& directory, const std::string& file_name,
                            const std::map<std::string, std::string>& values) {
  const std::filesystem::path path = std::filesystem::path(directory) / file_name;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read template " + path.string() +
                             " (set DYNGEN_TEMPLATE_DIR or pass --templates)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  std::string out;
  std::set<std::string> used;
  size_t pos = 0;
  while (true) {
    const size_t open = text.find("{{", pos);
    if (open == std::string::npos) break;
    const size_t close = text.find("}}", open);
    if (close == std::string::npos)
      throw std::runtime_error(path.string() + ": unterminated placeholder");
    const std::string key = text.substr(open + 2, close - open - 2);
    const auto found = values.find(key);
    if (found == values.end())
      throw std::runtime_error(path.string() + ": unknown placeholder {{" + key + "}}");
    out.append(text, pos, open - pos);
    out += found->second;
    used.insert(key);
    pos = close + 2;
  }
  out.append(text, pos, std::string::npos);
  for (const auto& [key, value] : values)
    if (!used.count(key))
      throw std::runtime_error(path.string() + ": value for {{" + key + "}} is never used");
  return out;
}

}  // namespace dyngen::emit
