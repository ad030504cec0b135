#include "model/robot_loader.hpp"

#include <filesystem>

#include "model/source_file.hpp"

namespace dyngen::model {

bool is_urdf_file(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  return extension == ".urdf" || extension == ".xml";
}

RobotDescription load_robot_description(const std::string& path, const LoadOptions& options,
                                        const UrdfOptions& urdf, const std::string& overlay) {
  const std::string text = read_source_file(path);
  RobotDescription robot = is_urdf_file(path) ? parse_urdf_description(text, path, urdf)
                                              : parse_robot_description_yaml(text, path, options);
  if (!overlay.empty()) {
    const std::string overlay_text = read_source_file(overlay, "overlay");
    apply_overlay_yaml(overlay_text, overlay, robot);
    // The generated banner names both inputs, so either changing shows.
    robot.source_sha256 += ", overlay " + std::filesystem::path(overlay).filename().string() +
                           " sha256 " + sha256_hex(overlay_text);
  }
  return robot;
}

RobotModel load_robot(const std::string& path, const LoadOptions& options, const UrdfOptions& urdf,
                      const std::string& overlay) {
  return assemble_robot(load_robot_description(path, options, urdf, overlay));
}

}  // namespace dyngen::model
