// Tests of the subsonic constant-pressure panel kernel (kernels/subsonic_panel.cpp) against
// its reference (kernels/subsonic_panel_reference.cpp) and against exact results of linear
// theory. Equation numbers (S..) refer to docs/theory-subsonic-kernel.md.
//
// Units: every velocity is perturbation velocity / V per unit dCp, so the doublet slope is
// K/V = dCp/2 = 1/2 (theory doc, (S1)).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/panel_influence.hpp"

namespace flexstab::kernels::detail {
// Defined in kernels/subsonic_panel_reference.cpp: the reference at a chosen resolution.
void velocity_tile_subsonic_reference_lattice(const Panels& panels, const Points& points,
                                              double mach, Block block, VelocityTile out,
                                              std::size_t n_span, std::size_t n_chord);
}  // namespace flexstab::kernels::detail

namespace {

using flexstab::kernels::Block;
using flexstab::kernels::Panels;
using flexstab::kernels::Points;
using flexstab::kernels::VelocityTile;
using Vec = std::array<double, 3>;
constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

struct PanelSpec {
  double xa, ya, za, ca, xb, yb, zb, cb;
};

// Owns structure-of-arrays storage for a set of panels or points and hands out views.
struct PanelSet {
  std::vector<double> xa, ya, za, ca, xb, yb, zb, cb;
  explicit PanelSet(const std::vector<PanelSpec>& specs) {
    for (const auto& s : specs) {
      xa.push_back(s.xa); ya.push_back(s.ya); za.push_back(s.za); ca.push_back(s.ca);
      xb.push_back(s.xb); yb.push_back(s.yb); zb.push_back(s.zb); cb.push_back(s.cb);
    }
  }
  Panels view() const {
    return {xa.size(), xa.data(), ya.data(), za.data(), ca.data(),
            xb.data(), yb.data(), zb.data(), cb.data()};
  }
};

struct PointSet {
  std::vector<double> x, y, z;
  explicit PointSet(const std::vector<Vec>& pts) {
    for (const auto& p : pts) { x.push_back(p[0]); y.push_back(p[1]); z.push_back(p[2]); }
  }
  Points view() const { return {x.size(), x.data(), y.data(), z.data()}; }
};

struct Field {
  std::vector<Vec> vel;  // one per point
};

enum class Kernel { Fast, Reference };

Field evaluate(Kernel which, const PanelSpec& panel, const std::vector<Vec>& pts, double mach) {
  const PanelSet ps({panel});
  const PointSet qs(pts);
  const std::size_t n = pts.size();
  std::vector<double> u(n), v(n), w(n);
  const VelocityTile tile{u.data(), v.data(), w.data(), n};
  const Block block{0, n, 0, 1};
  if (which == Kernel::Fast)
    flexstab::kernels::velocity_tile_subsonic(ps.view(), qs.view(), mach, block, tile);
  else
    flexstab::kernels::velocity_tile_subsonic_reference(ps.view(), qs.view(), mach, block, tile);
  Field f;
  for (std::size_t i = 0; i < n; ++i) f.vel.push_back({u[i], v[i], w[i]});
  return f;
}

Field reference_at(const PanelSpec& panel, const std::vector<Vec>& pts, double mach,
                   std::size_t n_span, std::size_t n_chord) {
  const PanelSet ps({panel});
  const PointSet qs(pts);
  const std::size_t n = pts.size();
  std::vector<double> u(n), v(n), w(n);
  flexstab::kernels::detail::velocity_tile_subsonic_reference_lattice(
      ps.view(), qs.view(), mach, {0, n, 0, 1}, {u.data(), v.data(), w.data(), n}, n_span, n_chord);
  Field f;
  for (std::size_t i = 0; i < n; ++i) f.vel.push_back({u[i], v[i], w[i]});
  return f;
}

Vec fast_at(const PanelSpec& panel, const Vec& p, double mach) {
  return evaluate(Kernel::Fast, panel, {p}, mach).vel[0];
}

double max_abs_diff(const Field& a, const Field& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.vel.size(); ++i)
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(a.vel[i][c] - b.vel[i][c]));
  return e;
}

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

double max_abs(const Field& a) {
  double e = 0.0;
  for (const auto& v : a.vel)
    for (double c : v) e = std::max(e, std::abs(c));
  return e;
}

// Panel frame as the header defines it: e_s from a to b, n = (0, -(zb-za), yb-ya)/|.|.
struct Frame {
  Vec origin, es, n;
  double span;
};
Frame frame_of(const PanelSpec& p) {
  const double dy = p.yb - p.ya, dz = p.zb - p.za, L = std::hypot(dy, dz);
  return {{p.xa, p.ya, p.za}, {0.0, dy / L, dz / L}, {0.0, -dz / L, dy / L}, L};
}
// Global point from panel-local (xi along x from side a's LE point, eta along e_s, zeta along n).
Vec local_to_global(const Frame& f, double xi, double eta, double zeta) {
  return {f.origin[0] + xi, f.origin[1] + eta * f.es[1] + zeta * f.n[1],
          f.origin[2] + eta * f.es[2] + zeta * f.n[2]};
}
// Velocity components along (x, e_s, n).
Vec to_local(const Frame& f, const Vec& v) {
  return {v[0], v[1] * f.es[1] + v[2] * f.es[2], v[1] * f.n[1] + v[2] * f.n[2]};
}

// Deterministic uniform numbers in [0, 1) (own LCG: std distributions are not portable).
struct Lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

// Points around the panel, at least `clearance` * (panel size) off its plane: where the
// reference lattice converges (its trailing legs lie in the plane).
std::vector<Vec> cloud_around(const PanelSpec& p, std::size_t n, double clearance, std::uint64_t seed) {
  const Frame f = frame_of(p);
  const double c = std::max(p.ca, p.cb), xmin = std::min(0.0, p.xb - p.xa);
  const double size = std::max(c, f.span);
  Lcg rng{seed};
  std::vector<Vec> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = xmin - 1.5 * size + 5.0 * size * rng.next();
    const double eta = -1.0 * size + (f.span + 2.0 * size) * rng.next();
    const double mag = clearance * size + 1.2 * size * rng.next();
    const double zeta = rng.next() < 0.5 ? -mag : mag;
    pts.push_back(local_to_global(f, xi, eta, zeta));
  }
  return pts;
}

// Panel shapes used throughout (a = side at the smaller spanwise coordinate unless noted).
const PanelSpec kRectangular{0.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 1.0};
const PanelSpec kSwept45{0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0};             // LE = TE sweep 45 deg
const PanelSpec kTaperedSwept{0.0, 0.0, 0.0, 1.5, 0.8, 1.2, 0.0, 0.6};        // LE 33.7, TE -4.8 deg
const PanelSpec kDihedral30{0.2, 0.5, 0.1, 1.2, 0.7, 0.5 + 1.5 * 0.8660254037844386,
                            0.1 + 1.5 * 0.5, 0.7};                             // tapered, swept, 30 deg
const PanelSpec kVerticalFin{0.0, 0.0, 0.0, 1.4, 0.9, 0.0, 1.3, 0.6};         // n = -y
const PanelSpec kReversed{0.0, 1.0, 0.0, 0.8, 0.3, -0.5, 0.0, 1.1};           // a on the right: n = -z
const PanelSpec kForwardSwept{0.0, 0.0, 0.0, 1.0, -0.7, 1.0, 0.0, 0.3};       // LE -35 deg, taper 0.3
const PanelSpec kHighlySwept{0.0, 0.0, 0.0, 0.5, 3.0, 0.6, 0.0, 0.4};         // LE sweep 78.7 deg

struct NamedPanel {
  const char* name;
  PanelSpec panel;
};
const std::vector<NamedPanel> kShapes{{"rectangular", kRectangular}, {"swept45", kSwept45},
                                      {"tapered_swept", kTaperedSwept}, {"dihedral30", kDihedral30},
                                      {"vertical_fin", kVerticalFin}, {"reversed", kReversed},
                                      {"forward_swept", kForwardSwept}, {"highly_swept", kHighlySwept}};

// ---------------------------------------------------------------------------------------
// 1. Fast kernel against the independent horseshoe-lattice reference.
// ---------------------------------------------------------------------------------------

// Source: reference lattice (horseshoe superposition, theory doc "Reference", (R1)-(R3)).
// Tolerance: the reference's own discretization error at 400 strips, measured by
// ReferenceConvergesQuadraticallyToFastKernel below (~ 1.5e-6 peak-relative at 0.3 panel sizes),
// with a factor ~3 margin: 5e-6 of the cloud's peak velocity.
TEST(SubsonicPanel, FastMatchesReferenceAtOffPanelCloudForAllShapesAndMach) {
  for (const auto& shape : kShapes) {
    for (double mach : {0.0, 0.6}) {
      // Arrange
      const auto pts = cloud_around(shape.panel, 40, 0.3, 12345);
      // Act
      const Field fast = evaluate(Kernel::Fast, shape.panel, pts, mach);
      const Field ref = evaluate(Kernel::Reference, shape.panel, pts, mach);
      // Assert
      const double scale = max_abs(ref);
      EXPECT_GT(scale, 1e-3) << shape.name;
      const double rel = max_abs_diff(fast, ref) / scale;
      RecordProperty(std::string("rel_err_") + shape.name + (mach > 0 ? "_M0.6" : "_M0"), sci(rel));
      EXPECT_LE(rel, 5e-6) << shape.name << " M=" << mach;
    }
  }
}

// Source: for constant chord (ca = cb) the horseshoe superposition of the reference is exact
// in the spanwise direction even with one strip (mu' = K' c t is matched exactly), leaving
// only the chordwise Gauss rule, which is spectrally accurate away from the sheet. So the two
// must agree to rounding: this checks the fast kernel's closed forms to ~1e-12, including
// the far field where its edge terms cancel (relative loss ~ eps R / c by construction).
TEST(SubsonicPanel, FastMatchesReferenceToRoundingForUntaperedPanelsNearAndFar) {
  const PanelSpec untapered_dihedral{0.3, 0.2, 0.1, 1.0, 1.3, 1.2, 0.7, 1.0};
  for (const PanelSpec& panel : {kSwept45, untapered_dihedral}) {
    for (double mach : {0.0, 0.6}) {
      for (double R : {1.0, 10.0, 100.0, 1000.0}) {
        // Arrange: points on a sphere of radius R about the panel (off the wake plane).
        std::vector<Vec> pts;
        Lcg rng{static_cast<std::uint64_t>(R * 1000)};
        while (pts.size() < 20) {
          const Vec d{2 * rng.next() - 1, 2 * rng.next() - 1, 2 * rng.next() - 1};
          const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
          if (n > 1 || n < 0.2 || std::abs(d[2]) < 0.3 * n) continue;
          pts.push_back({0.8 + (0.6 + R) * d[0] / n, 0.7 + (0.6 + R) * d[1] / n, 0.4 + (0.6 + R) * d[2] / n});
        }
        // Act
        const Field fast = evaluate(Kernel::Fast, panel, pts, mach);
        const Field ref = reference_at(panel, pts, mach, 1, 48);
        // Assert: per point, relative to that point's velocity magnitude.
        for (std::size_t i = 0; i < pts.size(); ++i) {
          const double mag = std::sqrt(ref.vel[i][0] * ref.vel[i][0] + ref.vel[i][1] * ref.vel[i][1] +
                                       ref.vel[i][2] * ref.vel[i][2]);
          for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(fast.vel[i][k], ref.vel[i][k], 1e-11 * mag) << "R=" << R << " i=" << i;
        }
      }
    }
  }
}

// Source: midpoint-rule error theory for the spanwise strips (O(n_span^-2)), theory doc
// "Reference". Proves that the reference converges and that its limit is the fast kernel:
// successive halvings of the strip width reduce the difference by ~4 (accepted 3..5).
TEST(SubsonicPanel, ReferenceConvergesQuadraticallyToFastKernel) {
  for (const auto& panel : {kTaperedSwept, kDihedral30}) {
    // Arrange
    const auto pts = cloud_around(panel, 12, 0.3, 777);
    const Field fast = evaluate(Kernel::Fast, panel, pts, 0.6);
    const double scale = max_abs(fast);
    // Act
    std::vector<double> err;
    for (std::size_t n_span : {25, 50, 100, 200, 400})
      err.push_back(max_abs_diff(reference_at(panel, pts, 0.6, n_span, 32), fast) / scale);
    for (std::size_t k = 0; k < err.size(); ++k)
      RecordProperty("rel_err_nspan_" + std::to_string(25 << k) + (panel.za == 0 ? "_tapered" : "_dihedral"), sci(err[k]));
    // Assert
    for (std::size_t k = 0; k + 1 < err.size(); ++k) {
      const double ratio = err[k] / err[k + 1];
      EXPECT_GT(ratio, 3.0) << "k=" << k << " err=" << err[k] << " -> " << err[k + 1];
      EXPECT_LT(ratio, 5.0) << "k=" << k << " err=" << err[k] << " -> " << err[k + 1];
    }
    EXPECT_LT(err.back(), 2e-6);  // the default reference resolution (400 strips)
    // The chordwise Gauss rule is converged: 32 vs 64 points differ far below that.
    EXPECT_LT(max_abs_diff(reference_at(panel, pts, 0.6, 50, 32), reference_at(panel, pts, 0.6, 50, 64)),
              1e-9 * scale);
  }
}

// ---------------------------------------------------------------------------------------
// 2. Exact limits of linear theory.
// ---------------------------------------------------------------------------------------

// Source: 2-D thin-airfoil theory, uniform vortex sheet gamma = K' on [0, c'] (stretched),
// theory doc (S15): w/V = (beta dCp / (4 pi)) ln((c - x)/x) on the sheet. For span b = 1e4 c
// the two tip (side-edge) vortices of strength K c add -K c/(pi b) (S16), 1.6e-5 here, so
// it is included; the remainder is O((c/b)^2). Tolerance 1e-6 (absolute, per unit dCp).
TEST(SubsonicPanel, VeryWidePanelReproducesTwoDimensionalUniformLoadDownwash) {
  for (double span : {1e4, 1e7}) {
    for (double mach : {0.0, 0.6}) {
      // Arrange
      const double c = 1.0, beta = std::sqrt(1.0 - mach * mach);
      const PanelSpec wide{0.0, -0.5 * span, 0.0, c, 0.0, 0.5 * span, 0.0, c};
      std::vector<Vec> pts;
      for (double xc : {0.02, 0.1, 0.25, 0.5, 0.75, 0.9, 0.98}) pts.push_back({xc * c, 0.0, 0.0});
      // Act
      const Field f = evaluate(Kernel::Fast, wide, pts, mach);
      // Assert
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const double x = pts[i][0];
        const double w2d = beta / (4.0 * kPi) * std::log((c - x) / x);
        const double tips = -0.5 * c / (kPi * span);
        EXPECT_NEAR(f.vel[i][2], w2d + tips, 1e-6) << "span=" << span << " M=" << mach << " x=" << x;
        EXPECT_EQ(f.vel[i][0], 0.0);  // in the plane: mean of the faces +-dCp/4
        EXPECT_NEAR(f.vel[i][1], 0.0, 1e-12);
      }
    }
  }
}

// Velocity in the Trefftz plane of the panel's trailing vortex system (theory doc (S17)):
// side-edge line vortices K ca (along -x at eta = 0) and K cb (along +x at eta = L), and the
// wake sheet of streamwise vorticity K (ca - cb)/L, all infinite and independent of Mach.
Vec trefftz_velocity(const PanelSpec& p, double eta, double zeta) {
  const double K = 0.5, L = p.yb - p.ya;  // flat panels only (n = +z)
  const double ga = K * p.ca, gb = K * p.cb, gs = K * (p.ca - p.cb) / L;
  auto line = [](double gamma, double eta0, double y, double z) {
    const double r2 = (y - eta0) * (y - eta0) + z * z;
    return std::array<double, 2>{-gamma * z / (2 * kPi * r2), gamma * (y - eta0) / (2 * kPi * r2)};
  };
  const auto a = line(-ga, 0.0, eta, zeta), b = line(gb, L, eta, zeta);
  const double vs = -gs / (2 * kPi) * (std::atan((L - eta) / zeta) + std::atan(eta / zeta));
  const double ws = gs / (4 * kPi) * std::log((eta * eta + zeta * zeta) / ((L - eta) * (L - eta) + zeta * zeta));
  return {0.0, a[0] + b[0] + vs, a[1] + b[1] + ws};
}

// Source: far downstream the flow is the 2-D flow of the trailing vorticity (Trefftz plane;
// Katz & Plotkin ch. 8; theory doc (S17)). Tolerance 1e-4 of the peak: the remaining
// error at x = 2000 c is the semi-infinite-vortex end effect ~ (rho / 2x)^2 < 1e-6.
TEST(SubsonicPanel, FarBehindMatchesTrefftzPlaneVortexSystem) {
  for (const auto& panel : {kRectangular, kTaperedSwept}) {
    for (double mach : {0.0, 0.6}) {
      // Arrange
      std::vector<Vec> pts;
      const double L = panel.yb - panel.ya;
      for (double yf : {-0.5, 0.15, 0.3, 0.55, 0.95, 1.5})  // spanwise fraction
        for (double z : {-0.7, 0.25, 1.5}) pts.push_back({2000.0, panel.ya + yf * L, z});
      // Act
      const Field f = evaluate(Kernel::Fast, panel, pts, mach);
      // Assert
      double peak = 0.0;
      std::vector<Vec> expect;
      for (const auto& p : pts) {
        expect.push_back(trefftz_velocity(panel, p[1] - panel.ya, p[2]));
        peak = std::max({peak, std::abs(expect.back()[1]), std::abs(expect.back()[2])});
      }
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(f.vel[i][c], expect[i][c], 1e-4 * peak) << "i=" << i << " c=" << c << " M=" << mach;
    }
  }
}

// Horseshoe vortex (bound a -> b, legs to +infinity along x) by Biot-Savart, incompressible.
Vec horseshoe(const Vec& p, const Vec& a, const Vec& b, double gamma) {
  auto seg = [&](const Vec& s, const Vec& e, Vec& acc) {
    const Vec r1{p[0] - s[0], p[1] - s[1], p[2] - s[2]}, r2{p[0] - e[0], p[1] - e[1], p[2] - e[2]};
    const Vec c{r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2], r1[0] * r2[1] - r1[1] * r2[0]};
    const double c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    const double n1 = std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
    const double n2 = std::sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
    const Vec r0{e[0] - s[0], e[1] - s[1], e[2] - s[2]};
    const double k = gamma / (4 * kPi * c2) *
                     ((r0[0] * r1[0] + r0[1] * r1[1] + r0[2] * r1[2]) / n1 -
                      (r0[0] * r2[0] + r0[1] * r2[1] + r0[2] * r2[2]) / n2);
    for (int i = 0; i < 3; ++i) acc[i] += k * c[i];
  };
  const double far = 1e9;  // legs: long segments stand in for semi-infinite ones
  Vec v{0, 0, 0};
  seg({a[0] + far, a[1], a[2]}, a, v);
  seg(a, b, v);
  seg(b, {b[0] + far, b[1], b[2]}, v);
  return v;
}

// Source: far from the panel, its vortex system reduces to a horseshoe of circulation
// Gamma = K c with the bound vortex at the centre of load, mid-chord (lifting-line limit,
// Katz & Plotkin ch. 8; subsonic via (S2)). The omitted chordwise spreading is a
// quadrupole-order correction ~ (c/R)^2 = 4e-6 at R = 500 c: tolerance 1e-4 relative.
TEST(SubsonicPanel, FarFieldLooksLikeHorseshoeOfCirculationKc) {
  for (double mach : {0.0, 0.6}) {
    // Arrange
    const double beta = std::sqrt(1.0 - mach * mach), c = 1.0, L = 2.0;
    const PanelSpec panel{0.0, 0.0, 0.0, c, 0.0, L, 0.0, c};
    const std::vector<Vec> pts{{0.0, 500.0, 100.0}, {50.0, 1.0, 500.0}, {-500.0, 1.0, 30.0},
                               {400.0, 300.0, -200.0}, {5000.0, 1.0, 3.0}};
    // Act
    const Field f = evaluate(Kernel::Fast, panel, pts, mach);
    // Assert: horseshoe in the stretched problem, circulation K' c' = (beta/2)(c/beta).
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec ps{pts[i][0] / beta, pts[i][1], pts[i][2]};
      Vec h = horseshoe(ps, {0.5 * c / beta, 0.0, 0.0}, {0.5 * c / beta, L, 0.0}, 0.5 * c);
      h[0] /= beta;
      const double mag = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.vel[i][k], h[k], 1e-4 * mag) << "i=" << i << " k=" << k;
    }
  }
}

// ---------------------------------------------------------------------------------------
// 3. Compressibility: Prandtl-Glauert / Goethert.
// ---------------------------------------------------------------------------------------

// Source: Goethert's rule (S2): at Mach M, panel P, point X: u = u0, v = beta v0, w = beta w0
// where (u0, v0, w0) is the M = 0 kernel for the panel and point with x divided by beta.
// Tolerance 1e-12 of the peak: only rounding differs between the two evaluations.
TEST(SubsonicPanel, MachKernelEqualsIncompressibleKernelOnStretchedGeometry) {
  for (const auto& panel : {kTaperedSwept, kDihedral30, kVerticalFin}) {
    for (double mach : {0.6, 0.9}) {
      // Arrange
      const double beta = std::sqrt(1.0 - mach * mach);
      const auto pts = cloud_around(panel, 30, 0.05, 4242);
      PanelSpec stretched = panel;
      stretched.xa /= beta; stretched.xb /= beta; stretched.ca /= beta; stretched.cb /= beta;
      std::vector<Vec> spts;
      for (const auto& p : pts) spts.push_back({p[0] / beta, p[1], p[2]});
      // Act
      const Field fm = evaluate(Kernel::Fast, panel, pts, mach);
      const Field f0 = evaluate(Kernel::Fast, stretched, spts, 0.0);
      // Assert
      const double scale = max_abs(fm);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        EXPECT_NEAR(fm.vel[i][0], f0.vel[i][0], 1e-12 * scale);
        EXPECT_NEAR(fm.vel[i][1], beta * f0.vel[i][1], 1e-12 * scale);
        EXPECT_NEAR(fm.vel[i][2], beta * f0.vel[i][2], 1e-12 * scale);
      }
    }
  }
}

// Source: linearized potential equation beta^2 phi_xx + phi_yy + phi_zz = 0 and irrotationality
// (theory doc (S2); Ashley & Landahl, Aerodynamics of Wings and Bodies), checked by central
// differences (h = 1e-4: truncation ~h^2, rounding ~1e-16/h). Independent of the stretching
// argument: a wrong u or x scaling fails.
// Tolerance 1e-6 of the largest velocity-gradient entry.
TEST(SubsonicPanel, FieldSatisfiesLinearizedPotentialEquationAndIsIrrotational) {
  for (const auto& panel : {kTaperedSwept, kDihedral30}) {
    for (double mach : {0.0, 0.6, 0.9}) {
      const double beta2 = 1.0 - mach * mach, h = 1e-4;
      for (const auto& p : cloud_around(panel, 8, 0.2, 99)) {
        // Arrange / Act: gradient matrix g[a][b] = d vel_a / d x_b
        double g[3][3];
        double gmax = 0.0;
        for (int b = 0; b < 3; ++b) {
          Vec pp = p, pm = p;
          pp[b] += h; pm[b] -= h;
          const Vec vp = fast_at(panel, pp, mach), vm = fast_at(panel, pm, mach);
          for (int a = 0; a < 3; ++a) {
            g[a][b] = (vp[a] - vm[a]) / (2 * h);
            gmax = std::max(gmax, std::abs(g[a][b]));
          }
        }
        // Assert
        EXPECT_NEAR(beta2 * g[0][0] + g[1][1] + g[2][2], 0.0, 1e-6 * gmax) << "M=" << mach;
        EXPECT_NEAR(g[0][1], g[1][0], 1e-6 * gmax);
        EXPECT_NEAR(g[0][2], g[2][0], 1e-6 * gmax);
        EXPECT_NEAR(g[1][2], g[2][1], 1e-6 * gmax);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// 4. Symmetry and the sheet's jump conditions.
// ---------------------------------------------------------------------------------------

// Source: mirror symmetry of the Laplace/PG operator in y. The mirror image of a panel must
// keep its normal the mirror image of n, so sides a and b swap (header: n from a to b);
// without the swap the normal, hence the load, flips sign. Tolerance 1e-13 (rounding).
TEST(SubsonicPanel, MirrorInXZPlaneReflectsVelocity) {
  for (const auto& panel : {kTaperedSwept, kDihedral30, kVerticalFin}) {
    for (double mach : {0.0, 0.6}) {
      // Arrange
      const PanelSpec swapped{panel.xb, -panel.yb, panel.zb, panel.cb, panel.xa, -panel.ya, panel.za, panel.ca};
      const PanelSpec unswapped{panel.xa, -panel.ya, panel.za, panel.ca, panel.xb, -panel.yb, panel.zb, panel.cb};
      const auto pts = cloud_around(panel, 20, 0.0, 31);
      std::vector<Vec> mirrored;
      for (const auto& p : pts) mirrored.push_back({p[0], -p[1], p[2]});
      // Act
      const Field f = evaluate(Kernel::Fast, panel, pts, mach);
      const Field fs = evaluate(Kernel::Fast, swapped, mirrored, mach);
      const Field fu = evaluate(Kernel::Fast, unswapped, mirrored, mach);
      // Assert
      const double tol = 1e-13 * max_abs(f);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        EXPECT_NEAR(fs.vel[i][0], f.vel[i][0], tol);
        EXPECT_NEAR(fs.vel[i][1], -f.vel[i][1], tol);
        EXPECT_NEAR(fs.vel[i][2], f.vel[i][2], tol);
        EXPECT_NEAR(fu.vel[i][0], -f.vel[i][0], tol);
        EXPECT_NEAR(fu.vel[i][1], f.vel[i][1], tol);
        EXPECT_NEAR(fu.vel[i][2], -f.vel[i][2], tol);
      }
    }
  }
}

// Source: jump conditions of a doublet sheet (S1), (S4): across the sheet the normal velocity
// is continuous and the tangential velocity jumps by grad mu: on the panel
// (u, v_s) jump by (K, -K tan Lambda_LE) / V = (1/2, -tan Lambda_LE / 2), in the wake by
// (0, K (cb - ca) / L) / V; in-plane points get the mean of the faces. z = +-1e-9 (1e-9 panel
// sizes): w differs by <= 2e-9 |dw/dz| (bounded away from edges), so tolerance 1e-7.
TEST(SubsonicPanel, NormalVelocityContinuousAndTangentialJumpsByDoubletGradient) {
  for (const auto& panel : {kRectangular, kTaperedSwept, kDihedral30, kVerticalFin, kReversed}) {
    for (double mach : {0.0, 0.6}) {
      const Frame fr = frame_of(panel);
      const double tan_le = (panel.xb - panel.xa) / fr.span;
      struct Probe { double xi_frac, eta_frac; double du, ds; };  // chord fraction, span fraction
      const std::vector<Probe> probes{
          {0.3, 0.5, 0.5, -0.5 * tan_le},   {0.9, 0.2, 0.5, -0.5 * tan_le},
          {0.05, 0.8, 0.5, -0.5 * tan_le},  {2.5, 0.4, 0.0, 0.5 * (panel.cb - panel.ca) / fr.span},
          {-0.5, 0.5, 0.0, 0.0},            {0.5, 1.6, 0.0, 0.0}};
      for (const auto& pr : probes) {
        // Arrange: a point at chord fraction xi_frac of the local chord, span fraction eta_frac.
        const double chord = panel.ca + pr.eta_frac * (panel.cb - panel.ca);
        const double xle = pr.eta_frac * (panel.xb - panel.xa);
        const double xi = xle + pr.xi_frac * chord, eta = pr.eta_frac * fr.span;
        // Act
        const Vec up = to_local(fr, fast_at(panel, local_to_global(fr, xi, eta, 1e-9), mach));
        const Vec lo = to_local(fr, fast_at(panel, local_to_global(fr, xi, eta, -1e-9), mach));
        const Vec on = to_local(fr, fast_at(panel, local_to_global(fr, xi, eta, 0.0), mach));
        // Assert
        EXPECT_NEAR(up[2], lo[2], 1e-7) << "xi=" << pr.xi_frac << " eta=" << pr.eta_frac;
        EXPECT_NEAR(up[0] - lo[0], pr.du, 1e-7) << "xi=" << pr.xi_frac << " eta=" << pr.eta_frac;
        EXPECT_NEAR(up[1] - lo[1], pr.ds, 1e-7) << "xi=" << pr.xi_frac << " eta=" << pr.eta_frac;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(on[k], 0.5 * (up[k] + lo[k]), 1e-7);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// 5. Singular points, tile layout, degenerate input.
// ---------------------------------------------------------------------------------------

// Source: theory doc (S14): core-regularized edges. Points on corners, edges, side-edge and
// trailing-edge extensions, in and just off the plane, must give finite values (the log
// terms are capped at ~ln(1e20), line-vortex values on the line itself are 0).
TEST(SubsonicPanel, FiniteAtCornersEdgesAndSideEdgeExtensions) {
  std::vector<NamedPanel> shapes = kShapes;  // and two triangles (a side-edge chord 0)
  shapes.push_back({"triangle_b", {0.0, 0.0, 0.0, 1.0, 0.9, 1.0, 0.0, 0.0}});
  shapes.push_back({"triangle_a", {0.0, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 1.2}});
  for (const auto& shape : shapes) {
    for (double mach : {0.0, 0.6}) {
      // Arrange
      const PanelSpec& p = shape.panel;
      const Frame fr = frame_of(p);
      const double L = fr.span, d = p.xb - p.xa;
      std::vector<Vec> pts;
      const std::vector<std::array<double, 2>> in_plane{
          {0, 0}, {d, L}, {d + p.cb, L}, {p.ca, 0},                         // corners
          {0.5 * p.ca, 0}, {d + 0.5 * p.cb, L},                              // side edges
          {0.5 * d, 0.5 * L}, {0.5 * (p.ca + d + p.cb), 0.5 * L},            // LE, TE midpoints
          {-3.0, 0}, {d - 3.0, L},                                           // side edges, upstream
          {p.ca + 5.0, 0}, {d + p.cb + 5.0, L}, {1e6, 0}, {1e6, L},          // side edges, wake
          {-1.0 * d, -L}, {2.0 * p.ca - d - p.cb, -L},                       // LE, TE extensions
          {0.3 * p.ca, 0.4 * L}, {p.ca + 3.0, 0.5 * L}, {1e7, 1e7}};         // interior, wake, far
      for (const auto& q : in_plane)
        for (double z : {0.0, 1e-14, -1e-14, 1e-11, 1e-8})
          pts.push_back(local_to_global(fr, q[0], q[1], z));
      // Act
      const Field f = evaluate(Kernel::Fast, p, pts, mach);
      // Assert
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < 3; ++k) {
          EXPECT_TRUE(std::isfinite(f.vel[i][k])) << shape.name << " i=" << i << " k=" << k;
          EXPECT_LT(std::abs(f.vel[i][k]), 1e12) << shape.name << " i=" << i;
        }
    }
  }
}

// Source: header contract (column-major tile, leading dimension ld, block offsets).
// Proves the block/ld indexing: each entry equals a single-pair evaluation bit for bit and
// the padding rows below the block are untouched.
TEST(SubsonicPanel, TileHonoursBlockOffsetsAndLeadingDimension) {
  // Arrange: 3 panels, 150 points (more than one internal chunk), block in the middle.
  const std::vector<PanelSpec> specs{kTaperedSwept, kDihedral30, kVerticalFin};
  const PanelSet ps(specs);
  const auto pts = cloud_around(kTaperedSwept, 150, 0.1, 5);
  const PointSet qs(pts);
  const Block block{7, 143, 1, 3};
  const std::size_t rows = block.i1 - block.i0, ld = rows + 5, cols = block.j1 - block.j0;
  std::vector<double> u(ld * cols, -99.0), v(ld * cols, -99.0), w(ld * cols, -99.0);
  // Act
  flexstab::kernels::velocity_tile_subsonic(ps.view(), qs.view(), 0.3, block, {u.data(), v.data(), w.data(), ld});
  // Assert
  for (std::size_t j = block.j0; j < block.j1; ++j) {
    for (std::size_t i = block.i0; i < block.i1; ++i) {
      const Vec one = fast_at(specs[j], pts[i], 0.3);
      const std::size_t idx = (i - block.i0) + (j - block.j0) * ld;
      EXPECT_EQ(u[idx], one[0]);
      EXPECT_EQ(v[idx], one[1]);
      EXPECT_EQ(w[idx], one[2]);
    }
    for (std::size_t pad = rows; pad < ld; ++pad) EXPECT_EQ(u[pad + (j - block.j0) * ld], -99.0);
  }
}

// Source: a zero-span or zero-chord panel has no doublet sheet, hence no influence.
TEST(SubsonicPanel, DegeneratePanelHasZeroInfluence) {
  for (const PanelSpec& p : {PanelSpec{0, 1, 0, 1, 0.5, 1, 0, 1}, PanelSpec{0, 0, 0, 0, 0, 1, 0, 0}}) {
    const Vec v = fast_at(p, {0.3, 0.2, 0.1}, 0.5);
    EXPECT_EQ(v[0], 0.0);
    EXPECT_EQ(v[1], 0.0);
    EXPECT_EQ(v[2], 0.0);
  }
}

// Source: header contract: the subsonic kernel is defined for 0 <= M < 1 only.
TEST(SubsonicPanel, RejectsMachOutsideSubsonicRange) {
  const PanelSet ps({kRectangular});
  const PointSet qs({{0.5, 0.5, 1.0}});
  double u = 0, v = 0, w = 0;
  for (double mach : {-0.1, 1.0, 1.5, std::nan("")}) {
    EXPECT_THROW(flexstab::kernels::velocity_tile_subsonic(ps.view(), qs.view(), mach, {0, 1, 0, 1}, {&u, &v, &w, 1}),
                 std::domain_error);
    EXPECT_THROW(flexstab::kernels::velocity_tile_subsonic_reference(ps.view(), qs.view(), mach, {0, 1, 0, 1}, {&u, &v, &w, 1}),
                 std::domain_error);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Triangles: one side-edge chord 0 (a strip ending at an AVL section with chord 0).
// ---------------------------------------------------------------------------------------
namespace {
const std::vector<NamedPanel> kTriangles{
    {"tip_b_pointed", {0.0, 0.0, 0.0, 1.0, 0.9, 1.0, 0.0, 0.0}},
    {"apex_a_pointed", {0.0, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 1.2}},
    {"highly_swept_tip", {0.0, 0.0, 0.0, 0.6, 3.0, 0.6, 0.0, 0.0}},
    {"dihedral_tip", {0.0, 0.0, 0.0, 1.0, 0.6, 0.8660254037844386, 0.5, 0.0}}};

// The AIC's control point of a panel: midspan, fraction f of the midspan chord.
Vec control_point(const PanelSpec& p, double f) {
  return {0.5 * (p.xa + p.xb) + f * 0.5 * (p.ca + p.cb), 0.5 * (p.ya + p.yb), 0.5 * (p.za + p.zb)};
}
}  // namespace

// Source: the horseshoe-lattice reference off the plane (tolerance as for the other shapes,
// 5e-6 of the peak); at the control point (in the plane, where the lattice does not
// converge): the limit of a vanishing chord (the same triangle with the zero chord replaced
// by 1e-10 of the other; the influence is continuous in the chord: change ~1e-10) and the
// continuity of the normal velocity through the sheet (w at zeta = +-1e-7 panel sizes;
// change O(1e-7)); the AIC path normalwash_tile against n . velocity_tile there (rounding).
TEST(SubsonicTriangle, ZeroChordSideEdgeMatchesReferenceAndIsFiniteAtTheControlPoint) {
  for (const auto& shape : kTriangles) {
    for (double mach : {0.0, 0.6}) {
      const PanelSpec& p = shape.panel;
      // Off the plane.
      const auto pts = cloud_around(p, 40, 0.3, 4242);
      const Field fast = evaluate(Kernel::Fast, p, pts, mach);
      const Field ref = evaluate(Kernel::Reference, p, pts, mach);
      EXPECT_LE(max_abs_diff(fast, ref) / max_abs(ref), 5e-6) << shape.name << " M=" << mach;
      // At the control points f = 0.85 and 0.95.
      PanelSpec nearly = p;
      (p.ca == 0.0 ? nearly.ca : nearly.cb) = 1e-10 * std::max(p.ca, p.cb);
      const Frame fr = frame_of(p);
      for (double f : {0.85, 0.95}) {
        const Vec cp = control_point(p, f);
        const Vec v0 = fast_at(p, cp, mach);
        for (double c : v0) ASSERT_TRUE(std::isfinite(c)) << shape.name;
        const Vec vn = fast_at(nearly, cp, mach);
        const Vec l0 = to_local(fr, v0), ln = to_local(fr, vn);
        EXPECT_NEAR(l0[2], ln[2], 1e-9) << shape.name << " M=" << mach;
        EXPECT_LT(l0[2], 0.0) << shape.name;  // a loaded panel's own downwash
        const double h = 1e-7 * std::max(p.ca, p.cb);
        for (double z : {h, -h}) {
          const Vec off{cp[0] + z * fr.n[0], cp[1] + z * fr.n[1], cp[2] + z * fr.n[2]};
          EXPECT_NEAR(to_local(fr, fast_at(p, off, mach))[2], l0[2], 1e-5) << shape.name << " M=" << mach;
        }
        const PanelSet one({p});
        const double px = cp[0], py = cp[1], pz = cp[2];
        const double nx = fr.n[0], ny = fr.n[1], nz = fr.n[2];
        double tile = NAN;
        flexstab::kernels::normalwash_tile_subsonic(one.view(), {1, &px, &py, &pz}, {1, &nx, &ny, &nz}, mach,
                                                    {0, 1, 0, 1}, &tile, 1);
        EXPECT_NEAR(tile, l0[2], 1e-13) << shape.name << " M=" << mach;
      }
    }
  }
}
