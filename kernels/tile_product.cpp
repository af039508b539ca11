#include "kernels/tile_product.hpp"

#include "kernels/simd_dispatch.hpp"

#include <omp.h>

#include <algorithm>

namespace flexstab::kernels {
namespace {

constexpr std::size_t kR = 8, kC = 6;  // the register block of c: rows x columns

// A full kR x kC block of c over the whole depth: kC accumulators of kR lanes (AVX-512: one
// register each; AVX2: two), one column of a loaded and kC entries of b broadcast per step.
inline void block_full(std::size_t w, const double* a, std::size_t lda, const double* b, std::size_t ldb, double* c,
                       std::size_t ldc) {
  double acc[kC][kR] = {};
  for (std::size_t j = 0; j < w; ++j) {
    const double* aj = a + j * lda;
    for (std::size_t q = 0; q < kC; ++q) {
      const double bq = b[j + q * ldb];
#pragma omp simd
      for (std::size_t r = 0; r < kR; ++r) acc[q][r] += aj[r] * bq;
    }
  }
  for (std::size_t q = 0; q < kC; ++q)
#pragma omp simd
    for (std::size_t r = 0; r < kR; ++r) c[r + q * ldc] += acc[q][r];
}

// Any smaller block (the edges): mr <= kR rows, mc <= kC columns.
inline void block_edge(std::size_t mr, std::size_t mc, std::size_t w, const double* a, std::size_t lda,
                       const double* b, std::size_t ldb, double* c, std::size_t ldc) {
  double acc[kC][kR] = {};
  for (std::size_t j = 0; j < w; ++j) {
    const double* aj = a + j * lda;
    for (std::size_t q = 0; q < mc; ++q) {
      const double bq = b[j + q * ldb];
      for (std::size_t r = 0; r < mr; ++r) acc[q][r] += aj[r] * bq;
    }
  }
  for (std::size_t q = 0; q < mc; ++q)
    for (std::size_t r = 0; r < mr; ++r) c[r + q * ldc] += acc[q][r];
}

#define FLEXSTAB_TILE_PRODUCT_ARGS                                                                          \
  std::size_t m, std::size_t w, std::size_t k, const double *a, std::size_t lda, const double *b,           \
      std::size_t ldb, double *c, std::size_t ldc
#define FLEXSTAB_TILE_PRODUCT_BODY                                                                          \
  {                                                                                                         \
    for (std::size_t q0 = 0; q0 < k; q0 += kC) {                                                            \
      const std::size_t mc = k - q0 < kC ? k - q0 : kC;                                                     \
      for (std::size_t r0 = 0; r0 < m; r0 += kR) {                                                          \
        const std::size_t mr = m - r0 < kR ? m - r0 : kR;                                                   \
        if (mr == kR && mc == kC)                                                                           \
          block_full(w, a + r0, lda, b + q0 * ldb, ldb, c + r0 + q0 * ldc, ldc);                            \
        else                                                                                                \
          block_edge(mr, mc, w, a + r0, lda, b + q0 * ldb, ldb, c + r0 + q0 * ldc, ldc);                    \
      }                                                                                                     \
    }                                                                                                       \
  }

void tile_product_base(FLEXSTAB_TILE_PRODUCT_ARGS) FLEXSTAB_TILE_PRODUCT_BODY
#ifdef FLEXSTAB_X86_DISPATCH
__attribute__((target("avx2,fma"), flatten)) void tile_product_avx2(FLEXSTAB_TILE_PRODUCT_ARGS)
    FLEXSTAB_TILE_PRODUCT_BODY
__attribute__((target("avx512f,avx512dq,avx512vl,avx2,fma"), flatten)) void tile_product_avx512(
    FLEXSTAB_TILE_PRODUCT_ARGS) FLEXSTAB_TILE_PRODUCT_BODY
#endif

using ProductFn = void (*)(FLEXSTAB_TILE_PRODUCT_ARGS);

}  // namespace

void tile_product_accumulate(std::size_t m, std::size_t w, std::size_t k, const double* a, std::size_t lda,
                             const double* b, std::size_t ldb, double* c, std::size_t ldc) {
  static const ProductFn product = FLEXSTAB_SIMD_PICK(tile_product);
  if (m == 0 || w == 0 || k == 0) return;
  // Rows over the OpenMP team in whole register blocks (the kernels' team, idle meanwhile).
  const std::size_t blocks = (m + kR - 1) / kR;
#pragma omp parallel if (m * w * k >= 65536 && blocks > 1)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t r0 = blocks * t / nt * kR, r1 = std::min(m, blocks * (t + 1) / nt * kR);
    if (r1 > r0) product(r1 - r0, w, k, a + r0, lda, b, ldb, c + r0, ldc);
  }
}

void tile_product_accumulate_reference(std::size_t m, std::size_t w, std::size_t k, const double* a,
                                       std::size_t lda, const double* b, std::size_t ldb, double* c,
                                       std::size_t ldc) {
  for (std::size_t q = 0; q < k; ++q)
    for (std::size_t r = 0; r < m; ++r) {
      double s = 0.0;
      for (std::size_t j = 0; j < w; ++j) s += a[r + j * lda] * b[j + q * ldb];
      c[r + q * ldc] += s;
    }
}

}  // namespace flexstab::kernels
