// Common-subexpression elimination of products over a whole straight-line program: a product of
// two factors (symbols, temporaries, or products found earlier) that occurs in several terms of
// the program's assignments and outputs is computed once as a new temporary u0, u1, ... and the
// terms use it. Greedy, most frequent pair first (each occurrence beyond the first saves one
// multiplication), as in the pairwise CSE of classic compilers; sums are left as they are.
//
// The programs the recursions build already name their shared intermediates, so this mostly pays
// where outputs are long polynomials over them: the Coriolis matrix's Christoffel sums, the
// regressor's columns, B's entries.
//
// Deterministic: factors are numbered by first appearance in program order and ties go to the
// smallest pair, so the same program always gives the same temporaries in the same order.
#pragma once

#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// The same values, with repeated products named. Each new temporary is defined right after the
/// last of its two factors, so it reads only what is already computed. Expressions that are not
/// sums of monomials (a division, a function call, a product of sums) are kept unchanged.
StraightLineProgram share_common_products(const StraightLineProgram& program);

}  // namespace dyngen::symbolic
