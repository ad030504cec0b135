// Explicit instantiations (`dyngen --instantiate float,double`, dyngen_add_model's SCALAR): the
// generated templates compiled once, in a library, instead of in every file that calls them.
//   <name>_instances.hpp  includes <name>.hpp and declares each instantiation `extern template`,
//                         so that including it compiles none of the model's code;
//   <name>_instances.cpp  defines them (the one translation unit that compiles the model).
// Both are valid C++11, like the header.
#pragma once

#include <string>
#include <vector>

#include "emit/header_emitter.hpp"
#include "model/robot_model.hpp"

namespace dyngen::emit {

struct InstantiationFiles {
  std::string header_name, header_text;  ///< <name>_instances.hpp
  std::string source_name, source_text;  ///< <name>_instances.cpp
};

/// The instantiations of every function of `header` (generated for `robot` under `options` in
/// the same run) for each type in `scalars` (C++ type names such as float, double).
InstantiationFiles generate_instantiations(const model::RobotModel& robot,
                                           const EmitOptions& options,
                                           const GeneratedHeader& header,
                                           const std::vector<std::string>& scalars);

}  // namespace dyngen::emit
