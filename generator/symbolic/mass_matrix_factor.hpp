// The inertia matrix factored as B = L^T D L, L unit lower triangular and D diagonal (Featherstone,
// *Rigid Body Dynamics Algorithms*, Sec. 6.5, the "LTDL" factorisation), as straight-line code
// appended to the program that computes B: what forward dynamics, B^-1 and the derivatives of
// forward dynamics are built on.
//
// Eliminating from the last coordinate up, in an order where every joint comes after its
// parent, creates no fill-in: L_ij is non-zero only where joint j moves joint i's link, the zero
// pattern of a tree's B. The elimination is done on the exact entries, so any zero of B, a tree's
// or another (a coupled robot's reduced B), is never multiplied nor subtracted.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

struct MassMatrixFactor {
  int n = 0;
  std::vector<GiNaC::ex> l;          ///< n x n row-major: unit diagonal, zero above it
  std::vector<GiNaC::ex> d;          ///< the diagonal of D
  std::vector<GiNaC::ex> inverse_d;  ///< 1 / d_k, one division each
};

/// The factor of the symmetric n x n matrix `b` (row-major; only the lower triangle is read),
/// its operations defined as temporaries of `program`.
MassMatrixFactor factor_mass_matrix(StraightLineProgram& program, const std::vector<GiNaC::ex>& b,
                                    int n);

/// x = B^-1 r: L^T y = r, then z = D^-1 y, then L x = z.
std::vector<GiNaC::ex> solve_with_factor(StraightLineProgram& program, const MassMatrixFactor& f,
                                         std::vector<GiNaC::ex> r);

/// B^-1 = L^-1 D^-1 L^-T (n x n row-major, both triangles).
std::vector<GiNaC::ex> inverse_from_factor(StraightLineProgram& program, const MassMatrixFactor& f);

}  // namespace dyngen::symbolic
