// The reduced row echelon form of a matrix of exact rationals, by Gauss-Jordan elimination modulo
// word-size primes and rational reconstruction (the multi-modular method; von zur Gathen and
// Gerhard, *Modern Computer Algebra*, Sec. 5.10). The reduced form of a row space is unique, so
// this is the form an exact elimination gives, without the exact one's growing fractions: the
// base parameters of a 9-joint arm with general rotations spend seconds in those fractions' gcds.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace dyngen::symbolic {

/// The nonzero rows of the reduced row echelon form of `rows` (each of `columns` rational
/// numbers), in pivot order. nullopt when an entry is not a rational number (an irrational
/// constant of the geometry such as sqrt(2)), or when the reconstruction does not settle within
/// its prime budget: the caller then eliminates exactly. The result is confirmed against a prime
/// it was not built from; the caller checks it on fresh samples as it checks an exact one.
std::optional<std::vector<std::vector<GiNaC::ex>>> modular_reduced_echelon_form(
    const std::vector<std::vector<GiNaC::ex>>& rows, std::size_t columns);

}  // namespace dyngen::symbolic
