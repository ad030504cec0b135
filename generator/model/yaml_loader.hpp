// Reading and validating robot.yaml (format: docs/robot-format.md).
#pragma once

#include <string>

#include "model/angle_snap.hpp"
#include "model/chain_assembly.hpp"
#include "model/input_error.hpp"
#include "model/robot_model.hpp"

namespace dyngen::model {

struct LoadOptions {
  /// Lengths marked {value, symbol} stay symbols in the model (for --symbolic-params).
  bool length_symbols = false;
  /// Rounded angles within this many rad of a multiple of pi/12 are snapped to it, with a
  /// warning (model/angle_snap.hpp; 0: only printing noise below 1e-9 rad).
  double snap_tolerance = kDefaultSnapTolerance;
  /// The default of the file's physical_consistency key (docs/robot-format.md, "link"): false
  /// keeps every body as written, warning where one is not physical.
  bool physical_consistency = true;
};

/// Parses and validates a robot file. Throws InputError (file, line, column, field, expectation)
/// for anything malformed or physically impossible; never returns a partially valid model.
RobotModel load_robot_yaml(const std::string& path, const LoadOptions& options = {});

/// Same, from text already in memory; `display_name` is used in messages.
RobotModel parse_robot_yaml(const std::string& text, const std::string& display_name,
                            const LoadOptions& options = {});

/// The file as written (fixed joints not merged yet), for assemble_robot() or conversion.
RobotDescription parse_robot_description_yaml(const std::string& text,
                                              const std::string& display_name,
                                              const LoadOptions& options = {});

/// Adds an overlay file's motors, friction, limits, payload and gravity to `robot`
/// (docs/robot-format.md, "Overlay"); a joint the overlay names must be a moving joint of `robot`.
void apply_overlay_yaml(const std::string& text, const std::string& display_name,
                        RobotDescription& robot);

}  // namespace dyngen::model
