#include "flexstab/core/blas.hpp"

#include <stdexcept>

extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
                       const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
                       const double* beta, double* c, const int* ldc);

namespace flexstab::core {

void gemm_accumulate(const double* a, Eigen::Index m, Eigen::Index w, Eigen::Index lda,
                     const Eigen::Ref<const Eigen::MatrixXd>& b, Eigen::Ref<Eigen::MatrixXd> c, double alpha) {
  if (b.rows() != w || c.rows() != m || c.cols() != b.cols() || lda < m)
    throw std::invalid_argument("gemm_accumulate: shapes do not match");
  if (m == 0 || b.cols() == 0) return;
  if (w == 0) return;
  const int mm = static_cast<int>(m), nn = static_cast<int>(b.cols()), kk = static_cast<int>(w);
  const int la = static_cast<int>(lda), lb = static_cast<int>(b.outerStride()), lc = static_cast<int>(c.outerStride());
  const double beta = 1.0;
  const char t = 'N';
  dgemm_(&t, &t, &mm, &nn, &kk, &alpha, a, &la, b.data(), &lb, &beta, c.data(), &lc);
}

}  // namespace flexstab::core
