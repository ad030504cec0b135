// The trigonometric normal form: expand, then rewrite every c_i^k (k >= 2) as
// c_i^(k mod 2) (1 - s_i^2)^(k div 2). Two polynomials in s_i, c_i are equal as functions of q
// exactly when their normal forms are identical, so exact zeros come out as 0.
#pragma once

#include <ginac/ginac.h>

#include "symbolic/joint_symbols.hpp"

namespace dyngen::symbolic {

GiNaC::ex trig_reduce(const GiNaC::ex& expr, const SymbolTable& symbols);

}  // namespace dyngen::symbolic
