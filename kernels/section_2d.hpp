// Two-dimensional (infinite-span) influence of uniform-pressure chordwise panels: the part of
// a strip's own influence that a section lift-slope factor (AVL CLAF) scales.
// Derivation and sources: docs/theory-claf.md.
//
// A strip's section at its control-point station is a row of 2-D panels [x1_j, x2_j] on a
// line, each with uniform lifting pressure dCp_j (dCp = (p_lower - p_upper)/q, as in
// panel_influence.hpp). The normalwash w/V at chordwise station x of unit dCp on panel j is
//   subsonic (M < 1, Prandtl-Glauert):  beta/(4 pi) ln(|x - x2_j| / |x - x1_j|)
//   supersonic (M > 1, Ackeret):        -B/4 for x1_j < x < x2_j, -B/8 at x = x1_j or x2_j,
//                                       0 elsewhere,
// beta = sqrt(1 - M^2), B = sqrt(M^2 - 1). These are the limits of the 3-D kernels of a panel
// of infinite span on its own plane (tests/kernels/test_section_2d.cpp checks both).
#pragma once
#include <cstddef>

namespace flexstab::kernels {

/// 2-D normalwash tile: a[i + j * ld] = w/V at station x[i] of unit dCp on panel j, which
/// runs from x1[j] to x1[j] + chord[j] (chord >= 0; a zero chord has no influence). Stations
/// on a subsonic panel's edge are singular (infinite); callers place them inside panels.
/// Throws std::domain_error for |M - 1| < 0.02 or M < 0 (as the 3-D kernels).
void normalwash_2d_tile(std::size_t points, const double* x, std::size_t panels, const double* x1,
                        const double* chord, double mach, double* a, std::size_t ld);

}  // namespace flexstab::kernels
