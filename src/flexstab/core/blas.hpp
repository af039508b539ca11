// Dense local products through the BLAS the project links (OpenBLAS: AVX2/AVX-512 kernels
// picked at run time), for the products inside assembly-like loops: Eigen's own product is
// compiled for the portable baseline (SSE2) and measured ~4 x slower there (perf of the
// transport's force-point velocities, 2026-12-25).
#pragma once
#include <Eigen/Dense>

namespace flexstab::core {

/// c += alpha a b, a column-major m x w with leading dimension lda (a raw tile, as the
/// kernels write them); b (w x k) and c (m x k) any column-major blocks.
void gemm_accumulate(const double* a, Eigen::Index m, Eigen::Index w, Eigen::Index lda,
                     const Eigen::Ref<const Eigen::MatrixXd>& b, Eigen::Ref<Eigen::MatrixXd> c, double alpha = 1.0);

}  // namespace flexstab::core
