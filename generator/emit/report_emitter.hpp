// The readable report (dyngen --report robot.md): every entry of J, B, C and g in closed form as
// Markdown with LaTeX math, in the notation of Siciliano et al., *Robotics* (c_{12}, s_{23} where
// angles add). Entries too long to read are summarized by their size; the generated header always
// has them all.
#pragma once

#include <string>

#include "emit/header_emitter.hpp"
#include "model/robot_model.hpp"

namespace dyngen::emit {

struct ReportOptions {
  bool symbolic_parameters = false;  ///< as EmitOptions::symbolic_parameters
  bool christoffel = false;          ///< also list the Christoffel symbols c_ijk
};

/// `base`: the base parameters if already computed for the header (else derived here).
/// `functions`: the header's functions, when it was generated in the same run: the report then
/// lists each one's operation count and the formulation chosen over the others.
std::string generate_report(const model::RobotModel& robot, const ReportOptions& options,
                            const StageObserver& on_stage,
                            const symbolic::BaseParameters* base = nullptr,
                            const std::vector<FunctionSummary>* functions = nullptr);

}  // namespace dyngen::emit
