// The optional Eigen adaptor (`dyngen --eigen`): <name>_eigen.hpp, which includes the generated
// header and gives every function fixed-size Eigen signatures for host code,
//   Eigen::Matrix<double, 7, 7, Eigen::RowMajor> B = panda::eigen::mass_matrix(q);
// Matrices are row-major, as the arrays the generated code fills, so each call writes straight
// into the returned object; vectors are ordinary column vectors.
#pragma once

#include <string>

#include "emit/header_emitter.hpp"
#include "model/robot_model.hpp"

namespace dyngen::emit {

/// The adaptor's text for `header` (generated for `robot` in the same run, named `file_name`).
std::string generate_eigen_adaptor(const model::RobotModel& robot, const EmitOptions& options,
                                   const GeneratedHeader& header);

/// "<name>_eigen.hpp".
std::string eigen_adaptor_file_name(const model::RobotModel& robot);

}  // namespace dyngen::emit
