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
  bool christoffel = false;  ///< also list the Christoffel symbols c_ijk
};

/// The report of `derivation`'s robot, reading the derivation the header was emitted from when
/// both are written (nothing is derived twice). `functions`: the header's functions, when it was
/// generated in the same run: the report then lists each one's operation count and the
/// formulation chosen over the others.
std::string generate_report(symbolic::Derivation& derivation, const ReportOptions& options,
                            const StageObserver& on_stage,
                            const std::vector<FunctionSummary>* functions = nullptr);

}  // namespace dyngen::emit
