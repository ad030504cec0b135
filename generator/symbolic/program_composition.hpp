// One straight-line program built from others: forward dynamics' derivatives need the forward
// dynamics' qdd as the input of the inverse dynamics' derivatives, in one body. Each program
// names its temporaries t0, t1, ... from 0, so they are renamed on the way in.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// Appends `from`'s assignments to `into` under `into`'s own fresh names, with `inputs`
/// substituted for some of `from`'s input symbols (qdd by computed accelerations, say), and
/// returns `from`'s outputs in `into`'s names. Through StraightLineProgram::define, an
/// expression `into` already names (the same link rotation in both) is not computed twice.
std::vector<GiNaC::ex> append_program(StraightLineProgram& into, const StraightLineProgram& from,
                                      const GiNaC::exmap& inputs = {});

}  // namespace dyngen::symbolic
