// Tests of the supersonic Woodward constant-pressure panel kernel (fast closed forms and
// quadrature reference). Theory and the closed forms quoted below:
// docs/theory-supersonic-kernel.md. All velocities are perturbation velocity / V per unit
// dCp, dCp = (p(-n face) - p(+n face)) / q.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include <omp.h>

#include "kernels/panel_influence.hpp"

namespace fk = flexstab::kernels;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct PanelSet {
  std::vector<double> xa, ya, za, ca, xb, yb, zb, cb;
  void add(double xa_, double ya_, double za_, double ca_, double xb_, double yb_, double zb_,
           double cb_) {
    xa.push_back(xa_); ya.push_back(ya_); za.push_back(za_); ca.push_back(ca_);
    xb.push_back(xb_); yb.push_back(yb_); zb.push_back(zb_); cb.push_back(cb_);
  }
  fk::Panels view() const {
    fk::Panels p;
    p.count = xa.size();
    p.xa = xa.data(); p.ya = ya.data(); p.za = za.data(); p.ca = ca.data();
    p.xb = xb.data(); p.yb = yb.data(); p.zb = zb.data(); p.cb = cb.data();
    return p;
  }
};

struct PointSet {
  std::vector<double> x, y, z;
  void add(double x_, double y_, double z_) { x.push_back(x_); y.push_back(y_); z.push_back(z_); }
  std::size_t size() const { return x.size(); }
  fk::Points view() const {
    fk::Points p;
    p.count = x.size(); p.x = x.data(); p.y = y.data(); p.z = z.data();
    return p;
  }
};

struct Field {
  std::size_t ld = 0;
  std::vector<double> u, v, w;
  double U(std::size_t i, std::size_t j = 0) const { return u[i + j * ld]; }
  double Vv(std::size_t i, std::size_t j = 0) const { return v[i + j * ld]; }
  double W(std::size_t i, std::size_t j = 0) const { return w[i + j * ld]; }
};

using Kernel = std::function<void(const fk::Panels&, const fk::Points&, double, fk::Block,
                                  fk::VelocityTile)>;
const Kernel kFast = fk::velocity_tile_supersonic;
const Kernel kRef = fk::velocity_tile_supersonic_reference;

Field evaluate(const Kernel& k, const PanelSet& panels, const PointSet& points, double mach) {
  Field f;
  f.ld = points.size();
  const std::size_t n = f.ld * panels.xa.size();
  f.u.assign(n, NAN); f.v.assign(n, NAN); f.w.assign(n, NAN);
  k(panels.view(), points.view(), mach, fk::Block{0, points.size(), 0, panels.xa.size()},
    fk::VelocityTile{f.u.data(), f.v.data(), f.w.data(), f.ld});
  return f;
}

// Sum over panels: the velocity of a paneled loading with per-panel dCp values.
void summed(const Field& f, std::size_t npan, const std::vector<double>& dcp, std::size_t i,
            double& u, double& v, double& w) {
  u = v = w = 0;
  for (std::size_t j = 0; j < npan; ++j) {
    u += dcp[j] * f.U(i, j); v += dcp[j] * f.Vv(i, j); w += dcp[j] * f.W(i, j);
  }
}

double beta_of(double mach) { return std::sqrt(mach * mach - 1.0); }

const double kMachs[] = {1.2, std::sqrt(2.0), 2.0, 3.0};

// A rectangle 2000 chords wide: its tip Mach cones never reach |y| < 900 for x < 10.
PanelSet wide_rectangle(double chord) {
  PanelSet p;
  p.add(0.0, -1000.0, 0.0, chord, 0.0, 1000.0, 0.0, chord);
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Ackeret 2-D flow (Ackeret 1925; Ashley & Landahl 1965, sec. 8-1): a uniformly loaded
// strip has w/V = -B dCp/4 on it and u/V = +-dCp/4 on its +n / -n faces, constant between
// the Mach waves from LE and TE, zero outside. Closed form, so tolerance 1e-10 (rounding).
// ---------------------------------------------------------------------------------------
TEST(SupersonicAckeret2D, InteriorPointsInPlaneHaveDownwashMinusBOver4AndMeanFaceU) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    const PanelSet panel = wide_rectangle(1.0);
    PointSet pts;
    for (double x : {0.01, 0.3, 0.5, 0.77, 0.999})
      for (double y : {-5.0, 0.0, 2.5}) pts.add(x, y, 0.0);

    const Field f = evaluate(kFast, panel, pts, mach);

    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_NEAR(f.W(i), -B / 4.0, 1e-10) << "M=" << mach << " i=" << i;
      EXPECT_EQ(f.U(i), 0.0);   // mean of +dCp/4 and -dCp/4
      EXPECT_EQ(f.Vv(i), 0.0);
    }
  }
}

TEST(SupersonicAckeret2D, PointsUpstreamOfLeadingEdgeMachWavesAreExactlyZero) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    const PanelSet panel = wide_rectangle(1.0);
    PointSet pts;
    pts.add(-1e-3, 0.0, 0.0);
    pts.add(-0.5, 3.0, 0.0);
    pts.add(-5.0, 999.0, 0.0);
    for (double z : {0.2, -0.7, 2.0}) pts.add(B * std::fabs(z) * (1.0 - 1e-9), 1.0, z);

    const Field f = evaluate(kFast, panel, pts, mach);

    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_EQ(f.U(i), 0.0) << "M=" << mach << " i=" << i;
      EXPECT_EQ(f.Vv(i), 0.0);
      EXPECT_EQ(f.W(i), 0.0);
    }
  }
}

TEST(SupersonicAckeret2D, OffPlanePointsBetweenMachWavesSeeAckeretFlowAndZeroBehindTrailingWave) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    const PanelSet panel = wide_rectangle(1.0);
    PointSet inside, behind;
    for (double z : {0.3, -0.3, 1e-6, -2.0})
      for (double frac : {0.02, 0.5, 0.98}) {
        inside.add(B * std::fabs(z) + frac, -3.0, z);
        behind.add(B * std::fabs(z) + 1.0 + 2.0 * frac, 4.0, z);
      }

    const Field fi = evaluate(kFast, panel, inside, mach);
    const Field fb = evaluate(kFast, panel, behind, mach);

    for (std::size_t i = 0; i < inside.size(); ++i) {
      const double sgn = inside.z[i] > 0 ? 1.0 : -1.0;
      EXPECT_NEAR(fi.W(i), -B / 4.0, 1e-10) << "M=" << mach << " i=" << i;
      EXPECT_NEAR(fi.U(i), sgn / 4.0, 1e-10);
      EXPECT_NEAR(fi.Vv(i), 0.0, 1e-10);
      EXPECT_NEAR(fb.U(i), 0.0, 1e-10);
      EXPECT_NEAR(fb.Vv(i), 0.0, 1e-10);
      EXPECT_NEAR(fb.W(i), 0.0, 1e-10);
    }
  }
}

// ---------------------------------------------------------------------------------------
// Infinite swept strip, supersonic edges. Sweep Lambda measured from the y axis, edge
// slope m = dx/dy = tan(Lambda); the edge is supersonic when m < B (B cot Lambda > 1).
// Simple-wave solution phi = F(x - m y - lambda z), lambda = sqrt(B^2 - m^2)
// (Jones & Cohen 1957, sec. 7; Ashley & Landahl sec. 8-2):
// w = -lambda dCp/4 on the strip, u = +-dCp/4, v = -m u. Closed form: tolerance 1e-10.
// ---------------------------------------------------------------------------------------
TEST(SupersonicSwept2D, SupersonicSweptStripHasDownwashMinusSqrtBSquaredMinusTanSquaredOver4) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    for (double ratio : {0.5, 0.9, -0.7}) {   // m / B: aft sweep, steep aft sweep, forward sweep
      const double m = ratio * B;
      PanelSet panel;
      panel.add(-1000.0 * m, -1000.0, 0.0, 1.0, 1000.0 * m, 1000.0, 0.0, 1.0);
      PointSet pts;
      for (double y : {-2.0, 0.0, 3.0})
        for (double X : {0.05, 0.5, 0.95}) {
          pts.add(m * y + X, y, 0.0);
          pts.add(m * y + X + 0.4 * std::sqrt(B * B - m * m), y, 0.4);  // between the waves
          pts.add(m * y + X + 0.4 * std::sqrt(B * B - m * m), y, -0.4);
        }

      const Field f = evaluate(kFast, panel, pts, mach);

      const double lambda = std::sqrt(B * B - m * m);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const double sgn = pts.z[i] > 0 ? 1.0 : (pts.z[i] < 0 ? -1.0 : 0.0);
        EXPECT_NEAR(f.W(i), -lambda / 4.0, 1e-10) << "M=" << mach << " m/B=" << ratio << " i=" << i;
        EXPECT_NEAR(f.U(i), sgn / 4.0, 1e-10);
        EXPECT_NEAR(f.Vv(i), -m * sgn / 4.0, 1e-10);
      }
    }
  }
}

// Puckett (1946) delta wing with supersonic leading edges: between a leading edge and the
// apex Mach cone the flow is that of the infinite swept strip. A uniformly loaded delta
// (two triangular panels, chord 0 at the tips) must give w = -sqrt(B^2 - m^2) dCp/4 there.
TEST(SupersonicSwept2D, PuckettDeltaWithSupersonicEdgesHasSweptStripDownwashOutsideApexCone) {
  const double mach = 2.0, B = beta_of(mach), m = 0.6 * B;  // LE slope
  const double root = 2.0, semispan = root / m;
  PanelSet delta;
  delta.add(m * semispan, -semispan, 0.0, 0.0, 0.0, 0.0, 0.0, root);  // left half
  delta.add(0.0, 0.0, 0.0, root, m * semispan, semispan, 0.0, 0.0);   // right half
  PointSet pts;
  for (double x : {1.0, 1.5, 1.9}) {
    const double y_le = x / m, y_mach = x / B;  // LE and apex Mach line at this x
    for (double t : {0.1, 0.5, 0.9}) {
      pts.add(x, y_mach + t * (y_le - y_mach), 0.0);
      pts.add(x, -(y_mach + t * (y_le - y_mach)), 0.0);
    }
  }

  const Field f = evaluate(kFast, delta, pts, mach);

  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(f.W(i, 0) + f.W(i, 1), -std::sqrt(B * B - m * m) / 4.0, 1e-10) << i;
    EXPECT_NEAR(f.U(i, 0) + f.U(i, 1), 0.0, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------
// Rectangular tip cone, uniform load (derived in docs/theory-supersonic-kernel.md, (P19)):
// a loaded region x > 0, y < 0 (tip at y = 0) has, in its plane inside the tip Mach cone
// |y| < x/B,   w/V = dCp/(4 pi) [ sqrt(x^2 - B^2 y^2)/y - B arccos(B y / x) ],
// -B dCp/4 inboard of the cone, 0 outboard. Closed form, tolerance 1e-10.
// ---------------------------------------------------------------------------------------
TEST(SupersonicTipCone, UniformlyLoadedTipHasClosedFormDownwashInTipMachCone) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    PanelSet panel;
    panel.add(0.0, -1000.0, 0.0, 10.0, 0.0, 0.0, 0.0, 10.0);
    PointSet pts;
    for (double x : {0.5, 2.0, 7.0})
      for (double t : {-1.5, -0.99, -0.6, -0.1, 0.05, 0.4, 0.97, 1.3})  // t = B y / x
        pts.add(x, t * x / B, 0.0);

    const Field f = evaluate(kFast, panel, pts, mach);

    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double x = pts.x[i], y = pts.y[i], t = B * y / x;
      double expected;
      if (t <= -1.0) expected = -B / 4.0;
      else if (t >= 1.0) expected = 0.0;
      else expected = (std::sqrt(x * x - B * B * y * y) / y - B * std::acos(t)) / (4.0 * kPi);
      EXPECT_NEAR(f.W(i), expected, 1e-10 * (1.0 + std::fabs(expected)))
          << "M=" << mach << " x=" << x << " t=" << t;
    }
  }
}

// Inverse check (Bonney 1947; Ashley & Landahl sec. 8-4): a flat rectangular plate at
// incidence alpha carries, inside the tip Mach cone (P20), dCp = (4 alpha/B)(2/pi) asin(sqrt(-By/x))
// (y outboard from the tip, -x/B < y < 0), the 2-D value inboard. Paneling that loading
// with n x n cell-averaged panels over the tip cone must give w -> -alpha there. Points:
// centres of an 8 x 8 grid over the aft half of the cone (off the tip Mach line, where
// the loading has an infinite gradient). Observed worst |w + alpha|: 4.7e-3 (n = 24),
// 8.6e-4 (n = 72), 7.8e-5 (n = 216); the test asserts convergence (error(72) < error(24)/3)
// and error(72) < 1.5e-3 alpha.
namespace {
double bonney_worst_error(int n) {
  const double mach = std::sqrt(2.0), B = beta_of(mach), alpha = 1.0;
  const double X = 1.0, Y = X / B;  // tip-cone box: 0 < x < X, -Y < y < 0
  auto load = [&](double x, double y) {
    const double t = B * y / x;
    const double shape = (t <= -1.0) ? 1.0 : (2.0 / kPi) * std::asin(std::sqrt(-t));
    return 4.0 * alpha / B * shape;
  };
  PanelSet panels;
  std::vector<double> dcp;
  panels.add(0.0, -1000.0, 0.0, X, 0.0, -Y, 0.0, X);  // 2-D part, uniform load
  dcp.push_back(4.0 * alpha / B);
  const double gx[4] = {-0.861136311594053, -0.339981043584856, 0.339981043584856, 0.861136311594053};
  const double gw[4] = {0.347854845137454, 0.652145154862546, 0.652145154862546, 0.347854845137454};
  for (int k = 0; k < n; ++k) {
    const double y0 = -Y + Y * k / n, y1 = -Y + Y * (k + 1) / n;
    for (int l = 0; l < n; ++l) {
      const double x0 = X * l / n, x1 = X * (l + 1) / n;
      double avg = 0;  // cell average by 4 x 4 Gauss
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          avg += gw[a] * gw[b] *
                 load(0.5 * (x0 + x1) + 0.5 * (x1 - x0) * gx[a], 0.5 * (y0 + y1) + 0.5 * (y1 - y0) * gx[b]);
      panels.add(x0, y0, 0.0, x1 - x0, x0, y1, 0.0, x1 - x0);
      dcp.push_back(avg / 4.0);
    }
  }
  PointSet pts;
  for (int k = 0; k < 8; ++k)
    for (int l = 4; l < 8; ++l) {
      const double x = X * (l + 0.5) / 8, y = -Y + Y * (k + 0.5) / 8;
      if (std::fabs(B * y / x + 1.0) > 0.05) pts.add(x, y, 0.0);
    }

  const Field f = evaluate(kFast, panels, pts, mach);

  double worst = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double u, v, w;
    summed(f, panels.xa.size(), dcp, i, u, v, w);
    worst = std::max(worst, std::fabs(w + alpha));
  }
  return worst;
}
}  // namespace

TEST(SupersonicTipCone, FinePanelingOfBonneyTipLoadingConvergesToUniformDownwash) {
  const double coarse = bonney_worst_error(24);
  const double fine = bonney_worst_error(72);

  EXPECT_LT(fine, 1.5e-3);
  EXPECT_LT(fine, coarse / 3.0);
  RecordProperty("bonney_error_n24", std::to_string(coarse));
  RecordProperty("bonney_error_n72", std::to_string(fine));
}

// ---------------------------------------------------------------------------------------
// Fast closed forms == quadrature reference, at point clouds in and off the panel plane.
// The reference (adaptive Gauss-Kronrod 7/15, local tolerance 1e-13 per piece, a few pieces
// per edge) is accurate to ~1e-12 at points kept 0.02 chord away from the in-plane edge
// lines and the corner Mach cones; observed differences 1e-15..1e-13; tolerance 1e-10
// relative to the size of the velocity.
// ---------------------------------------------------------------------------------------
namespace {

struct Shape { const char* name; double xa, ya, za, ca, xb, yb, zb, cb; };

const Shape kShapes[] = {
    {"rectangle", 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0},
    {"swept-supersonic-le", 0.0, 0.0, 0.0, 1.0, 0.3, 1.0, 0.0, 0.8},
    {"swept-subsonic-le", 0.0, 0.0, 0.0, 1.0, 4.0, 1.0, 0.0, 0.5},
    {"tapered-forward-swept", 0.5, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0, 0.4},
    {"dihedral-30", 0.0, 0.0, 0.0, 1.0, 0.2, 0.8660254037844386, 0.5, 0.7},
    {"vertical-fin", 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 1.0, 0.6},
    {"anhedral-left-hand", 0.1, 0.3, 0.2, 0.9, -0.2, -0.5, -0.1, 1.3},
};

// Random points in the panel frame (x, eta along the span, zeta normal), kept away from the
// singular lines of the in-plane field; returned in global coordinates.
PointSet cloud(const Shape& s, double B, unsigned seed, int n) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ux(-0.5, 4.0), ue(-0.6, 1.6), uz(0.05, 1.0), coin(0, 1);
  const double L = std::hypot(s.yb - s.ya, s.zb - s.za);
  const double ty = (s.yb - s.ya) / L, tz = (s.zb - s.za) / L;
  PointSet pts;
  while (static_cast<int>(pts.size()) < n) {
    const double x = ux(gen), eta = ue(gen) * L;
    double zeta = 0.0;
    const double c = coin(gen);
    if (c < 0.35) zeta = 0.0; else zeta = (c < 0.7 ? 1.0 : -1.0) * uz(gen);
    const double xle = s.xa + (s.xb - s.xa) * eta / L;
    const double xte = s.xa + s.ca + (s.xb + s.cb - s.xa - s.ca) * eta / L;
    auto near = [](double a, double b) { return std::fabs(a - b) < 0.02; };
    if (zeta == 0.0 && (near(eta, 0) || near(eta, L) || near(x, xle) || near(x, xte))) continue;
    // Keep away from the Mach cones of the four corners (end-point coincidences).
    bool on_cone = false;
    const double cx[4] = {s.xa, s.xb, s.xa + s.ca, s.xb + s.cb}, ce[4] = {0, L, 0, L};
    for (int k = 0; k < 4; ++k) {
      const double dx = x - cx[k], r = std::hypot(eta - ce[k], zeta);
      if (std::fabs(dx - B * r) < 0.02) on_cone = true;
    }
    if (on_cone) continue;
    pts.add(x, s.ya + eta * ty - zeta * tz, s.za + eta * tz + zeta * ty);
  }
  return pts;
}

}  // namespace

TEST(SupersonicFastVsReference, ClosedFormsMatchQuadratureForSeveralShapesAndMachNumbers) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    unsigned seed = 1;
    for (const Shape& s : kShapes) {
      PanelSet panel;
      panel.add(s.xa, s.ya, s.za, s.ca, s.xb, s.yb, s.zb, s.cb);
      const PointSet pts = cloud(s, B, seed++, 60);

      const Field fast = evaluate(kFast, panel, pts, mach);
      const Field ref = evaluate(kRef, panel, pts, mach);

      double worst = 0;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const double tol = 1e-10 * (1.0 + std::fabs(ref.U(i)) + std::fabs(ref.Vv(i)) + std::fabs(ref.W(i)));
        EXPECT_NEAR(fast.U(i), ref.U(i), tol) << s.name << " M=" << mach << " i=" << i;
        EXPECT_NEAR(fast.Vv(i), ref.Vv(i), tol) << s.name << " M=" << mach << " i=" << i;
        EXPECT_NEAR(fast.W(i), ref.W(i), tol) << s.name << " M=" << mach << " i=" << i;
        worst = std::max({worst, std::fabs(fast.U(i) - ref.U(i)), std::fabs(fast.Vv(i) - ref.Vv(i)),
                          std::fabs(fast.W(i) - ref.W(i))});
      }
      RecordProperty(std::string("worst_") + s.name, std::to_string(worst));
    }
  }
}

// Near-sonic edges (m = B(1 +- 1e-3), B(1 +- 3e-5): the latter inside the band where the
// subsonic-edge J0 switches to its atanh form). The reference's textbook root formula loses
// about 1/|m^2 - B^2| relative digits (measured 5e-12 at 3e-5); tolerance 1e-10 still.
TEST(SupersonicFastVsReference, NearSonicEdgesMatchQuadrature) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    unsigned seed = 100;
    for (double ratio : {1.0 + 1e-3, 1.0 - 1e-3, 1.0 + 3e-5, 1.0 - 3e-5}) {
      const Shape s{"near-sonic", 0.0, 0.0, 0.0, 1.0, ratio * B, 1.0, 0.0, 0.8};
      PanelSet panel;
      panel.add(s.xa, s.ya, s.za, s.ca, s.xb, s.yb, s.zb, s.cb);
      const PointSet pts = cloud(s, B, seed++, 40);

      const Field fast = evaluate(kFast, panel, pts, mach);
      const Field ref = evaluate(kRef, panel, pts, mach);

      for (std::size_t i = 0; i < pts.size(); ++i) {
        const double tol = 1e-10 * (1.0 + std::fabs(ref.U(i)) + std::fabs(ref.Vv(i)) + std::fabs(ref.W(i)));
        EXPECT_NEAR(fast.U(i), ref.U(i), tol) << "m/B=" << ratio << " M=" << mach << " i=" << i;
        EXPECT_NEAR(fast.Vv(i), ref.Vv(i), tol) << "m/B=" << ratio << " M=" << mach << " i=" << i;
        EXPECT_NEAR(fast.W(i), ref.W(i), tol) << "m/B=" << ratio << " M=" << mach << " i=" << i;
      }
    }
  }
}

// The field is a potential flow of the linearized equation, independently of any
// reference: curl(u, v, w) = 0 and B^2 u_x - v_y - w_z = 0, by central differences at
// off-plane points away from the corner Mach cones. h = 2e-5: truncation (h^2/6 times third
// derivatives) stays below 1e-7 relative for points >= 0.05 from the side-edge vortex
// lines, rounding ~1e-16/h ~ 1e-11; tolerance 1e-6 relative to the derivatives compared.
TEST(SupersonicPotentialFlow, FieldIsIrrotationalAndSatisfiesLinearizedEquation) {
  for (double mach : {1.3, 2.5}) {
    const double B = beta_of(mach), h = 2e-5;
    for (const Shape& s : kShapes) {
      PanelSet panel;
      panel.add(s.xa, s.ya, s.za, s.ca, s.xb, s.yb, s.zb, s.cb);
      PointSet base = cloud(s, B, 77, 40);
      PointSet pts;  // 7-point stencils around off-plane base points
      std::vector<std::size_t> centre;
      for (std::size_t i = 0; i < base.size(); ++i) {
        const double x = base.x[i], y = base.y[i], z = base.z[i];
        // Keep stencils off the panel plane (the sheet) by at least 0.05.
        const double L = std::hypot(s.yb - s.ya, s.zb - s.za);
        const double zeta = (-(y - s.ya) * (s.zb - s.za) + (z - s.za) * (s.yb - s.ya)) / L;
        if (std::fabs(zeta) < 0.05) continue;
        centre.push_back(pts.size());
        pts.add(x + h, y, z); pts.add(x - h, y, z);
        pts.add(x, y + h, z); pts.add(x, y - h, z);
        pts.add(x, y, z + h); pts.add(x, y, z - h);
      }

      const Field f = evaluate(kFast, panel, pts, mach);

      for (std::size_t c : centre) {
        auto d = [&](const std::vector<double>& q, int axis) {
          return (q[c + 2 * axis] - q[c + 2 * axis + 1]) / (2 * h);
        };
        const double ux = d(f.u, 0), uy = d(f.u, 1), uz = d(f.u, 2);
        const double vx = d(f.v, 0), vz = d(f.v, 2), vy = d(f.v, 1);
        const double wx = d(f.w, 0), wy = d(f.w, 1), wz = d(f.w, 2);
        const double tol = 1e-6 * (1.0 + std::fabs(ux) + std::fabs(uy) + std::fabs(uz) + std::fabs(vy) +
                                   std::fabs(vz) + std::fabs(wy) + std::fabs(wz));
        EXPECT_NEAR(uy, vx, tol) << s.name << " M=" << mach;
        EXPECT_NEAR(uz, wx, tol) << s.name << " M=" << mach;
        EXPECT_NEAR(vz, wy, tol) << s.name << " M=" << mach;
        EXPECT_NEAR(B * B * ux - vy - wz, 0.0, tol) << s.name << " M=" << mach;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// Symmetries and frames.
// ---------------------------------------------------------------------------------------
TEST(SupersonicSymmetry, MirrorImageInYGivesSameUWAndOppositeV) {
  const double mach = 1.7;
  PanelSet right, left;
  right.add(0.1, 0.2, 0.05, 1.0, 0.6, 1.1, 0.3, 0.5);
  // Mirror y -> -y; swap the sides so that a stays on the left (normal keeps its z sign).
  left.add(0.6, -1.1, 0.3, 0.5, 0.1, -0.2, 0.05, 1.0);
  PointSet p, q;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> ux(-0.5, 3.0), uy(-1.0, 2.0), uz(-0.8, 0.8);
  for (int k = 0; k < 200; ++k) {
    const double x = ux(gen), y = uy(gen), z = uz(gen);
    p.add(x, y, z); q.add(x, -y, z);
  }

  const Field fr = evaluate(kFast, right, p, mach);
  const Field fl = evaluate(kFast, left, q, mach);

  for (std::size_t i = 0; i < p.size(); ++i) {
    const double tol = 1e-12 * (1.0 + std::fabs(fr.W(i)) + std::fabs(fr.U(i)) + std::fabs(fr.Vv(i)));
    EXPECT_NEAR(fl.U(i), fr.U(i), tol) << i;
    EXPECT_NEAR(fl.Vv(i), -fr.Vv(i), tol) << i;
    EXPECT_NEAR(fl.W(i), fr.W(i), tol) << i;
  }
}

TEST(SupersonicSymmetry, RotatingPanelAndPointsAboutXAxisRotatesTheVelocity) {
  const double mach = 2.2;
  const double phi = 0.7;  // rotation angle about x
  const double c = std::cos(phi), s = std::sin(phi);
  auto rot = [&](double y, double z, double& yr, double& zr) { yr = c * y - s * z; zr = s * y + c * z; };
  PanelSet flat, turned;
  flat.add(0.0, 0.0, 0.0, 1.0, 0.4, 1.0, 0.0, 0.6);
  double ya, za, yb, zb;
  rot(0.0, 0.0, ya, za); rot(1.0, 0.0, yb, zb);
  turned.add(0.0, ya, za, 1.0, 0.4, yb, zb, 0.6);
  PointSet p, q;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> ux(-0.2, 3.0), uy(-0.5, 1.5), uz(-0.8, 0.8);
  for (int k = 0; k < 200; ++k) {
    const double x = ux(gen), y = uy(gen), z = (k % 4 == 0) ? 0.0 : uz(gen);
    double yr, zr;
    rot(y, z, yr, zr);
    p.add(x, y, z); q.add(x, yr, zr);
  }

  const Field ff = evaluate(kFast, flat, p, mach);
  const Field ft = evaluate(kFast, turned, q, mach);

  for (std::size_t i = 0; i < p.size(); ++i) {
    double vr, wr;
    rot(ff.Vv(i), ff.W(i), vr, wr);
    const double tol = 1e-11 * (1.0 + std::fabs(ff.W(i)) + std::fabs(ff.U(i)) + std::fabs(ff.Vv(i)));
    EXPECT_NEAR(ft.U(i), ff.U(i), tol) << i;
    EXPECT_NEAR(ft.Vv(i), vr, tol) << i;
    EXPECT_NEAR(ft.W(i), wr, tol) << i;
  }
}

// In the panel plane: w continuous through the sheet (w is even in the normal coordinate),
// u and v are the mean of the two faces (zero), and the face values are the +-dCp/4 jump.
TEST(SupersonicSymmetry, InPlanePointsGiveMeanOfFacesAndContinuousDownwash) {
  const double mach = 1.5;
  PanelSet panel;
  panel.add(0.0, 0.0, 0.0, 1.0, 0.8, 1.0, 0.0, 0.7);  // supersonic LE (m = 0.8 < B = 1.118)
  PointSet p0, pp, pm;
  for (double x : {0.5, 0.9, 1.2})
    for (double y : {0.3, 0.5, 0.7}) {
      p0.add(x, y, 0.0); pp.add(x, y, 1e-9); pm.add(x, y, -1e-9);
    }

  const Field f0 = evaluate(kFast, panel, p0, mach);
  const Field fp = evaluate(kFast, panel, pp, mach);
  const Field fm = evaluate(kFast, panel, pm, mach);

  for (std::size_t i = 0; i < p0.size(); ++i) {
    EXPECT_EQ(f0.U(i), 0.0);
    EXPECT_EQ(f0.Vv(i), 0.0);
    EXPECT_NEAR(fp.W(i), f0.W(i), 1e-7) << i;
    EXPECT_NEAR(fm.W(i), f0.W(i), 1e-7) << i;
    const double xle = 0.8 * p0.y[i], xte = 1.0 + 0.5 * p0.y[i];
    const bool on_panel = p0.x[i] > xle && p0.x[i] < xte;
    EXPECT_NEAR(fp.U(i) - fm.U(i), on_panel ? 0.5 : 0.0, 1e-7) << i;  // jump dCp/2
  }
}

// ---------------------------------------------------------------------------------------
// Singular points and sonic edges: finite everywhere, continuous through the sonic sweep.
// ---------------------------------------------------------------------------------------
TEST(SupersonicSingular, CornersEdgesAndCornerMachLinesGiveFiniteValues) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    PanelSet panels;
    panels.add(0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0);          // rectangle, LE normal to flow
    panels.add(0.0, 0.0, 0.0, 1.0, 0.5 * B, 1.0, 0.0, 1.0);      // supersonic swept LE
    panels.add(0.0, 0.0, 0.0, 1.0, 2.0 * B, 1.0, 0.0, 0.3);      // subsonic LE, subsonic TE
    panels.add(0.0, 0.0, 0.0, 1.0, B, 1.0, 0.0, 1.0);            // exactly sonic LE and TE
    panels.add(0.0, 0.0, 0.0, 1.0, 0.3, 0.6, 0.8, 0.5);          // dihedral
    panels.add(0.0, 0.0, 0.0, 1.0, 0.9, 1.0, 0.0, 0.0);          // triangle: chord 0 at side b
    panels.add(0.0, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 1.2);         // triangle: chord 0 at side a
    PointSet pts;
    for (std::size_t j = 0; j < panels.xa.size(); ++j) {
      const double xa = panels.xa[j], xb = panels.xb[j], ya = panels.ya[j], yb = panels.yb[j];
      const double za = panels.za[j], zb = panels.zb[j], ca = panels.ca[j], cb = panels.cb[j];
      const double cx[4] = {xa, xb, xa + ca, xb + cb}, cy[4] = {ya, yb, ya, yb}, cz[4] = {za, zb, za, zb};
      for (int k = 0; k < 4; ++k) {
        pts.add(cx[k], cy[k], cz[k]);                                        // corner
        pts.add(cx[k] + 0.7, cy[k] + 0.7 / B, cz[k]);                        // on corner Mach line
        pts.add(cx[k] + 0.7, cy[k] - 0.7 / B, cz[k]);
        pts.add(cx[k] + 0.7, cy[k], cz[k] + 0.7 / B);                        // on corner Mach cone
        pts.add(cx[k] + 0.5, cy[k], cz[k]);                                  // on side-edge line
      }
      for (double t : {0.0, 0.25, 0.5, 1.0}) {
        const double y = ya + t * (yb - ya), z = za + t * (zb - za);
        pts.add(xa + t * (xb - xa), y, z);                                   // on LE
        pts.add(xa + ca + t * (xb + cb - xa - ca), y, z);                    // on TE
        pts.add(xa + t * (xb - xa) + 1e-14, y, z);                           // just behind LE
        pts.add(xa + 0.5 * ca, y, z);                                        // mid-chord, incl. side edges
      }
    }

    const Field f = evaluate(kFast, panels, pts, mach);

    for (std::size_t k = 0; k < f.u.size(); ++k) {
      EXPECT_TRUE(std::isfinite(f.u[k])) << "M=" << mach << " k=" << k;
      EXPECT_TRUE(std::isfinite(f.v[k])) << "M=" << mach << " k=" << k;
      EXPECT_TRUE(std::isfinite(f.w[k])) << "M=" << mach << " k=" << k;
    }
  }
}

// Sonic edge: tan(Lambda) = B (B cot(Lambda) = 1). LE slope B (1 + d) with d = 0, +-1e-8:
// (1) the three agree to 1e-6 relative (observed worst over 2000 points 3e-7 at M = 3);
// (2) no jump hidden below that: the change from d = 0 to d = +-1e-8 is 1e-4 times the
// change to d = +-1e-4 (to 2 %, i.e. the field is differentiable in the sweep through the
// sonic value; a jump would not scale). M = 1.25 has B = 0.75 exactly: m^2 - B^2 == 0.
TEST(SupersonicSingular, NearlySonicLeadingEdgeIsContinuousThroughSonicSweep) {
  for (double mach : {1.25, 1.2, std::sqrt(2.0), 2.0, 3.0}) {
    const double B = beta_of(mach);
    auto panel_with = [&](double mle) {
      PanelSet p;
      p.add(0.0, 0.0, 0.0, 1.5, mle * 1.0, 1.0, 0.0, 0.8);  // LE slope mle, TE slope mle - 0.7
      return p;
    };
    PointSet pts;
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> ux(0.0, 4.0), uy(-0.5, 1.5), uz(-1.0, 1.0);
    for (int k = 0; k < 100; ++k) {
      const double x = ux(gen), y = uy(gen), z = (k % 3 == 0) ? 0.0 : uz(gen);
      if (std::fabs(x - B * y) < 1e-2 || std::fabs(y) < 1e-3 || std::fabs(y - 1) < 1e-3) continue;
      pts.add(x, y, z);
    }

    const Field f0 = evaluate(kFast, panel_with(B), pts, mach);
    const Field fp = evaluate(kFast, panel_with(B * (1 + 1e-8)), pts, mach);
    const Field fm = evaluate(kFast, panel_with(B * (1 - 1e-8)), pts, mach);
    const Field fP = evaluate(kFast, panel_with(B * (1 + 1e-4)), pts, mach);
    const Field fM = evaluate(kFast, panel_with(B * (1 - 1e-4)), pts, mach);

    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double mag = 1.0 + std::fabs(f0.U(i)) + std::fabs(f0.Vv(i)) + std::fabs(f0.W(i));
      for (const Field* g : {&fp, &fm}) {
        EXPECT_NEAR(g->U(i), f0.U(i), 1e-6 * mag) << "M=" << mach << " i=" << i;
        EXPECT_NEAR(g->Vv(i), f0.Vv(i), 1e-6 * mag) << "M=" << mach << " i=" << i;
        EXPECT_NEAR(g->W(i), f0.W(i), 1e-6 * mag) << "M=" << mach << " i=" << i;
      }
      const std::vector<double> Field::*comp[3] = {&Field::u, &Field::v, &Field::w};
      for (auto c : comp) {
        const double small_p = (fp.*c)[i] - (f0.*c)[i], big_p = (fP.*c)[i] - (f0.*c)[i];
        const double small_m = (fm.*c)[i] - (f0.*c)[i], big_m = (fM.*c)[i] - (f0.*c)[i];
        EXPECT_NEAR(small_p, 1e-4 * big_p, 0.02 * 1e-4 * std::fabs(big_p) + 1e-12 * mag)
            << "M=" << mach << " i=" << i;
        EXPECT_NEAR(small_m, 1e-4 * big_m, 0.02 * 1e-4 * std::fabs(big_m) + 1e-12 * mag)
            << "M=" << mach << " i=" << i;
      }
    }
  }
}

// The sonic band of J0 switches formulas at |m^2 - B^2| = 1e-4 B^2; both sides agree.
TEST(SupersonicSingular, NoJumpAtTheSonicFormulaSwitch) {
  const double mach = 2.0, B = beta_of(mach);
  PointSet pts;
  for (double x : {0.7, 1.3, 2.9})
    for (double y : {0.2, 0.6, 1.4})
      for (double z : {0.0, 0.3}) pts.add(x, y, z);
  for (double sign : {-1.0, 1.0}) {
    const double m_switch = B * std::sqrt(1.0 + sign * 1e-4);
    PanelSet a, b;
    a.add(0.0, 0.0, 0.0, 1.2, m_switch * (1 - 1e-12), 1.0, 0.0, 1.0);
    b.add(0.0, 0.0, 0.0, 1.2, m_switch * (1 + 1e-12), 1.0, 0.0, 1.0);

    const Field fa = evaluate(kFast, a, pts, mach);
    const Field fb = evaluate(kFast, b, pts, mach);

    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_NEAR(fa.W(i), fb.W(i), 1e-10) << i;
      EXPECT_NEAR(fa.U(i), fb.U(i), 1e-10) << i;
      EXPECT_NEAR(fa.Vv(i), fb.Vv(i), 1e-10) << i;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Tile layout and throughput.
// ---------------------------------------------------------------------------------------
TEST(SupersonicTile, SubBlockWritesOnlyItsEntriesAtLeadingDimension) {
  PanelSet panels;
  for (int j = 0; j < 5; ++j) panels.add(0.0, j, 0.0, 1.0, 0.2, j + 1.0, 0.0, 0.9);
  PointSet pts;
  for (int i = 0; i < 7; ++i) pts.add(1.0 + 0.3 * i, 0.7 * i, 0.1 * (i % 3));
  const Field full = evaluate(kFast, panels, pts, 1.8);
  const std::size_t ld = 6;
  std::vector<double> u(ld * 3, 99.0), v(ld * 3, 99.0), w(ld * 3, 99.0);

  fk::velocity_tile_supersonic(panels.view(), pts.view(), 1.8, fk::Block{2, 6, 1, 4},
                               fk::VelocityTile{u.data(), v.data(), w.data(), ld});

  for (std::size_t jj = 0; jj < 3; ++jj)
    for (std::size_t ii = 0; ii < ld; ++ii) {
      const std::size_t k = ii + jj * ld;
      if (ii < 4) {
        EXPECT_EQ(u[k], full.U(ii + 2, jj + 1));
        EXPECT_EQ(v[k], full.Vv(ii + 2, jj + 1));
        EXPECT_EQ(w[k], full.W(ii + 2, jj + 1));
      } else {
        EXPECT_EQ(u[k], 99.0); EXPECT_EQ(v[k], 99.0); EXPECT_EQ(w[k], 99.0);
      }
    }
}

TEST(SupersonicTile, ReferenceAndFastRejectSubsonicMach) {
  PanelSet panels = wide_rectangle(1.0);
  PointSet pts;
  pts.add(0.5, 0.0, 0.0);
  EXPECT_THROW(evaluate(kFast, panels, pts, 0.9), std::domain_error);
  EXPECT_THROW(evaluate(kRef, panels, pts, 1.0), std::domain_error);
}

// Throughput of a 2000 x 2000 tile: a 100 x 20 paneling of a swept wing (semispan 5,
// chord 1, LE slope 0.6, M = 2), seen (a) from its own panel centres (an AIC block) and
// (b) from 2000 points far downstream, where every pair is inside the Mach cone (the
// worst case); (b) with chordwise neighbours consecutive and sharing bit-identical edges
// (xa[j] = xa[j-1] + ca[j-1]: the kernel reuses the edge) and (c) ordered spanwise (no
// reuse). Reports evaluations per second; run with OMP_NUM_THREADS=1 for one core.
namespace {
double tile_seconds(const PanelSet& panels, const PointSet& pts, double& inside) {
  const std::size_t n = pts.size(), m = panels.xa.size();
  std::vector<double> u(n * m), v(n * m), w(n * m);
  double best = 1e30;
  for (int rep = 0; rep < 2; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    fk::velocity_tile_supersonic(panels.view(), pts.view(), 2.0, fk::Block{0, n, 0, m},
                                 fk::VelocityTile{u.data(), v.data(), w.data(), n});
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::size_t nonzero = 0, bad = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    bad += !(std::isfinite(u[k]) && std::isfinite(v[k]) && std::isfinite(w[k]));
    nonzero += (w[k] != 0.0 || u[k] != 0.0);
  }
  EXPECT_EQ(bad, 0u);
  inside = static_cast<double>(nonzero) / static_cast<double>(w.size());
  return best;
}

// 100 spanwise strips x 20 chordwise panels; chord_major: j = 20 k + l, else j = 100 l + k.
PanelSet swept_wing(bool chord_major, PointSet* centres) {
  std::vector<std::array<double, 8>> q(2000);
  for (int k = 0; k < 100; ++k) {
    const double y0 = 0.05 * k, y1 = 0.05 * (k + 1);
    double xa = 0.6 * y0, xb = 0.6 * y1;
    for (int l = 0; l < 20; ++l) {
      q[chord_major ? 20 * k + l : 100 * l + k] = {xa, y0, 0.0, 0.05, xb, y1, 0.0, 0.05};
      if (centres) centres->add(0.5 * (xa + xb) + 0.025, 0.5 * (y0 + y1), 0.0);
      xa += 0.05; xb += 0.05;  // the next panel's LE is this panel's TE, bit for bit
    }
  }
  PanelSet p;
  for (const auto& a : q) p.add(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]);
  return p;
}
}  // namespace

TEST(SupersonicTile, Throughput2000x2000Tile) {
  PointSet centres, downstream;
  const PanelSet chordwise = swept_wing(true, &centres);
  const PanelSet spanwise = swept_wing(false, nullptr);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> ux(15.0, 20.0), uy(-0.5, 5.5), uz(-0.5, 0.5);
  for (int i = 0; i < 2000; ++i) downstream.add(ux(gen), uy(gen), (i % 2) ? 0.0 : uz(gen));

  double in_a = 0, in_b = 0, in_c = 0;
  const double ta = tile_seconds(chordwise, centres, in_a);
  const double tb = tile_seconds(chordwise, downstream, in_b);
  const double tc = tile_seconds(spanwise, downstream, in_c);

  std::printf("[ perf ] 2000x2000 supersonic tile, AIC block:               %.3f s, %.3g evaluations/s (%.0f%% in Mach cones)\n",
              ta, 4e6 / ta, 100 * in_a);
  std::printf("[ perf ] 2000x2000 supersonic tile, all inside, edge reuse:  %.3f s, %.3g evaluations/s (%.0f%% in Mach cones)\n",
              tb, 4e6 / tb, 100 * in_b);
  std::printf("[ perf ] 2000x2000 supersonic tile, all inside, no reuse:    %.3f s, %.3g evaluations/s (%.0f%% in Mach cones)\n",
              tc, 4e6 / tc, 100 * in_c);
  RecordProperty("aic_block_evaluations_per_second", std::to_string(4e6 / ta));
  RecordProperty("all_inside_reuse_evaluations_per_second", std::to_string(4e6 / tb));
  RecordProperty("all_inside_no_reuse_evaluations_per_second", std::to_string(4e6 / tc));
  EXPECT_GT(in_b, 0.99);
  EXPECT_GT(in_c, 0.99);
}

// Edge reuse along a run of panels must not change a single bit: the same panels in a
// tile split into one-panel blocks (no reuse possible) give identical entries.
TEST(SupersonicTile, EdgeReuseIsBitIdenticalToSeparateEvaluation) {
  PointSet pts;
  const PanelSet wing = swept_wing(true, &pts);
  PanelSet part;
  for (std::size_t j = 0; j < 40; ++j)
    part.add(wing.xa[j], wing.ya[j], wing.za[j], wing.ca[j], wing.xb[j], wing.yb[j], wing.zb[j], wing.cb[j]);
  PointSet probe;
  for (std::size_t i = 0; i < 200; ++i) probe.add(pts.x[i], pts.y[i], (i % 3 == 0) ? 0.0 : 0.01 * i);
  const Field together = evaluate(kFast, part, probe, 1.6);
  Field apart;
  apart.ld = probe.size();
  apart.u.resize(apart.ld * 40); apart.v.resize(apart.ld * 40); apart.w.resize(apart.ld * 40);

  for (std::size_t j = 0; j < 40; ++j)
    fk::velocity_tile_supersonic(part.view(), probe.view(), 1.6, fk::Block{0, probe.size(), j, j + 1},
                                 fk::VelocityTile{&apart.u[j * apart.ld], &apart.v[j * apart.ld],
                                                  &apart.w[j * apart.ld], apart.ld});

  for (std::size_t k = 0; k < together.u.size(); ++k) {
    ASSERT_EQ(together.u[k], apart.u[k]) << k;
    ASSERT_EQ(together.v[k], apart.v[k]) << k;
    ASSERT_EQ(together.w[k], apart.w[k]) << k;
  }
}

// Each entry is computed by one thread with the same code: thread count changes nothing.
TEST(SupersonicTile, ResultIsBitIdenticalForOneAndSeveralThreads) {
  PointSet pts;
  const PanelSet wing = swept_wing(true, &pts);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const Field one = evaluate(kFast, wing, pts, 1.4);
  omp_set_num_threads(3);
  const Field three = evaluate(kFast, wing, pts, 1.4);
  omp_set_num_threads(saved);

  EXPECT_TRUE(one.u == three.u);
  EXPECT_TRUE(one.v == three.v);
  EXPECT_TRUE(one.w == three.w);
}

// ---------------------------------------------------------------------------------------
// Triangles: one side-edge chord 0 (a strip ending at a pointed tip or apex of an AVL
// section with chord 0). The leading and trailing edges meet at that corner.
// ---------------------------------------------------------------------------------------
namespace {
// Side a or side b pointed; supersonic and subsonic leading edges; dihedral.
const Shape kTriangles[] = {
    {"tip-b-pointed", 0.0, 0.0, 0.0, 1.0, 0.9, 1.0, 0.0, 0.0},
    {"apex-a-pointed", 0.0, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 1.2},
    {"tip-b-pointed-subsonic-le", 0.0, 0.0, 0.0, 1.0, 3.0, 1.0, 0.0, 0.0},
    {"dihedral-tip", 0.0, 0.0, 0.0, 1.0, 0.6, 0.8660254037844386, 0.5, 0.0},
};

// The AIC's control point of a panel: midspan, at fraction f of the midspan chord
// (geometry/panel_set.cpp), with the panel's own normal.
void control_point(const Shape& s, double f, PointSet& pts, std::vector<double>& n) {
  const double L = std::hypot(s.yb - s.ya, s.zb - s.za);
  pts.add(0.5 * (s.xa + s.xb) + f * 0.5 * (s.ca + s.cb), 0.5 * (s.ya + s.yb), 0.5 * (s.za + s.zb));
  n = {0.0, -(s.zb - s.za) / L, (s.yb - s.ya) / L};
}
}  // namespace

// Source: the quadrature reference (independent of the closed forms), as for the other
// shapes, at off-plane and in-plane points and at the control points f = 0.85, 0.95; the
// AIC path (normalwash_tile) against n . (u, v, w) of the reference there. Tolerance 1e-10
// as above (rounding of the closed forms and the quadrature).
TEST(SupersonicTriangle, ZeroChordSideEdgeMatchesQuadratureAndIsFiniteAtTheControlPoint) {
  for (double mach : kMachs) {
    const double B = beta_of(mach);
    unsigned seed = 500;
    for (const Shape& s : kTriangles) {
      PanelSet panel;
      panel.add(s.xa, s.ya, s.za, s.ca, s.xb, s.yb, s.zb, s.cb);
      PointSet pts = cloud(s, B, seed++, 40);
      std::vector<double> n;
      for (double f : {0.85, 0.95}) control_point(s, f, pts, n);
      const Field fast = evaluate(kFast, panel, pts, mach);
      const Field ref = evaluate(kRef, panel, pts, mach);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        ASSERT_TRUE(std::isfinite(fast.U(i)) && std::isfinite(fast.Vv(i)) && std::isfinite(fast.W(i)))
            << s.name << " M=" << mach << " i=" << i;
        const double tol = 1e-10 * (1.0 + std::fabs(ref.U(i)) + std::fabs(ref.Vv(i)) + std::fabs(ref.W(i)));
        EXPECT_NEAR(fast.U(i), ref.U(i), tol) << s.name << " M=" << mach << " i=" << i;
        EXPECT_NEAR(fast.Vv(i), ref.Vv(i), tol) << s.name << " M=" << mach << " i=" << i;
        EXPECT_NEAR(fast.W(i), ref.W(i), tol) << s.name << " M=" << mach << " i=" << i;
      }
      // The AIC entry at the two control points (the last two points).
      const std::size_t m = pts.size();
      std::vector<double> nx(m, n[0]), ny(m, n[1]), nz(m, n[2]), tile(m, NAN);
      fk::normalwash_tile_supersonic(panel.view(), pts.view(), fk::Normals{m, nx.data(), ny.data(), nz.data()},
                                     mach, fk::Block{0, m, 0, 1}, tile.data(), m);
      for (std::size_t i = m - 2; i < m; ++i) {
        const double expect = n[1] * ref.Vv(i) + n[2] * ref.W(i);
        EXPECT_NEAR(tile[i], expect, 1e-10 * (1.0 + std::fabs(expect))) << s.name << " M=" << mach;
        EXPECT_LT(tile[i], 0.0) << s.name << " M=" << mach;  // a loaded panel's own downwash
      }
    }
  }
}
