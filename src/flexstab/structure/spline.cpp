#include "flexstab/structure/spline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexstab/core/error.hpp"

namespace flexstab::structure {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& expected, const std::string& found) {
  throw InputError("spline", 0, field, expected, found);
}

Mat3 cross_matrix(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

void require_finite(const std::vector<Vec3>& pts, const std::string& what) {
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!pts[i].allFinite()) bad(what + " point " + std::to_string(i), "finite coordinates", "NaN or infinity");
}

// Plate kernel phi(rho^2) = rho^2 ln rho^2 (Harder & Desmarais eq. 3 up to the factor
// 1/(16 pi D), absorbed into the point forces). Its limit at rho -> 0 is 0.
double kernel(double r2) { return r2 > 0.0 ? r2 * std::log(r2) : 0.0; }
// d/dxi of rho^2 ln rho^2 with rho^2 = dxi^2 + deta^2: 2 dxi (ln rho^2 + 1). Its limit at
// rho -> 0 is 0 (|dxi| <= rho and rho ln rho -> 0): the plate is smooth under a point force.
double kernel_slope(double d, double r2) { return r2 > 0.0 ? 2.0 * d * (std::log(r2) + 1.0) : 0.0; }

}  // namespace

SurfaceSpline infinite_plate_spline(const std::vector<Vec3>& structural, const std::vector<Vec3>& aero,
                                    const SplinePlane& plane, const SurfaceSplineOptions& options) {
  const int N = static_cast<int>(structural.size());
  const int M = static_cast<int>(aero.size());
  if (N < 3) bad("structural points", "at least 3 (the plane a0 + a1 x + a2 y needs them)", std::to_string(N));
  if (M == 0) bad("aerodynamic points", "at least 1", "none");
  require_finite(structural, "structural");
  require_finite(aero, "aerodynamic");
  if (!(options.smoothing >= 0.0) || !std::isfinite(options.smoothing))
    bad("smoothing", "a finite value >= 0", std::to_string(options.smoothing));
  if (!plane.origin.allFinite() || !plane.normal.allFinite() || !plane.x_axis.allFinite())
    bad("spline plane", "finite origin, normal and x axis", "NaN or infinity");
  if (plane.normal.norm() == 0.0) bad("spline plane normal", "a non-zero vector", "zero");
  const Vec3 n = plane.normal.normalized();
  Vec3 ex = plane.x_axis - plane.x_axis.dot(n) * n;
  if (ex.norm() <= 1e-9 * plane.x_axis.norm() || ex.norm() == 0.0)
    bad("spline plane x axis", "a direction not along the normal", "parallel to the normal");
  ex.normalize();
  const Vec3 ey = n.cross(ex);

  // In-plane coordinates, centred on the structural centroid and scaled by the radius of
  // gyration L of the structural points. Why: r^2 ln r^2 is not scale invariant (with
  // r = L rho it becomes L^2 (rho^2 ln rho^2 + rho^2 ln L^2)); the extra rho^2 term summed
  // with forces obeying the three equilibrium conditions is a constant, which the a0 of the
  // plane absorbs, so the interpolant itself does not change. The matrix does: in metres
  // (or millimetres) the kernel block is of order L^2 ln L^2 against the O(1) and O(L)
  // constraint rows, which wrecks the conditioning of the saddle-point system; in the
  // scaled coordinates every block is O(1). It also makes `smoothing` dimensionless.
  Eigen::MatrixXd ps(N, 2), pa(M, 2);
  for (int k = 0; k < N; ++k) ps.row(k) << (structural[k] - plane.origin).dot(ex), (structural[k] - plane.origin).dot(ey);
  for (int k = 0; k < M; ++k) pa.row(k) << (aero[k] - plane.origin).dot(ex), (aero[k] - plane.origin).dot(ey);
  const Eigen::RowVector2d centroid = ps.colwise().mean();
  ps.rowwise() -= centroid;
  pa.rowwise() -= centroid;
  const double L = std::sqrt(ps.squaredNorm() / N);
  if (!(L > 0.0)) bad("structural points", "at least 3 non-collinear points in the plane", "all at one point");
  ps /= L;
  pa /= L;

  // Collinearity: the second-moment matrix of the scaled points has trace 1; its smaller
  // eigenvalue is the mean square spread across the best-fit line.
  const Eigen::Matrix2d second = ps.transpose() * ps / N;
  const double spread = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(second).eigenvalues()(0)));
  if (spread < 1e-8)
    bad("structural points", "at least 3 non-collinear points in the plane",
        "points on one line (spread across it " + std::to_string(spread) + " of their extent)");
  if (options.smoothing == 0.0)
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j)
        if ((ps.row(i) - ps.row(j)).norm() < 1e-10)
          bad("structural points " + std::to_string(i) + " and " + std::to_string(j),
              "distinct points in the plane (or a smoothing > 0)", "the same projected point");

  // The symmetric saddle-point system of eqs. 5-6,
  //   [ K + s I   P ] [F]   [w]
  //   [ P^T       0 ] [a] = [0],   K_ij = phi(|p_i - p_j|^2), P = [1 xi eta],
  // solved by the null-space method: with P = [Q1 Q2] [R; 0] (Householder QR), the
  // equilibrium conditions P^T F = 0 hold for F = Q2 g exactly, and
  //   (Q2^T (K + s I) Q2) g = Q2^T w,   R a = Q1^T (w - (K + s I) F).
  // Q2^T K Q2 is positive definite: r^2 ln r^2 is conditionally positive definite of
  // order 2 (Micchelli, Constr. Approx. 2, 1986), i.e. positive on vectors that annihilate
  // the linear polynomials, for distinct points, and s >= 0 only adds to it. So a Cholesky
  // factorization applies, and a linear field w = P c, for which Q2^T w is round-off, gives
  // F at round-off: the plane is reproduced to the accuracy of the 3 x 3 QR, not of the
  // whole (indefinite, much worse conditioned) saddle-point matrix.
  Eigen::MatrixXd K(N, N), P(N, 3);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) K(i, j) = kernel((ps.row(i) - ps.row(j)).squaredNorm());
    K(i, i) += options.smoothing;
    P.row(i) << 1.0, ps(i, 0), ps(i, 1);
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(P);
  const Eigen::MatrixXd Q = qr.householderQ();
  const Eigen::MatrixXd Q1 = Q.leftCols(3), Q2 = Q.rightCols(N - 3);
  const Eigen::Matrix3d R = qr.matrixQR().topLeftCorner<3, 3>().triangularView<Eigen::Upper>();
  // CF: w -> F; Ca: w -> a.
  Eigen::MatrixXd CF = Eigen::MatrixXd::Zero(N, N);
  if (N > 3) {
    const Eigen::MatrixXd Mq = Q2.transpose() * K * Q2;
    const Eigen::LLT<Eigen::MatrixXd> llt(Mq);
    if (llt.info() != Eigen::Success)
      throw AnalysisError("infinite plate spline: the kernel matrix on the equilibrium subspace is not positive "
                          "definite (structural points too close for the precision)");
    CF = Q2 * llt.solve(Q2.transpose());
  }
  const Eigen::MatrixXd Ca =
      R.triangularView<Eigen::Upper>().solve(Q1.transpose() * (Eigen::MatrixXd::Identity(N, N) - K * CF));
  const int n3 = N + 3;
  Eigen::MatrixXd X(n3, N);
  X.topRows(N) = CF;
  X.bottomRows(3) = Ca;

  // Rows of the evaluation at the aerodynamic points, and their d/dxi, d/deta.
  Eigen::MatrixXd B(M, n3), Bx = Eigen::MatrixXd::Zero(M, n3), By = Eigen::MatrixXd::Zero(M, n3);
  for (int p = 0; p < M; ++p) {
    for (int j = 0; j < N; ++j) {
      const double dx = pa(p, 0) - ps(j, 0), dy = pa(p, 1) - ps(j, 1), r2 = dx * dx + dy * dy;
      B(p, j) = kernel(r2);
      Bx(p, j) = kernel_slope(dx, r2);
      By(p, j) = kernel_slope(dy, r2);
    }
    B(p, N) = 1.0;
    B(p, N + 1) = pa(p, 0);
    B(p, N + 2) = pa(p, 1);
    Bx(p, N + 1) = 1.0;
    By(p, N + 2) = 1.0;
  }
  SurfaceSpline out;
  out.G = B * X;
  // Chain rule: d/dx = (1/L) d/dxi.
  out.dGdx = (Bx * X) / L;
  out.dGdy = (By * X) / L;
  // Exact reproduction of the plane, restored after round-off. In exact arithmetic
  // G P = P_a (and dGdx P, dGdy P are the constant slopes); in floating point Q2^T P is
  // round-off, not zero, and the inverse of the kernel block amplifies it (measured in
  // tests/structure/test_spline.cpp before this step: 1e3..1e4 eps on jittered grids of 40
  // points, 1e5 eps on random points with close pairs). The rank-3 correction
  // G += (P_a - G P) P^+ (P^+ = R^-1 Q1^T, P^+ P = I) removes exactly that defect and is
  // itself of round-off size, so it leaves the interpolant otherwise unchanged. It matters
  // for the load transfer G^T f: total force and moments are conserved to round-off, not
  // to round-off times the conditioning.
  const Eigen::MatrixXd Pplus = R.triangularView<Eigen::Upper>().solve(Q1.transpose());
  Eigen::MatrixXd Pa(M, 3), Dx = Eigen::MatrixXd::Zero(M, 3), Dy = Eigen::MatrixXd::Zero(M, 3);
  Pa.col(0).setOnes();
  Pa.rightCols(2) = pa;
  Dx.col(1).setConstant(1.0 / L);
  Dy.col(2).setConstant(1.0 / L);
  out.G += (Pa - out.G * P) * Pplus;
  out.dGdx += (Dx - out.dGdx * P) * Pplus;
  out.dGdy += (Dy - out.dGdy * P) * Pplus;
  return out;
}

LinearSpline linear_spline(const std::vector<Vec3>& structural, const std::vector<Vec3>& aero, const Vec3& origin,
                           const Vec3& axis_y, const Vec3& normal, const LinearSplineOptions& o) {
  const int N = static_cast<int>(structural.size());
  if (N < 1) bad("linear spline structural points", "at least 1", "0");
  if (aero.empty()) bad("linear spline aerodynamic points", "at least 1", "0");
  require_finite(structural, "structural");
  require_finite(aero, "aerodynamic");
  if (!(o.dtor > 0.0)) bad("linear spline DTOR", "> 0", std::to_string(o.dtor));
  LinearSpline out;
  if (!(normal.norm() > 0.0) || !normal.allFinite()) bad("linear spline plane", "a nonzero normal", "zero");
  const Vec3 n = normal.normalized();
  const Vec3 yp = axis_y - n * n.dot(axis_y);
  if (!(yp.norm() > 1e-6 * axis_y.norm())) bad("linear spline axis", "a y axis not normal to the panel", "normal to it");
  out.normal = n;
  out.ey = yp.normalized();
  out.ex = out.ey.cross(n);
  // Scaled coordinates (X = x / L, Y = y / L, L the grids' extent) keep the cubic and the
  // constant columns of one size; deflections are scaled alike, slopes and twists are not.
  std::vector<double> X(N), Y(N);
  double L = 0.0;
  for (int i = 0; i < N; ++i) {
    X[i] = out.ex.dot(structural[i] - origin), Y[i] = out.ey.dot(structural[i] - origin);
    for (int j = 0; j < i; ++j) L = std::max({L, std::abs(Y[i] - Y[j]), std::abs(X[i] - X[j])});
  }
  if (!(L > 0.0)) L = 1.0;
  for (int i = 0; i < N; ++i) X[i] /= L, Y[i] /= L;
  const bool slopes = o.dthx >= 0.0, twists = o.dthy >= 0.0;
  const int nc = slopes ? N : 0, nt = twists ? N : 0, U = N + nc + nt + 3;
  const int iC = N, iT = N + nc, ia0 = N + nc + nt, ia1 = ia0 + 1, ib0 = ia0 + 2;
  const double dtor = o.dtor, fx = o.dthx / L, fy = o.dthy / L;
  auto g = [](double r) { return std::abs(r) * r * r / 12.0; };
  auto g1 = [](double r) { return r * std::abs(r) / 4.0; };
  auto g2 = [](double r) { return std::abs(r) / 2.0; };
  auto k = [dtor](double r) { return -0.5 * dtor * std::abs(r); };
  auto k1 = [dtor](double r) { return r > 0.0 ? -0.5 * dtor : r < 0.0 ? 0.5 * dtor : 0.0; };
  // Rows of w_b, w_b', theta, theta' at station y over the unknowns (F, C, T, a0, a1, b0).
  auto rows = [&](double y, Eigen::RowVectorXd& wb, Eigen::RowVectorXd& wb1, Eigen::RowVectorXd& th,
                  Eigen::RowVectorXd& th1) {
    wb.setZero(U), wb1.setZero(U), th.setZero(U), th1.setZero(U);
    for (int i = 0; i < N; ++i) {
      const double r = y - Y[i];
      wb(i) = g(r), wb1(i) = g1(r);
      th(i) = -X[i] * k(r), th1(i) = -X[i] * k1(r);
      if (slopes) wb(iC + i) = -g1(r), wb1(iC + i) = -g2(r);
      if (twists) th(iT + i) = k(r), th1(iT + i) = k1(r);
    }
    wb(ia0) = 1.0, wb(ia1) = y, wb1(ia1) = 1.0, th(ib0) = 1.0;
  };
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(U, U), B = Eigen::MatrixXd::Zero(U, 3 * N);
  Eigen::RowVectorXd wb, wb1, th, th1;
  for (int i = 0; i < N; ++i) {
    rows(Y[i], wb, wb1, th, th1);
    A.row(i) = wb - X[i] * th;  // the grid's deflection (scaled)
    B(i, 3 * i) = 1.0 / L;
    if (slopes) {
      A.row(iC + i) = wb1, A(iC + i, iC + i) += fx;
      B(iC + i, 3 * i + 1) = 1.0;
    }
    if (twists) {
      A.row(iT + i) = th, A(iT + i, iT + i) += fy;
      B(iT + i, 3 * i + 2) = 1.0;
    }
  }
  // Equilibrium of the free beam.
  for (int i = 0; i < N; ++i) {
    A(ia0, i) = 1.0;
    A(ia1, i) = Y[i];
    A(ib0, i) = -X[i];
    if (slopes) A(ia1, iC + i) = 1.0;
    if (twists) A(ib0, iT + i) = 1.0;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if (lu.rank() < U)
    bad("linear spline grids",
        "grids that determine the beam: two stations or more along the axis (or the slope attached with DTHX >= 0), "
        "and at one station either one grid or the twist and slope not both rigidly attached twice",
        std::to_string(N) + " grids, rank " + std::to_string(lu.rank()) + " of " + std::to_string(U));
  const Eigen::MatrixXd Z = lu.solve(B);
  const int M = static_cast<int>(aero.size());
  out.G.resize(M, 3 * N), out.dGdx.resize(M, 3 * N), out.dGdy.resize(M, 3 * N);
  for (int p = 0; p < M; ++p) {
    const double x = out.ex.dot(aero[p] - origin) / L, y = out.ey.dot(aero[p] - origin) / L;
    rows(y, wb, wb1, th, th1);
    out.G.row(p) = L * ((wb - x * th) * Z);
    out.dGdx.row(p) = -(th * Z);
    out.dGdy.row(p) = (wb1 - x * th1) * Z;
  }
  return out;
}

Eigen::VectorXd surface_spline_loads(const SurfaceSpline& s, const Eigen::VectorXd& f) {
  if (f.size() != s.G.rows())
    bad("aerodynamic normal forces", std::to_string(s.G.rows()) + " values", std::to_string(f.size()));
  return s.G.transpose() * f;
}

namespace {

// The 3 x 12 maps from (qa, qb) (6 DOFs per end node) to u(S) and theta(S) at station t.
void section_maps(const Vec3& a, const Vec3& b, double t, BeamInterpolation interp,
                  Eigen::Matrix<double, 3, 12>& Tu, Eigen::Matrix<double, 3, 12>& Tr) {
  const Mat3 I = Mat3::Identity();
  Tu.setZero();
  Tr.setZero();
  // Rotation: linear (the element's torsion shape function; for bending it is exact for
  // constant curvature, where the element's own slope is linear too).
  Tr.block<3, 3>(0, 3) = (1.0 - t) * I;
  Tr.block<3, 3>(0, 9) = t * I;
  if (interp == BeamInterpolation::Linear) {
    Tu.block<3, 3>(0, 0) = (1.0 - t) * I;
    Tu.block<3, 3>(0, 6) = t * I;
    return;
  }
  // Hermite: axial translation linear, transverse translation cubic with end values the
  // nodal transverse translations and end slopes d u_perp / dx = theta x e (a small
  // rotation theta turns the tangent e into e + theta x e): the Euler-Bernoulli element
  // field (Przemieniecki 1968, ch. 5; Cook et al. 2002, sec. 2.4).
  const Vec3 d = b - a;
  const double L = d.norm();
  const Vec3 e = d / L;
  const Mat3 axial = e * e.transpose(), perp = I - axial;
  const double t2 = t * t, t3 = t2 * t;
  const double H1 = 1 - 3 * t2 + 2 * t3, H2 = t - 2 * t2 + t3, H3 = 3 * t2 - 2 * t3, H4 = t3 - t2;
  const Mat3 slope = -cross_matrix(e);  // theta x e = -[e]x theta
  Tu.block<3, 3>(0, 0) = (1.0 - t) * axial + H1 * perp;
  Tu.block<3, 3>(0, 3) = H2 * L * slope;
  Tu.block<3, 3>(0, 6) = t * axial + H3 * perp;
  Tu.block<3, 3>(0, 9) = H4 * L * slope;
}

// Columns of axis node i in the output (global column block).
BeamSpline build_beam_spline(const std::vector<Vec3>& nodes, const std::vector<int>& column_block, int blocks,
                             const std::vector<Vec3>& aero, BeamInterpolation interp) {
  const int nn = static_cast<int>(nodes.size());
  const int M = static_cast<int>(aero.size());
  if (nn < 2) bad("beam spline axis", "at least 2 nodes", std::to_string(nn));
  if (M == 0) bad("aerodynamic points", "at least 1", "none");
  require_finite(nodes, "axis");
  require_finite(aero, "aerodynamic");
  double extent = 0.0;
  for (int i = 0; i + 1 < nn; ++i) extent = std::max(extent, (nodes[i + 1] - nodes[i]).norm());
  for (int i = 0; i + 1 < nn; ++i)
    if ((nodes[i + 1] - nodes[i]).norm() <= 1e-12 * extent || extent == 0.0)
      bad("beam spline axis segment " + std::to_string(i), "two distinct nodes", "zero length");

  BeamSpline out;
  out.translation = Eigen::MatrixXd::Zero(3 * M, 6 * blocks);
  out.rotation = Eigen::MatrixXd::Zero(3 * M, 6 * blocks);
  out.attachment.resize(M);
  out.segment.resize(M);
  out.station.resize(M);
  for (int p = 0; p < M; ++p) {
    const Vec3& P = aero[p];
    // Nearest point of the polyline: each segment's projection clamped to the segment,
    // the smallest distance wins (strictly, so ties go to the lower segment). Clamping is
    // also what attaches points beyond the ends to the end nodes.
    int best = 0;
    double best_t = 0.0, best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i + 1 < nn; ++i) {
      const Vec3 d = nodes[i + 1] - nodes[i];
      const double t = std::clamp((P - nodes[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const double dist = (P - (nodes[i] + t * d)).norm();
      if (dist < best_d) best = i, best_t = t, best_d = dist;
    }
    const Vec3 S = nodes[best] + best_t * (nodes[best + 1] - nodes[best]);
    Eigen::Matrix<double, 3, 12> Tu, Tr;
    section_maps(nodes[best], nodes[best + 1], best_t, interp, Tu, Tr);
    // Rigid attachment: u(P) = u(S) + theta(S) x (P - S) = u(S) - [P - S]x theta(S).
    const Eigen::Matrix<double, 3, 12> Tp = Tu - cross_matrix(P - S) * Tr;
    for (int end = 0; end < 2; ++end) {
      const int col = 6 * column_block[best + end];
      out.translation.block<3, 6>(3 * p, col) += Tp.middleCols<6>(6 * end);
      out.rotation.block<3, 6>(3 * p, col) += Tr.middleCols<6>(6 * end);
    }
    out.attachment[p] = S;
    out.segment[p] = best;
    out.station[p] = best_t;
  }
  return out;
}

}  // namespace

BeamSpline beam_spline(const std::vector<Vec3>& axis_nodes, const std::vector<Vec3>& aero,
                       BeamInterpolation interpolation) {
  std::vector<int> blocks(axis_nodes.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) blocks[i] = static_cast<int>(i);
  return build_beam_spline(axis_nodes, blocks, static_cast<int>(axis_nodes.size()), aero, interpolation);
}

BeamSpline beam_spline(const BeamModel& model, int axis, const std::vector<Vec3>& aero,
                       BeamInterpolation interpolation) {
  if (axis < 0 || axis >= model.axis_count())
    bad("beam spline axis", "an axis index 0.." + std::to_string(model.axis_count() - 1), std::to_string(axis));
  const ElasticAxis& ax = model.axis(axis);
  std::vector<int> blocks(ax.nodes.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) blocks[i] = model.global_node({axis, static_cast<int>(i)});
  return build_beam_spline(ax.nodes, blocks, model.node_count(), aero, interpolation);
}

Eigen::VectorXd beam_spline_loads(const BeamSpline& s, const Eigen::VectorXd& F) {
  if (F.size() != s.translation.rows())
    bad("aerodynamic forces", std::to_string(s.translation.rows()) + " values (3 per point)", std::to_string(F.size()));
  return s.translation.transpose() * F;
}

namespace {
void check_normals(const BeamSpline& s, const std::vector<Vec3>& normals) {
  if (static_cast<int>(normals.size()) != s.point_count())
    bad("normals", std::to_string(s.point_count()) + " (one per aerodynamic point)", std::to_string(normals.size()));
  for (std::size_t p = 0; p < normals.size(); ++p)
    if (!normals[p].allFinite() || normals[p].norm() == 0.0)
      bad("normal " + std::to_string(p), "a finite non-zero vector", "zero or non-finite");
}
}  // namespace

Eigen::MatrixXd normal_displacement_map(const BeamSpline& s, const std::vector<Vec3>& normals) {
  check_normals(s, normals);
  Eigen::MatrixXd N(s.point_count(), s.translation.cols());
  for (int p = 0; p < s.point_count(); ++p)
    N.row(p) = normals[p].normalized().transpose() * s.translation.middleRows(3 * p, 3);
  return N;
}

Eigen::MatrixXd normal_rotation_map(const BeamSpline& s, const std::vector<Vec3>& normals) {
  check_normals(s, normals);
  Eigen::MatrixXd D(3 * s.point_count(), s.rotation.cols());
  for (int p = 0; p < s.point_count(); ++p)
    D.middleRows(3 * p, 3) = -cross_matrix(normals[p].normalized()) * s.rotation.middleRows(3 * p, 3);
  return D;
}

}  // namespace flexstab::structure
