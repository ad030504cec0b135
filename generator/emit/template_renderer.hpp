// Fills {{key}} placeholders of a template from the generator's templates/ folder.
#pragma once

#include <map>
#include <string>

namespace dyngen::emit {

/// The folder holding the templates: $DYNGEN_TEMPLATE_DIR if set, else
/// <directory of the running executable>/../share/dyngen/templates (build tree and install tree
/// share that layout, so no build-machine path is compiled in).
std::string default_template_directory();

/// Reads `directory/file_name` and replaces every {{key}}. Throws std::runtime_error naming the
/// template for a missing file, an unknown placeholder or an unused value.
std::string render_template(const std::string& directory, const std::string& file_name,
                            const std::map<std::string, std::string>& values);

}  // namespace dyngen::emit
