// Splines (structure/spline.hpp) against what the interpolants must reproduce exactly, by
// construction, and against closed forms:
//  * infinite plate spline (Harder & Desmarais, J. Aircraft 9(2), 1972): the plane
//    a0 + a1 x + a2 y is part of the interpolant and the point forces obey the three
//    equilibrium conditions, so constant and linear fields are reproduced exactly, with
//    exact slopes; the spline interpolates the data at the structural points; the
//    interpolant does not depend on the length unit; for a smooth field the error falls as
//    the points get denser (thin-plate spline approximation order h^2: Powell, "The
//    uniform convergence of thin plate spline interpolation in two dimensions", Numer.
//    Math. 68, 1994).
//  * beam spline: rigid-body motion and the beam kinematics of the Euler-Bernoulli element
//    (Przemieniecki 1968, ch. 5: linear axial and torsion fields, cubic Hermite
//    transverse deflection), rigid attachment u(P) = u(S) + theta x (P - S);
//    linear interpolation of a parabola misses it by kappa L^2 / 8 at mid-element.
//  * load transfer by virtual work (F . T q = (T^T F) . q) and, on rigid-body motions,
//    conservation of total force and moment.
// Tolerances are relative to the size of the field compared, stated in each test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "flexstab/core/error.hpp"
#include "flexstab/structure/beam_assembly.hpp"
#include "flexstab/structure/spline.hpp"

using namespace flexstab;
using namespace flexstab::structure;

namespace {

// A wing-like plane with 5 deg dihedral and 3 deg incidence, offset from the origin: the
// projection onto a tilted plane is part of what is tested.
SplinePlane tilted_plane() {
  const double g = 5.0 * M_PI / 180.0, a = 3.0 * M_PI / 180.0;
  SplinePlane pl;
  pl.origin = Vec3(12.0, 1.0, -0.5);
  pl.x_axis = Vec3(std::cos(a), 0.0, -std::sin(a));
  pl.normal = Vec3(std::sin(a), -std::sin(g), std::cos(a) * std::cos(g));  // not unit, not exactly orthogonal
  return pl;
}

struct PlaneFrame {
  Vec3 o, n, ex, ey;
};
PlaneFrame frame(const SplinePlane& pl) {
  PlaneFrame f;
  f.o = pl.origin;
  f.n = pl.normal.normalized();
  f.ex = (pl.x_axis - pl.x_axis.dot(f.n) * f.n).normalized();
  f.ey = f.n.cross(f.ex);
  return f;
}

// Points over a trapezoid (root chord 6 m, tip 2 m, span 20 m) in the plane, with
// out-of-plane noise that the projection must remove. Uniformly random points: these have
// close pairs, as no structural grid does; used for the aerodynamic points.
std::vector<Vec3> scattered(const PlaneFrame& f, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), z(-0.3, 0.3);
  std::vector<Vec3> p;
  for (int k = 0; k < count; ++k) {
    const double eta = u(gen), chord = 6.0 - 4.0 * eta, xle = 8.0 * eta;
    const double x = xle + chord * u(gen), y = 20.0 * eta;
    p.push_back(f.o + x * f.ex + y * f.ey + z(gen) * f.n);
  }
  return p;
}

// Structural points: a jittered grid over the same trapezoid, `chordwise` x `spanwise`
// cells with each point moved randomly by up to 0.4 of its cell (scattered, but with the
// separation of a real structural grid: see PlateSpline.ClusteredPoints for the rest).
std::vector<Vec3> jittered(const PlaneFrame& f, int chordwise, int spanwise, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> j(-0.4, 0.4), z(-0.3, 0.3);
  std::vector<Vec3> p;
  for (int s = 0; s < spanwise; ++s)
    for (int c = 0; c < chordwise; ++c) {
      const double eta = (s + 0.5 + j(gen)) / spanwise, xi = (c + 0.5 + j(gen)) / chordwise;
      const double chord = 6.0 - 4.0 * eta, xle = 8.0 * eta;
      p.push_back(f.o + (xle + chord * xi) * f.ex + 20.0 * eta * f.ey + z(gen) * f.n);
    }
  return p;
}

Eigen::VectorXd field(const PlaneFrame& f, const std::vector<Vec3>& pts, double c0, double c1, double c2) {
  Eigen::VectorXd w(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k)
    w(k) = c0 + c1 * (pts[k] - f.o).dot(f.ex) + c2 * (pts[k] - f.o).dot(f.ey);
  return w;
}

double rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / b.lpNorm<Eigen::Infinity>();
}

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Nodal DOFs (u, theta per node) of the rigid motion u = t + w x (X - ref), theta = w.
Eigen::VectorXd rigid_dofs(const std::vector<Vec3>& nodes, const Vec3& t, const Vec3& w, const Vec3& ref) {
  Eigen::VectorXd q(6 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    q.segment<3>(6 * i) = t + w.cross(nodes[i] - ref);
    q.segment<3>(6 * i + 3) = w;
  }
  return q;
}

// A kinked elastic axis: inboard along y, then 10 deg sweep and 6 deg dihedral.
std::vector<Vec3> kinked_axis() {
  return {Vec3(10, 0, 0), Vec3(10.2, 2, 0), Vec3(10.4, 4, 0.05), Vec3(11.2, 8.5, 0.5), Vec3(12.0, 13, 0.97)};
}

// Aerodynamic points around it: fore and aft of the axis, above and below, beyond both
// ends (root side y < 0, outboard of the tip) and near the kink.
std::vector<Vec3> points_around_axis() {
  std::vector<Vec3> p;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> x(7.0, 15.0), y(-1.5, 14.5), z(-0.7, 1.5);
  for (int k = 0; k < 60; ++k) p.emplace_back(x(gen), y(gen), z(gen));
  p.emplace_back(10.4, 4.0, 0.05);  // on a node (the kink)
  p.emplace_back(9.0, -2.0, 0.0);   // before the root
  p.emplace_back(13.0, 16.0, 1.2);  // beyond the tip
  return p;
}

}  // namespace

// ----------------------------------------------------------------------------------------
// Infinite plate spline
// ----------------------------------------------------------------------------------------

TEST(PlateSpline, ReproducesConstantAndLinearFieldsAndTheirSlopes) {
  // Source: the plane a0 + a1 x + a2 y is in the interpolant (H&D eq. 3); tolerance 1e-12
  // relative to the field's largest value (slopes: to the largest coefficient).
  const SplinePlane pl = tilted_plane();
  const PlaneFrame f = frame(pl);
  const auto s = jittered(f, 5, 8, 1), a = scattered(f, 200, 2);
  const SurfaceSpline sp = infinite_plate_spline(s, a, pl);
  ASSERT_EQ(sp.G.rows(), 200);
  ASSERT_EQ(sp.G.cols(), 40);
  double worst = 0, worst_slope = 0;
  for (const auto& c : {Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d(0, 1.0, 0), Eigen::Vector3d(0, 0, 1.0),
                        Eigen::Vector3d(0.3, -0.02, 0.05)}) {
    const Eigen::VectorXd ws = field(f, s, c(0), c(1), c(2)), wa = field(f, a, c(0), c(1), c(2));
    worst = std::max(worst, rel(sp.G * ws, wa));
    const double cmax = c.cwiseAbs().maxCoeff();
    worst_slope = std::max(worst_slope, ((sp.dGdx * ws).array() - c(1)).abs().maxCoeff() / cmax);
    worst_slope = std::max(worst_slope, ((sp.dGdy * ws).array() - c(2)).abs().maxCoeff() / cmax);
  }
  std::printf("linear field: value error %.2e, slope error %.2e (relative)\n", worst, worst_slope);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_slope, 1e-12);
}

TEST(PlateSpline, ClusteredPoints) {
  // Uniformly random structural points (close pairs: the kernel block's conditioning is
  // worse than on any structural grid). Source as above; tolerances: linear fields and
  // slopes 1e-12 relative (the plane's reproduction does not depend on the conditioning,
  // spline.cpp), interpolation at the points |G - I| < 1e-9 (it does).
  const SplinePlane pl = tilted_plane();
  const PlaneFrame f = frame(pl);
  const auto s = scattered(f, 60, 21), a = scattered(f, 100, 22);
  const SurfaceSpline sp = infinite_plate_spline(s, a, pl);
  const Eigen::VectorXd ws = field(f, s, 0.3, -0.02, 0.05), wa = field(f, a, 0.3, -0.02, 0.05);
  const double ev = rel(sp.G * ws, wa);
  const double es = std::max(((sp.dGdx * ws).array() + 0.02).abs().maxCoeff(), ((sp.dGdy * ws).array() - 0.05).abs().maxCoeff()) / 0.3;
  const SurfaceSpline at = infinite_plate_spline(s, s, pl);
  const double ei = (at.G - Eigen::MatrixXd::Identity(60, 60)).cwiseAbs().maxCoeff();
  std::printf("clustered: linear value %.2e, slope %.2e, max |G - I| %.2e\n", ev, es, ei);
  EXPECT_LT(ev, 1e-12);
  EXPECT_LT(es, 1e-12);
  EXPECT_LT(ei, 1e-9);
}

TEST(PlateSpline, InterpolatesTheDataAtTheStructuralPoints) {
  // Source: the plate passes through the points when there is no attachment flexibility
  // (H&D eq. 5 with the kernel 0 on the diagonal): G = I there. Tolerance 1e-11 absolute
  // on the entries of G (the entries are O(1)).
  const SplinePlane pl = tilted_plane();
  const PlaneFrame f = frame(pl);
  const auto s = jittered(f, 5, 10, 3);
  const SurfaceSpline sp = infinite_plate_spline(s, s, pl);
  const double err = (sp.G - Eigen::MatrixXd::Identity(50, 50)).cwiseAbs().maxCoeff();
  std::printf("G at the structural points: max |G - I| = %.2e\n", err);
  EXPECT_LT(err, 1e-11);
}

TEST(PlateSpline, IndependentOfTheLengthUnit) {
  // Source: r^2 ln r^2 changes by a multiple of r^2 under a change of unit, which the
  // equilibrium conditions reduce to a constant (spline.cpp); G is dimensionless and must
  // not change, the slopes scale as 1/unit. Tolerance 1e-10 relative.
  const SplinePlane pl = tilted_plane();
  const PlaneFrame f = frame(pl);
  const auto s = jittered(f, 5, 6, 4), a = scattered(f, 80, 5);
  SplinePlane mm = pl;
  mm.origin *= 1000.0;
  std::vector<Vec3> s_mm, a_mm;
  for (const auto& p : s) s_mm.push_back(1000.0 * p);
  for (const auto& p : a) a_mm.push_back(1000.0 * p);
  const SurfaceSpline m = infinite_plate_spline(s, a, pl), k = infinite_plate_spline(s_mm, a_mm, mm);
  const double dG = (m.G - k.G).cwiseAbs().maxCoeff() / m.G.cwiseAbs().maxCoeff();
  const double dS = (m.dGdx - 1000.0 * k.dGdx).cwiseAbs().maxCoeff() / m.dGdx.cwiseAbs().maxCoeff();
  std::printf("m vs mm: G %.2e, dG/dx %.2e (relative)\n", dG, dS);
  EXPECT_LT(dG, 1e-10);
  EXPECT_LT(dS, 1e-10);
}

TEST(PlateSpline, SmoothFieldConvergesAsPointsAreAdded) {
  // Source: thin-plate spline interpolation converges at O(h^2) for smooth fields (Powell
  // 1994); here a 1-by-1 square sampled on k x k grids, k = 5, 9, 17, 33 (h halves), field
  // w = sin(2x) cos(1.5y) + 0.5 x y, error measured at 400 scattered interior points (away
  // from the boundary band where the spline is least accurate). Bounds: the error must fall
  // by at least a factor 2.5 per halving of h (h^2 would be 4) and the finest below 1e-3 of
  // the field's range.
  auto w = [](double x, double y) { return std::sin(2 * x) * std::cos(1.5 * y) + 0.5 * x * y; };
  SplinePlane pl;  // z = 0, x along x
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  std::vector<Vec3> a;
  for (int k = 0; k < 400; ++k) a.emplace_back(u(gen), u(gen), 0.0);
  Eigen::VectorXd wa(a.size()), sx(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    wa(k) = w(a[k].x(), a[k].y());
    sx(k) = 2 * std::cos(2 * a[k].x()) * std::cos(1.5 * a[k].y()) + 0.5 * a[k].y();
  }
  std::vector<double> err, serr;
  for (int n : {5, 9, 17, 33}) {
    std::vector<Vec3> s;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) s.emplace_back(double(i) / (n - 1), double(j) / (n - 1), 0.0);
    Eigen::VectorXd ws(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) ws(k) = w(s[k].x(), s[k].y());
    const SurfaceSpline sp = infinite_plate_spline(s, a, pl);
    err.push_back((sp.G * ws - wa).lpNorm<Eigen::Infinity>());
    serr.push_back((sp.dGdx * ws - sx).lpNorm<Eigen::Infinity>());
    std::printf("grid %2d x %2d: max value error %.3e, max slope error %.3e\n", n, n, err.back(), serr.back());
  }
  for (std::size_t k = 1; k < err.size(); ++k) {
    EXPECT_LT(err[k], err[k - 1] / 2.5) << "level " << k;
    EXPECT_LT(serr[k], serr[k - 1]) << "level " << k;
  }
  EXPECT_LT(err.back(), 1e-3 * wa.maxCoeff() - 1e-3 * wa.minCoeff());
}

TEST(PlateSpline, SmoothingKeepsLinearFieldsAndReleasesTheData) {
  // Source: with attachment flexibility the linear solution F = 0 still solves the system
  // (spline.hpp), but the spline no longer passes through non-linear data. Tolerances:
  // 1e-12 relative for the linear field; the data misfit must exceed 1e-6 of the field.
  const SplinePlane pl = tilted_plane();
  const PlaneFrame f = frame(pl);
  const auto s = jittered(f, 5, 8, 6);
  const SurfaceSpline sp = infinite_plate_spline(s, s, pl, {.smoothing = 0.05});
  const Eigen::VectorXd lin = field(f, s, 0.2, 0.01, -0.03);
  EXPECT_LT(rel(sp.G * lin, lin), 1e-12);
  Eigen::VectorXd quad(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) quad(k) = std::pow((s[k] - f.o).dot(f.ey) / 20.0, 2);
  const double misfit = rel(sp.G * quad, quad);
  std::printf("smoothing 0.05: linear %.2e, quadratic data misfit %.2e\n", rel(sp.G * lin, lin), misfit);
  EXPECT_GT(misfit, 1e-6);
}

TEST(PlateSpline, LoadTransferConservesForceAndMoments) {
  // Source: virtual work f_a . G w_s = (G^T f_a) . w_s, with w_s = 1, x, y the constant and
  // linear fields G reproduces: total force and the moments about both in-plane axes are
  // conserved. Tolerance 1e-12 relative to sum |f| (and sum |f| times the largest lever).
  const SplinePlane pl = tilted_plane();
  const PlaneFrame f = frame(pl);
  const auto s = jittered(f, 5, 7, 8), a = scattered(f, 120, 9);
  const SurfaceSpline sp = infinite_plate_spline(s, a, pl);
  std::mt19937 gen(3);
  std::normal_distribution<double> nd;
  Eigen::VectorXd fa(a.size());
  for (auto& v : fa) v = 1000.0 * nd(gen);
  const Eigen::VectorXd fs = surface_spline_loads(sp, fa);
  const double scale = fa.cwiseAbs().sum();
  EXPECT_LT(std::abs(fs.sum() - fa.sum()), 1e-12 * scale);
  for (auto c : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)}) {
    const Eigen::VectorXd xs = field(f, s, 0, c(1), c(2)), xa = field(f, a, 0, c(1), c(2));
    const double lever = xa.cwiseAbs().maxCoeff();
    EXPECT_LT(std::abs(fs.dot(xs) - fa.dot(xa)), 1e-12 * scale * lever);
  }
  EXPECT_THROW(surface_spline_loads(sp, Eigen::VectorXd::Ones(3)), InputError);
}

TEST(PlateSpline, RefusesInputsItCannotBuildFrom) {
  // Source: the linear part needs 3 non-collinear points (H&D eq. 6 is singular otherwise).
  SplinePlane pl;
  const std::vector<Vec3> a = {Vec3(0.5, 0.5, 0)};
  EXPECT_THROW(infinite_plate_spline({}, a, pl), InputError);
  EXPECT_THROW(infinite_plate_spline({Vec3(0, 0, 0), Vec3(1, 0, 0)}, a, pl), InputError);
  // Collinear in the plane (different heights do not help: they are projected away).
  EXPECT_THROW(infinite_plate_spline({Vec3(0, 0, 0), Vec3(1, 1, 3), Vec3(2, 2, -1), Vec3(3, 3, 0)}, a, pl), InputError);
  const std::vector<Vec3> tri = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  EXPECT_THROW(infinite_plate_spline(tri, {}, pl), InputError);
  EXPECT_THROW(infinite_plate_spline({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 2)}, a, pl), InputError);
  EXPECT_THROW(infinite_plate_spline({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, NAN)}, a, pl), InputError);
  SplinePlane bad = pl;
  bad.x_axis = Vec3(0, 0, 2);  // along the normal
  EXPECT_THROW(infinite_plate_spline(tri, a, bad), InputError);
  bad = pl;
  bad.normal = Vec3::Zero();
  EXPECT_THROW(infinite_plate_spline(tri, a, bad), InputError);
  EXPECT_THROW(infinite_plate_spline(tri, a, pl, {.smoothing = -1.0}), InputError);
  // Three points are enough: the spline is then the plane through them.
  const SurfaceSpline sp = infinite_plate_spline(tri, a, pl);
  EXPECT_NEAR((sp.G * Eigen::Vector3d(1, 2, 3))(0), 1 + 0.5 * 1 + 0.5 * 2, 1e-14);
}

// ----------------------------------------------------------------------------------------
// Beam spline
// ----------------------------------------------------------------------------------------

TEST(BeamSpline, ReproducesRigidBodyMotionOffTheAxis) {
  // Source: rigid attachment of a rigid motion, u(P) = t + w x (P - ref), theta = w, for
  // each of the 6 unit motions and a combined one, points off a kinked axis and beyond its
  // ends, both interpolations. Tolerance 1e-12 relative to max |u| over the points.
  const auto nodes = kinked_axis();
  const auto pts = points_around_axis();
  const Vec3 ref(11.0, 5.0, 0.3);
  for (auto interp : {BeamInterpolation::Hermite, BeamInterpolation::Linear}) {
    const BeamSpline sp = beam_spline(nodes, pts, interp);
    ASSERT_EQ(sp.translation.rows(), 3 * static_cast<int>(pts.size()));
    ASSERT_EQ(sp.translation.cols(), 6 * static_cast<int>(nodes.size()));
    double worst = 0;
    for (int m = 0; m < 7; ++m) {
      Vec3 t = Vec3::Zero(), w = Vec3::Zero();
      if (m < 3) t(m) = 1.0;
      else if (m < 6) w(m - 3) = 1.0;
      else t = Vec3(0.1, -0.2, 0.3), w = Vec3(0.01, 0.02, -0.015);
      const Eigen::VectorXd q = rigid_dofs(nodes, t, w, ref);
      Eigen::VectorXd exact(3 * pts.size()), rot(3 * pts.size());
      for (std::size_t p = 0; p < pts.size(); ++p) {
        exact.segment<3>(3 * p) = t + w.cross(pts[p] - ref);
        rot.segment<3>(3 * p) = w;
      }
      worst = std::max(worst, rel(sp.translation * q, exact));
      worst = std::max(worst, rel(sp.rotation * q, rot));
    }
    std::printf("%s: rigid-body error %.2e\n", interp == BeamInterpolation::Hermite ? "Hermite" : "linear", worst);
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(BeamSpline, AttachesToTheNearestPointAndToTheEndsBeyondThem) {
  // Source: the definition (spline.hpp). Exact to 1e-14 m.
  const auto nodes = kinked_axis();
  const std::vector<Vec3> pts = {Vec3(9.0, -2.0, 0.0), Vec3(13.0, 16.0, 1.2), Vec3(10.1, 1.0, 0.0) + Vec3(1, -0.1, 0).normalized()};
  const BeamSpline sp = beam_spline(nodes, pts);
  EXPECT_LT((sp.attachment[0] - nodes.front()).norm(), 1e-14);
  EXPECT_EQ(sp.segment[0], 0);
  EXPECT_EQ(sp.station[0], 0.0);
  EXPECT_LT((sp.attachment[1] - nodes.back()).norm(), 1e-14);
  EXPECT_EQ(sp.station[1], 1.0);
  EXPECT_LT((sp.attachment[2] - Vec3(10.1, 1.0, 0.0)).norm(), 1e-14);
  EXPECT_NEAR(sp.station[2], 0.5, 1e-14);
  // An end-attached point follows the end node's 6 DOFs only.
  EXPECT_EQ(sp.point_translation(1).leftCols(6 * 4).cwiseAbs().maxCoeff(), 0.0);
}

TEST(BeamSpline, ReproducesBeamKinematics) {
  // Source: Euler-Bernoulli element fields (Przemieniecki ch. 5). Straight axis along x,
  // 4 elements of 2 m; points on the axis and 1.5 m fore/aft of it (y). Fields:
  //  (a) axial stretch u_x = eps x (linear), (b) linear twist theta_x = k x: points off the
  //  axis move w = theta_x y, (c) pure bending w = kappa x^2 / 2, theta_y = -kappa x,
  //  (d) cubic deflection w = c x^3, theta_y = -3 c x^2 (translation on the axis only: the
  //  rotation is quadratic and interpolated linearly). Hermite: all exact to 1e-12 relative.
  //  Linear: (a), (b) exact; (c) misses kappa L^2 / 8 at mid-element (closed form for the
  //  chord of a parabola), to 1e-12 relative.
  std::vector<Vec3> nodes;
  for (int i = 0; i <= 4; ++i) nodes.emplace_back(2.0 * i, 0, 0);
  std::vector<Vec3> on, off;
  for (int k = 0; k <= 16; ++k) {
    on.emplace_back(0.5 * k, 0, 0);
    off.emplace_back(0.5 * k, (k % 2 ? 1.5 : -1.5), 0);
  }
  const double eps = 1e-3, kt = 0.02, kappa = 0.01, c = 1e-3;
  auto nodal = [&](auto f) {
    Eigen::VectorXd q(30);
    for (int i = 0; i <= 4; ++i) q.segment<6>(6 * i) = f(nodes[i].x());
    return q;
  };
  using V6 = Eigen::Matrix<double, 6, 1>;
  const Eigen::VectorXd qa = nodal([&](double x) { V6 v = V6::Zero(); v(0) = eps * x; return v; });
  const Eigen::VectorXd qb = nodal([&](double x) { V6 v = V6::Zero(); v(3) = kt * x; return v; });
  const Eigen::VectorXd qc = nodal([&](double x) { V6 v = V6::Zero(); v(2) = kappa * x * x / 2; v(4) = -kappa * x; return v; });
  const Eigen::VectorXd qd = nodal([&](double x) { V6 v = V6::Zero(); v(2) = c * x * x * x; v(4) = -3 * c * x * x; return v; });
  auto comp = [](const Eigen::VectorXd& u, int c) {
    Eigen::VectorXd r(u.size() / 3);
    for (int p = 0; p < r.size(); ++p) r(p) = u(3 * p + c);
    return r;
  };
  auto sample = [](const std::vector<Vec3>& pts, auto f) {
    Eigen::VectorXd r(pts.size());
    for (std::size_t p = 0; p < pts.size(); ++p) r(p) = f(pts[p]);
    return r;
  };
  const BeamSpline hon = beam_spline(nodes, on), hoff = beam_spline(nodes, off);
  const BeamSpline lon = beam_spline(nodes, on, BeamInterpolation::Linear);
  const BeamSpline loff = beam_spline(nodes, off, BeamInterpolation::Linear);
  const Eigen::VectorXd stretch = sample(off, [&](const Vec3& p) { return eps * p.x(); });
  const Eigen::VectorXd twist = sample(off, [&](const Vec3& p) { return kt * p.x() * p.y(); });
  const Eigen::VectorXd bend = sample(off, [&](const Vec3& p) { return kappa * p.x() * p.x() / 2; });
  const Eigen::VectorXd slope = sample(off, [&](const Vec3& p) { return -kappa * p.x(); });
  const Eigen::VectorXd cubic = sample(on, [&](const Vec3& p) { return c * std::pow(p.x(), 3); });
  for (const BeamSpline* s : {&hoff, &loff}) {
    EXPECT_LT(rel(comp(s->translation * qa, 0), stretch), 1e-12);
    EXPECT_LT(rel(comp(s->translation * qb, 2), twist), 1e-12);
    EXPECT_LT(rel(comp(s->rotation * qb, 0), sample(off, [&](const Vec3& p) { return kt * p.x(); })), 1e-12);
  }
  // Pure bending, Hermite: deflection and slope exact off the axis (the chordwise offset
  // carries no bending rotation component).
  EXPECT_LT(rel(comp(hoff.translation * qc, 2), bend), 1e-12);
  EXPECT_LT(rel(comp(hoff.rotation * qc, 1), slope), 1e-12);
  EXPECT_LT(rel(comp(hon.translation * qd, 2), cubic), 1e-12);
  std::printf("Hermite bending error %.2e, cubic %.2e\n", rel(comp(hoff.translation * qc, 2), bend),
              rel(comp(hon.translation * qd, 2), cubic));
  // Linear: exact at nodes, kappa L^2 / 8 short at mid-element (x = 1, 3, 5, 7).
  const Eigen::VectorXd wl = comp(lon.translation * qc, 2);
  for (int k = 0; k <= 16; ++k) {
    const double x = 0.5 * k, exact = kappa * x * x / 2;
    const double expected_gap = (k % 4 == 0) ? 0.0 : (k % 4 == 2 ? kappa * 4.0 / 8 : kappa * 0.5 * 1.5 / 2);
    EXPECT_NEAR(wl(k) - exact, expected_gap, 1e-12 * kappa * 64) << "x = " << x;
  }
}

TEST(BeamSpline, LoadTransferIsTheTransposeAndConservesForceAndMoment) {
  // Source: virtual work, F . (T q) = (T^T F) . q for every q (tolerance 1e-14 relative
  // to |F| |T q|); on rigid motions, which T reproduces exactly, the nodal loads have the
  // aerodynamic forces' resultant and moment about any point (1e-12 relative to sum |F|
  // and sum |F| times the largest lever).
  const auto nodes = kinked_axis();
  const auto pts = points_around_axis();
  const BeamSpline sp = beam_spline(nodes, pts);
  std::mt19937 gen(5);
  std::normal_distribution<double> nd;
  Eigen::VectorXd F(3 * pts.size()), q(6 * nodes.size());
  for (auto& v : F) v = 500.0 * nd(gen);
  for (auto& v : q) v = nd(gen);
  const Eigen::VectorXd Q = beam_spline_loads(sp, F);
  EXPECT_EQ((Q - sp.translation.transpose() * F).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd u = sp.translation * q;
  EXPECT_LT(std::abs(F.dot(u) - Q.dot(q)), 1e-14 * F.norm() * u.norm());
  std::printf("virtual work mismatch %.2e of |F||u|\n", std::abs(F.dot(u) - Q.dot(q)) / (F.norm() * u.norm()));
  for (const Vec3 O : {Vec3(0, 0, 0), Vec3(11, 5, 0.3), Vec3(-40, 100, 7)}) {
    Vec3 Fa = Vec3::Zero(), Ma = Vec3::Zero(), Fn = Vec3::Zero(), Mn = Vec3::Zero();
    double scale = 0, lever = 0;
    for (std::size_t p = 0; p < pts.size(); ++p) {
      const Vec3 f = F.segment<3>(3 * p);
      Fa += f;
      Ma += (pts[p] - O).cross(f);
      scale += f.norm();
      lever = std::max(lever, (pts[p] - O).norm());
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      Fn += Q.segment<3>(6 * i);
      Mn += (nodes[i] - O).cross(Vec3(Q.segment<3>(6 * i))) + Q.segment<3>(6 * i + 3);
    }
    EXPECT_LT((Fa - Fn).norm(), 1e-12 * scale);
    EXPECT_LT((Ma - Mn).norm(), 1e-12 * scale * lever);
  }
  // Normal forces: the normal displacement map's transpose, same conservation.
  std::vector<Vec3> normals;
  Eigen::VectorXd fn(pts.size());
  for (std::size_t p = 0; p < pts.size(); ++p) normals.emplace_back(0.1 * nd(gen), 0.1 * nd(gen), 2.0), fn(p) = nd(gen);
  const Eigen::MatrixXd Nmap = normal_displacement_map(sp, normals);
  Eigen::VectorXd F3(3 * pts.size());
  for (std::size_t p = 0; p < pts.size(); ++p) F3.segment<3>(3 * p) = fn(p) * normals[p].normalized();
  EXPECT_LT((Nmap.transpose() * fn - beam_spline_loads(sp, F3)).cwiseAbs().maxCoeff(), 1e-12 * fn.cwiseAbs().sum());
  EXPECT_THROW(beam_spline_loads(sp, Eigen::VectorXd::Ones(5)), InputError);
}

TEST(BeamSpline, NormalRotationOfARigidRotation) {
  // Source: a rigid rotation w turns a normal n into n + w x n. Tolerance 1e-14 absolute
  // (unit normals, w of order 0.01).
  const auto nodes = kinked_axis();
  const auto pts = points_around_axis();
  const BeamSpline sp = beam_spline(nodes, pts);
  std::vector<Vec3> normals(pts.size(), Vec3(0.05, -0.1, 1.0));
  const Vec3 w(0.01, -0.02, 0.005);
  const Eigen::VectorXd dn = normal_rotation_map(sp, normals) * rigid_dofs(nodes, Vec3(1, 2, 3), w, Vec3::Zero());
  for (std::size_t p = 0; p < pts.size(); ++p)
    EXPECT_LT((Vec3(dn.segment<3>(3 * p)) - w.cross(normals[p].normalized())).norm(), 1e-14);
  EXPECT_THROW(normal_rotation_map(sp, {}), InputError);
}

TEST(BeamSpline, OnAModelAxisWithTheExpansionToModelDofs) {
  // Source: the model's rigid-body modes (beam_assembly, u = theta x (x - ref)) mapped
  // through spline x expansion must be rigid motions at the aerodynamic points. Wing axis
  // (axis 1) jointed to a fuselage axis (axis 0), its root node the joint's slave.
  // Tolerance 1e-12 relative.
  BeamProperties p;
  p.EI1 = 1e6, p.EI2 = 1e7, p.GJ = 5e5, p.mass_per_length = 10, p.pitch_inertia = 1;
  ElasticAxis fus;
  fus.name = "fuselage";
  fus.nodes = {Vec3(0, 0, 0), Vec3(5, 0, 0), Vec3(10, 0, 0)};
  fus.elements.assign(2, p);
  fus.plane_normal = Vec3::UnitY();
  ElasticAxis wing;
  wing.name = "wing";
  wing.nodes = {Vec3(5, 0.5, 0), Vec3(5.5, 4, 0.2), Vec3(6, 8, 0.4)};
  wing.elements.assign(2, p);
  BeamModel model;
  model.add_axis(fus);
  model.add_axis(wing);
  model.add_joint({0, 1}, {1, 0});
  const AssembledModel a = assemble(model);
  const std::vector<Vec3> pts = {Vec3(4, 1, 0), Vec3(6.5, 3, 0.1), Vec3(7, 8.5, 0.5), Vec3(5.2, 6, 0.3)};
  const BeamSpline sp = beam_spline(model, 1, pts);
  ASSERT_EQ(sp.translation.cols(), 6 * model.node_count());
  EXPECT_EQ(sp.translation.leftCols(18).cwiseAbs().maxCoeff(), 0.0);  // fuselage columns
  const Vec3 ref(1, 2, 3);
  const Eigen::MatrixXd R = rigid_body_modes(a, ref);
  const Eigen::MatrixXd U = sp.translation * a.expansion() * R;
  for (int m = 0; m < 6; ++m) {
    Eigen::VectorXd exact(3 * pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k) {
      Vec3 t = Vec3::Zero(), w = Vec3::Zero();
      if (m < 3) t(m) = 1;
      else w(m - 3) = 1;
      exact.segment<3>(3 * k) = t + w.cross(pts[k] - ref);
    }
    EXPECT_LT(rel(U.col(m), exact), 1e-12) << "mode " << m;
  }
  EXPECT_THROW(beam_spline(model, 2, pts), InputError);
}

TEST(BeamSpline, RefusesInputsItCannotBuildFrom) {
  const std::vector<Vec3> pts = {Vec3(1, 1, 0)};
  EXPECT_THROW(beam_spline(std::vector<Vec3>{}, pts), InputError);
  EXPECT_THROW(beam_spline(std::vector<Vec3>{Vec3(0, 0, 0)}, pts), InputError);
  EXPECT_THROW(beam_spline({Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)}, pts), InputError);
  EXPECT_THROW(beam_spline({Vec3(0, 0, 0), Vec3(1, 0, 0)}, std::vector<Vec3>{}), InputError);
  EXPECT_THROW(beam_spline({Vec3(0, 0, 0), Vec3(1, 0, 0)}, {Vec3(0, INFINITY, 0)}), InputError);
  const BeamSpline sp = beam_spline({Vec3(0, 0, 0), Vec3(1, 0, 0)}, pts);
  EXPECT_THROW(normal_displacement_map(sp, {Vec3::Zero()}), InputError);
}

// ---------------------------------------------------------------------------------------
// Linear spline (NASTRAN SPLINE2): the free beam's own properties, each from its closed
// form: rigid-body planes reproduced for every attachment (the equilibrium conditions),
// the cubic Hermite interpolant between stations with the rotations rigidly attached (the
// unloaded Euler beam), linear deflection and constant twist beyond the ends (free ends),
// and the twist of grids at one station taken from their offsets when unattached.
namespace {
// Grid DOFs (w, theta about ex', theta about ey') of the plane w = c0 + c1 x' + c2 y':
// the slope dw/dy' is the rotation about ex', and -dw/dx' the rotation about ey'.
Eigen::VectorXd plane_dofs(const std::vector<Vec3>& pts, double c0, double c1, double c2) {
  Eigen::VectorXd d(3 * pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) d.segment<3>(3 * i) << c0 + c1 * pts[i].x() + c2 * pts[i].y(), c2, -c1;
  return d;
}
}  // namespace

TEST(LinearSpline, ReproducesRigidPlanesForEveryAttachment) {
  // Arrange: grids off the axis (a swept wing's fore and aft spar grids), axis basic y.
  const std::vector<Vec3> grids = {{0.3, 0.0, 0}, {-0.4, 0.1, 0}, {0.2, 2.0, 0}, {-0.5, 2.2, 0}, {0.1, 4.5, 0}};
  const std::vector<Vec3> aero = {{0.0, -1.0, 0}, {0.7, 1.3, 0}, {-0.2, 3.1, 0}, {0.4, 6.0, 0}};
  const Eigen::VectorXd d = plane_dofs(grids, 0.2, -0.7, 0.35);
  for (double f : {0.0, -1.0, 0.3}) {
    LinearSplineOptions o;
    o.dthx = f, o.dthy = f, o.dtor = 2.5;
    // Act
    const LinearSpline s = linear_spline(grids, aero, Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), o);
    // Assert (to 1e-10: rigid attachments at stations 0.1 apart make the system stiff;
    // 4e-12 is seen there, 1e-15 otherwise)
    const Eigen::VectorXd w = s.G * d, wx = s.dGdx * d, wy = s.dGdy * d;
    for (std::size_t p = 0; p < aero.size(); ++p) {
      EXPECT_NEAR(w(p), 0.2 - 0.7 * aero[p].x() + 0.35 * aero[p].y(), 1e-10) << "flexibility " << f;
      EXPECT_NEAR(wx(p), -0.7, 1e-10) << "flexibility " << f;
      EXPECT_NEAR(wy(p), 0.35, 1e-10) << "flexibility " << f;
    }
  }
}

TEST(LinearSpline, RigidlyAttachedRotationsGiveTheHermiteCubicAndLinearTwist) {
  // Arrange: three grids on the axis y' (basic -x here: a spline axis along the fuselage,
  // plane normal z), stations 0, 1, 2.5, with deflections, slopes and twists.
  const Vec3 O(1.0, 0.5, 0.0), ey(-1.0, 0.0, 0.0), n = Vec3::UnitZ();
  const double ys[3] = {0.0, 1.0, 2.5}, w[3] = {0.1, -0.2, 0.4}, s[3] = {0.3, 0.0, -0.5}, t[3] = {0.02, -0.01, 0.05};
  std::vector<Vec3> grids;
  Eigen::VectorXd d(9);
  for (int i = 0; i < 3; ++i) {
    grids.push_back(O + ys[i] * ey);
    d.segment<3>(3 * i) << w[i], s[i], t[i];
  }
  const Vec3 ex = ey.cross(n);
  const double at[5] = {-0.6, 0.4, 1.0, 1.9, 3.3}, off = 0.25;
  std::vector<Vec3> aero;
  for (double y : at) aero.push_back(O + y * ey + off * ex);
  // Act
  const LinearSpline sp = linear_spline(grids, aero, O, ey, n);
  const Eigen::VectorXd W = sp.G * d;
  // Assert: the closed forms, point by point.
  auto hermite = [&](int i, double y) {
    const double h = ys[i + 1] - ys[i], u = (y - ys[i]) / h;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u, h01 = -2 * u * u * u + 3 * u * u,
                 h11 = u * u * u - u * u;
    return h00 * w[i] + h10 * h * s[i] + h01 * w[i + 1] + h11 * h * s[i + 1];
  };
  auto twist = [&](double y) {
    if (y <= ys[0]) return t[0];
    if (y >= ys[2]) return t[2];
    const int i = y < ys[1] ? 0 : 1;
    return t[i] + (t[i + 1] - t[i]) * (y - ys[i]) / (ys[i + 1] - ys[i]);
  };
  auto bending = [&](double y) {
    if (y < ys[0]) return w[0] + s[0] * (y - ys[0]);  // free end: linear
    if (y > ys[2]) return w[2] + s[2] * (y - ys[2]);
    return hermite(y < ys[1] ? 0 : 1, y);
  };
  EXPECT_LT((sp.ex - ex).norm(), 1e-15);
  for (int p = 0; p < 5; ++p) EXPECT_NEAR(W(p), bending(at[p]) - off * twist(at[p]), 1e-12) << "y' = " << at[p];
  EXPECT_NEAR((sp.dGdx * d)(1), -twist(at[1]), 1e-12);
}

TEST(LinearSpline, GridsAtOneStationTakeTheTwistFromTheirOffsets) {
  // Arrange: the all-moving canard of the MSC FSW example (HA144A): two fuselage grids at
  // one station of the spanwise spline axis, 2.5 ahead and 7.5 behind it, DTHX 1.0 (the
  // fuselage roll, averaged), DTHY -1 (its pitch rotation not attached).
  const std::vector<Vec3> grids = {{-2.5, 0.0, 0.0}, {7.5, 0.0, 0.0}};
  const std::vector<Vec3> aero = {{-1.0, 1.0, 0.0}, {4.0, 3.0, 0.0}};
  LinearSplineOptions o;
  o.dthx = 1.0, o.dthy = -1.0;
  Eigen::VectorXd d(6);
  d << 0.1, 0.02, 0.7, 0.3, 0.04, -0.9;  // the pitch rotations (0.7, -0.9) are ignored
  // Act
  const LinearSpline s = linear_spline(grids, aero, Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), o);
  const Eigen::VectorXd w = s.G * d;
  // Assert: the chord through the two grids' deflections, rolled by the mean slope.
  for (int p = 0; p < 2; ++p) {
    const double chord = 0.1 + (0.3 - 0.1) * (aero[p].x() + 2.5) / 10.0;
    EXPECT_NEAR(w(p), chord + 0.03 * aero[p].y(), 1e-12);
  }
  // Without the slope attached nothing fixes the roll: refused, not guessed.
  o.dthx = -1.0;
  EXPECT_THROW(linear_spline(grids, aero, Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), o), InputError);
}
