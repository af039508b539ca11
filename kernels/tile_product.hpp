// The product of a kernel tile with columns of panel strengths, accumulated:
//   c (m x k) += a (m x w) b (w x k), all column-major with their leading dimensions,
// for the skinny products (k ~ 10-40 pressure columns) that follow each tile of the
// force-point velocities and of the Mach derivative. Register-blocked (8 rows x 6 columns
// of c held over the whole depth w) and compiled per instruction set like the kernels
// (kernels/simd_dispatch.hpp); rows shared over the OpenMP team, for loops that alternate it
// with the OpenMP kernels (OpenBLAS's thread pool spins between calls and takes their cores).
#pragma once
#include <cstddef>

namespace flexstab::kernels {

void tile_product_accumulate(std::size_t m, std::size_t w, std::size_t k, const double* a, std::size_t lda,
                             const double* b, std::size_t ldb, double* c, std::size_t ldc);

/// Reference: the plain triple loop, for the tests.
void tile_product_accumulate_reference(std::size_t m, std::size_t w, std::size_t k, const double* a,
                                       std::size_t lda, const double* b, std::size_t ldb, double* c,
                                       std::size_t ldc);

}  // namespace flexstab::kernels
