// The product of a kernel tile (a raw column-major array, as the kernels write them) with
// Eigen columns, inside assembly-like loops that alternate it with the OpenMP kernels: the
// Eigen-facing side of kernels/tile_product.hpp. Not through OpenBLAS: its pthread pool
// spins after each call and takes the cores from the next kernel tile (measured 2026-12-25,
// 2 threads: the transport's force-point velocities 11.5 s with dgemm_ per tile, 3.8 s
// with Eigen's product, 2.27 s with kernels/tile_product).
#pragma once
#include <Eigen/Dense>

namespace flexstab::core {

/// c += a b, a column-major m x w with leading dimension lda (a raw tile, as the kernels
/// write them); b (w x k) and c (m x k) any column-major blocks.
void gemm_accumulate(const double* a, Eigen::Index m, Eigen::Index w, Eigen::Index lda,
                     const Eigen::Ref<const Eigen::MatrixXd>& b, Eigen::Ref<Eigen::MatrixXd> c);

}  // namespace flexstab::core
