// The register-blocked tile product (kernels/tile_product.hpp) against its reference triple
// loop: every edge case of the 8 x 6 register block (rows and columns not multiples of it,
// depth 1), leading dimensions larger than the extents, accumulation into what c holds, and
// the rows shared over two OpenMP threads. Tolerance: 1e-14 of the sum of |a| |b| (the two
// sum in different orders, with and without FMA).
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <vector>

#include "kernels/tile_product.hpp"

using namespace flexstab;

namespace {

double value(std::size_t i, double s) { return std::sin(0.37 * static_cast<double>(i) + s); }

void check(std::size_t m, std::size_t w, std::size_t k) {
  const std::size_t lda = m + 3, ldb = w + 2, ldc = m + 1;
  std::vector<double> a(lda * w), b(ldb * k), c(ldc * k), ref(ldc * k), scale(ldc * k, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = value(i, 0.1);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = value(i, 1.7);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = ref[i] = value(i, 2.9);
  kernels::tile_product_accumulate(m, w, k, a.data(), lda, b.data(), ldb, c.data(), ldc);
  kernels::tile_product_accumulate_reference(m, w, k, a.data(), lda, b.data(), ldb, ref.data(), ldc);
  for (std::size_t q = 0; q < k; ++q)
    for (std::size_t r = 0; r < m; ++r) {
      double s = std::abs(ref[r + q * ldc]);
      for (std::size_t j = 0; j < w; ++j) s += std::abs(a[r + j * lda] * b[j + q * ldb]);
      ASSERT_NEAR(c[r + q * ldc], ref[r + q * ldc], 1e-14 * s) << m << " x " << w << " x " << k << " at " << r << ", " << q;
    }
  // Padding rows of c (beyond m) untouched.
  for (std::size_t q = 0; q < k; ++q) EXPECT_EQ(c[m + q * ldc], value(m + q * ldc, 2.9));
}

}  // namespace

TEST(TileProduct, EqualsTheTripleLoopForEveryEdgeOfTheRegisterBlock) {
  for (std::size_t m : {1, 7, 8, 9, 16, 23})
    for (std::size_t w : {1, 5, 64})
      for (std::size_t k : {1, 5, 6, 7, 13}) check(m, w, k);
}

TEST(TileProduct, EqualsTheTripleLoopWithRowsSharedOverTwoThreads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  check(128, 512, 30);  // the force-point velocities' shape: above the threading threshold
  check(61, 700, 7);
  omp_set_num_threads(before);
}

TEST(TileProduct, EmptyExtentsLeaveCAsItWas) {
  std::vector<double> c(4, 1.5);
  const double a = 2.0, b = 3.0;
  kernels::tile_product_accumulate(2, 0, 2, &a, 2, &b, 1, c.data(), 2);
  for (double x : c) EXPECT_EQ(x, 1.5);
}
