#include "flexstab/core/tile_products.hpp"

#include <stdexcept>

#include "kernels/tile_product.hpp"

namespace flexstab::core {

void gemm_accumulate(const double* a, Eigen::Index m, Eigen::Index w, Eigen::Index lda,
                     const Eigen::Ref<const Eigen::MatrixXd>& b, Eigen::Ref<Eigen::MatrixXd> c) {
  if (b.rows() != w || c.rows() != m || c.cols() != b.cols() || lda < m)
    throw std::invalid_argument("gemm_accumulate: shapes do not match");
  if (m == 0 || w == 0 || b.cols() == 0) return;
  kernels::tile_product_accumulate(static_cast<std::size_t>(m), static_cast<std::size_t>(w),
                                   static_cast<std::size_t>(b.cols()), a, static_cast<std::size_t>(lda), b.data(),
                                   static_cast<std::size_t>(b.outerStride()), c.data(),
                                   static_cast<std::size_t>(c.outerStride()));
}

}  // namespace flexstab::core
