// Tests of the 2-D section influence (kernels/section_2d.hpp), the part of a strip's own
// influence that CLAF scales: against the closed forms of 2-D thin-airfoil theory (uniform
// vortex sheet, Prandtl-Glauert; Ackeret) and against the 3-D kernels of a panel of very
// large span on its own plane (docs/theory-claf.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "kernels/panel_influence.hpp"
#include "kernels/section_2d.hpp"

namespace fk = flexstab::kernels;

namespace {

// 3-D normalwash (n = +z) at (x, 0, 0) of unit dCp on the flat panel [x1, x1 + c] x [-b/2, b/2].
double wide_panel_w(double x, double x1, double c, double span, double mach) {
  const double xa = x1, ya = -0.5 * span, za = 0.0, xb = x1, yb = 0.5 * span, zb = 0.0;
  const fk::Panels p{1, &xa, &ya, &za, &c, &xb, &yb, &zb, &c};
  const double px = x, py = 0.0, pz = 0.0, nx = 0.0, ny = 0.0, nz = 1.0;
  double w = NAN;
  fk::normalwash_tile(p, {1, &px, &py, &pz}, {1, &nx, &ny, &nz}, mach, {0, 1, 0, 1}, &w, 1);
  return w;
}

double one_2d(double x, double x1, double c, double mach) {
  double w = NAN;
  fk::normalwash_2d_tile(1, &x, 1, &x1, &c, mach, &w, 1);
  return w;
}

}  // namespace

// Source: uniform vortex sheet gamma = V dCp / 2 on [x1, x2] (thin-airfoil theory; Katz &
// Plotkin, Low-Speed Aerodynamics, sec. 5.2; Prandtl-Glauert multiplies w by beta):
// w/V = beta/(4 pi) ln(|x - x2| / |x - x1|), on and off the panel (hand-evaluated logs).
TEST(Section2d, SubsonicUniformSheetDownwashIsTheLogOfTheEdgeDistances) {
  const double beta6 = std::sqrt(1.0 - 0.36);
  // x = 0.25 on [0, 1]: ln(0.75/0.25) = ln 3; x = 1.5: ln(0.5/1.5) = -ln 3; x = -1: ln(2/1).
  EXPECT_NEAR(one_2d(0.25, 0.0, 1.0, 0.0), std::log(3.0) / (4 * std::numbers::pi), 1e-15);
  EXPECT_NEAR(one_2d(1.5, 0.0, 1.0, 0.0), -std::log(3.0) / (4 * std::numbers::pi), 1e-15);
  EXPECT_NEAR(one_2d(-1.0, 0.0, 1.0, 0.6), beta6 * std::log(2.0) / (4 * std::numbers::pi), 1e-15);
  EXPECT_EQ(one_2d(0.5, 0.0, 0.0, 0.6), 0.0);  // zero chord: no sheet
}

// Source: Ackeret (Ashley & Landahl 1965, sec. 8-1): w/V = -B dCp / 4 on the loaded chord,
// 0 ahead of and behind it (the disturbance leaves the plane along the Mach lines).
TEST(Section2d, SupersonicDownwashIsLocal) {
  const double B = std::sqrt(3.0);
  EXPECT_NEAR(one_2d(0.5, 0.0, 1.0, 2.0), -B / 4, 1e-15);
  EXPECT_EQ(one_2d(1.5, 0.0, 1.0, 2.0), 0.0);
  EXPECT_EQ(one_2d(-0.5, 0.0, 1.0, 2.0), 0.0);
  EXPECT_THROW(one_2d(0.5, 0.0, 1.0, 1.01), std::domain_error);
}

// Source: the 3-D kernels on a panel 1e5 chords wide reproduce the 2-D flow at midspan up to
// the two tip vortices, -K c / (pi b) = -c / (2 pi b) per unit dCp (subsonic; theory-
// subsonic-kernel.md (S16)), 1.6e-6 here; supersonic: exactly (no tip cone reaches
// midspan). Tolerance 2e-6 (subsonic), 1e-12 (supersonic). Stations inside, ahead of and
// behind the panel, as the AIC uses them for the panels of one strip.
TEST(Section2d, EqualsTheThreeDimensionalKernelOfAVeryWidePanel) {
  const double span = 1e5, x1 = 0.3, c = 0.7;
  for (double mach : {0.0, 0.5, 1.5, 2.5}) {
    for (double x : {0.3 + 0.05, 0.3 + 0.85 * 0.7, 0.3 + 0.95 * 0.7, -0.4, 1.6}) {
      const double w3 = wide_panel_w(x, x1, c, span, mach);
      const double w2 = one_2d(x, x1, c, mach);
      if (mach < 1.0)
        EXPECT_NEAR(w2, w3, 2e-6) << "M=" << mach << " x=" << x;
      else
        EXPECT_NEAR(w2, w3, 1e-12) << "M=" << mach << " x=" << x;
    }
  }
}

// Source: header contract (column-major tile a[i + j ld], one entry per station and panel).
TEST(Section2d, TileIsColumnMajorWithLeadingDimension) {
  const std::vector<double> x{0.1, 0.6, 0.9}, x1{0.0, 0.5}, c{0.5, 0.5};
  std::vector<double> a(4 * 2, -9.0);
  fk::normalwash_2d_tile(3, x.data(), 2, x1.data(), c.data(), 0.3, a.data(), 4);
  for (std::size_t j = 0; j < 2; ++j) {
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(a[i + 4 * j], one_2d(x[i], x1[j], c[j], 0.3));
    EXPECT_EQ(a[3 + 4 * j], -9.0);
  }
}
