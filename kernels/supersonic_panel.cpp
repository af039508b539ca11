// Fast closed-form influence of Woodward constant-pressure panels in linearized steady
// supersonic flow (M > 1). Derivation, formulas and singular-point rules:
// docs/theory-supersonic-kernel.md. The slow quadrature version this is tested against is
// kernels/supersonic_panel_reference.cpp.
//
// Summary. In the panel frame (x streamwise, s spanwise along the panel, z normal) a panel
// of uniform load dCp is a doublet sheet with d(mu)/dx = K = V dCp / 2. Integrating the
// supersonic source kernel analytically in x leaves, for each of the two chordwise edges
// (leading edge +, trailing edge -), a one-dimensional integral along the edge over the part
// of it inside the field point's forward Mach cone. Those integrals are elementary; with
// X0 = streamwise distance from the edge at the field point's span station, m = dx/ds of
// the edge, a = X0 - m s, rho^2 = s^2 + z^2, f = sqrt(a^2 - B^2 rho^2), alpha = m^2 - B^2,
//   I_u = -sgn(z) [ atan2(|z| f, X0 s + m z^2) ]                         (P12u)
//   I_v = -z [ f / rho^2 ] - m I_u                                      (P12v)
//   I_w = -[ s f / rho^2 ] + m [ ln((a + f) / rho) ] + alpha J0,         (P12w)
//   J0 = int ds / f                                                     (P18),
// where [.] is the difference between the two ends of the edge interval (each end is a
// panel corner or a point where the edge pierces the Mach cone, f = 0). The velocity per
// unit dCp over V is (I_LE - I_TE) / (4 pi) (P13). alpha < 0: supersonic edge, alpha > 0:
// subsonic edge, alpha = 0: sonic edge; J0 is evaluated in a form that is continuous (and
// accurate) through alpha = 0.
#include "kernels/panel_influence.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace flexstab::kernels {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHuge = 1e300;        // stands for an infinite end of a half-line
constexpr double kGeomEps = 1e-12;     // singular-point scale, relative to the panel size
constexpr double kSonicBand = 1e-4;    // alpha / B^2 below which J0 uses the atanh form
constexpr std::size_t kChunk = 128;    // points per OpenMP work item
constexpr std::size_t kPanelRun = 64;  // consecutive panels per OpenMP work item

struct EdgeIntegrals { double u, v, w; };

// The per-panel constants both supersonic tiles need: the panel frame (t along the span,
// n = x-hat cross t), the edges' slopes and Mach-cone parameters, and the singular-point
// scales (docs, sec. 7: from the plane and the edge only). `degenerate`: no span, no
// influence.
struct SupersonicFrame {
  bool degenerate = true;
  double xa = 0, ya = 0, za = 0, xb = 0, yb = 0, zb = 0;
  double span = 0, ty = 0, tz = 0, xte_a = 0, xte_b = 0;
  double m_le = 0, m_te = 0, al_le = 0, al_te = 0, p_le = 0, p_te = 0;
  double eps_plane = 0, rho2_min = 0, eps_le = 0, eps_te = 0;

  SupersonicFrame() = default;
  SupersonicFrame(const Panels& panels, std::size_t j, double B2)
      : xa(panels.xa[j]), ya(panels.ya[j]), za(panels.za[j]), xb(panels.xb[j]), yb(panels.yb[j]), zb(panels.zb[j]) {
    const double ca = panels.ca[j], cb = panels.cb[j];
    const double dy = yb - ya, dz = zb - za;
    span = std::hypot(dy, dz);
    if (!(span > 0.0)) return;
    degenerate = false;
    ty = dy / span, tz = dz / span;
    xte_a = xa + ca, xte_b = xb + cb;
    m_le = (xb - xa) / span, m_te = (xte_b - xte_a) / span;
    al_le = m_le * m_le - B2, al_te = m_te * m_te - B2;
    p_le = std::sqrt(std::fabs(al_le)), p_te = std::sqrt(std::fabs(al_te));
    const double plane = span + std::fabs(ya) + std::fabs(yb) + std::fabs(za) + std::fabs(zb);
    eps_plane = kGeomEps * plane;
    rho2_min = eps_plane * eps_plane;
    eps_le = kGeomEps * (plane + std::fabs(xa) + std::fabs(xb));
    eps_te = kGeomEps * (plane + std::fabs(xte_a) + std::fabs(xte_b));
  }
  // Its leading edge is bit for bit the trailing edge of `prev` (chordwise neighbours):
  // the edge integrals, which depend on the edge alone, can be reused.
  bool follows(const SupersonicFrame& prev) const {
    return !prev.degenerate && ya == prev.ya && za == prev.za && yb == prev.yb && zb == prev.zb &&
           xa == prev.xte_a && xb == prev.xte_b;
  }
};

// atanh(sqrt(t))/sqrt(t) for 0 < t < 1, atan(sqrt(-t))/sqrt(-t) for t < 0, 1 at t = 0.
inline double atan_ratio(double t) {
  if (std::fabs(t) < 1e-12) return 1.0 + t / 3.0;
  if (t > 0.0) { const double r = std::sqrt(t); return std::atanh(r) / r; }
  const double r = std::sqrt(-t);
  return std::atan(r) / r;
}

// One chordwise edge seen from one field point: the part of the edge inside the point's
// forward Mach cone, [sl, sh], and the end-point quantities every edge integral needs.
//  X0: x - x_edge at the field point's span station;  z: normal offset (0 = in plane);
//  m: edge slope dx/ds, alpha = m^2 - B^2, p = sqrt|alpha| (per edge, hoisted);
//  [s1, s2]: the edge's span, relative to the field point;
//  rho2_min: floor of rho^2 (the side-edge singular line).
// `empty` when no part of the edge is in the cone (then nothing else is set).
struct EdgeSpan {
  bool empty;
  bool lo_root, hi_root;  // the end is where the edge pierces the cone (f = 0)
  double beta;            // -m X0: Q(s) = alpha s^2 + 2 beta s + gamma
  double sl, sh, al, ah, z2, fl, fh, r2lf, r2hf, Pl, Ph;
};

inline EdgeSpan edge_span(double X0, double z, double m, double alpha, double p, double B,
                          double B2, double s1, double s2, double rho2_min) {
  EdgeSpan e;
  e.empty = true;
  const double az = std::fabs(z);
  e.beta = -m * X0;
  // Q(s) = a^2 - B^2 rho^2 = alpha s^2 + 2 beta s + gamma; disc = beta^2 - alpha gamma.
  const double gamma = (X0 - B * az) * (X0 + B * az);
  const double disc = B2 * (alpha < 0.0 ? (X0 - p * az) * (X0 + p * az) : X0 * X0 + alpha * z * z);
  if (!(disc > 0.0)) return e;
  const double sd = std::sqrt(disc);
  const double qq = -(e.beta + std::copysign(sd, e.beta));  // |qq| >= sd > 0
  const double r_near = gamma / qq;
  const double r_far = (std::fabs(qq) < kHuge * std::fabs(alpha))
                           ? qq / alpha
                           : std::copysign(kHuge, alpha < 0.0 ? -qq : qq);
  // The edge line meets the forward Mach cone (a convex set) in one interval [lo, hi]
  // (P15)-(P17).
  double lo, hi;
  if (alpha < 0.0) {  // supersonic edge: between the roots, if that is the forward branch
    if (!(X0 - m * r_near > 0.0)) return e;
    lo = std::min(r_near, r_far);
    hi = std::max(r_near, r_far);
  } else if (m > 0.0) {  // subsonic or sonic edge: the half-line on the side where a > 0
    lo = -kHuge;
    hi = std::min(r_near, r_far);
  } else {
    lo = std::max(r_near, r_far);
    hi = kHuge;
  }
  e.lo_root = lo > s1;
  e.hi_root = hi < s2;
  e.sl = e.lo_root ? lo : s1;
  e.sh = e.hi_root ? hi : s2;
  if (!(e.sh > e.sl)) return e;
  e.empty = false;

  // End-point quantities (lo end "l", hi end "h"); f = 0 exactly at a root.
  e.al = X0 - m * e.sl;
  e.ah = X0 - m * e.sh;
  e.z2 = z * z;
  const double r2l = e.sl * e.sl + e.z2, r2h = e.sh * e.sh + e.z2;
  const double rl = std::sqrt(r2l), rh = std::sqrt(r2h);
  e.fl = e.lo_root ? 0.0 : std::sqrt(std::max((e.al - B * rl) * (e.al + B * rl), 0.0));
  e.fh = e.hi_root ? 0.0 : std::sqrt(std::max((e.ah - B * rh) * (e.ah + B * rh), 0.0));
  e.r2lf = std::max(r2l, rho2_min);
  e.r2hf = std::max(r2h, rho2_min);
  e.Pl = e.fl / e.r2lf;
  e.Ph = e.fh / e.r2hf;
  return e;
}

// Theta_h - Theta_l, Theta = arg(X0 s + m z^2 + i |z| f) in [0, pi], as one atan2 of the
// two end vectors (P12u), for |z| > 0. Both lie in the closed upper half plane, so the sign
// of the cross product is exact whenever the angle is obtuse; +-pi exactly when both are real.
inline double theta_difference(const EdgeSpan& e, double X0, double m, double az) {
  const double xl = X0 * e.sl + m * e.z2, yl = az * e.fl, xh = X0 * e.sh + m * e.z2, yh = az * e.fh;
  const double cr = xl * yh - yl * xh, dt = xl * xh + yl * yh;
  const double ang = std::atan2(std::fabs(cr), dt);
  const double sg = (cr > 0.0) ? 1.0 : ((cr < 0.0) ? -1.0 : ((dt < 0.0 && xl < 0.0) ? -1.0 : 1.0));
  return sg * ang;
}

// I_w of (P12w): -[s f / rho^2] + m [ln((a + f)/rho)] + alpha J0, the log as one log of the
// ratio ((a + f)/rho = B exactly at a root), J0 = int_{sl}^{sh} ds / sqrt(Q(s)) from
// c = alpha s + beta = Q'/2 at the ends (P18).
inline double normal_integral(const EdgeSpan& e, double m, double alpha, double p, double B,
                              double B2) {
  double dL = 0.0;
  if (m != 0.0) {
    const double gl = e.lo_root ? B : (e.al + e.fl) / std::sqrt(e.r2lf);
    const double gh = e.hi_root ? B : (e.ah + e.fh) / std::sqrt(e.r2hf);
    dL = std::log(gh / gl);
  }
  const double cl = alpha * e.sl + e.beta, ch = alpha * e.sh + e.beta;
  const double Y = std::fabs(cl * e.fh - ch * e.fl);
  const double X = cl * ch - alpha * e.fl * e.fh;  // X^2 - alpha Y^2 = disc^2
  double J0;
  if (alpha < 0.0) {
    // (1/p)[asin] difference: p J0 = atan2(p Y, X) in [0, pi]; -> Y/X as p -> 0.
    J0 = (p > 0.0) ? std::atan2(p * Y, X) / p : Y / X;
  } else if (alpha > kSonicBand * B2) {
    // (1/p) ln|c + p f| difference; c keeps its sign on the interval, no cancellation.
    const double sg = (cl + ch) >= 0.0 ? 1.0 : -1.0;
    J0 = sg * std::log((std::fabs(ch) + p * e.fh) / (std::fabs(cl) + p * e.fl)) / p;
  } else {
    // Near-sonic subsonic edge: atanh(p Y / X)/p, X > 0; -> Y/X as alpha -> 0.
    const double t = Y / X;
    J0 = t * atan_ratio(alpha * t * t);
  }
  return -(e.sh * e.Ph - e.sl * e.Pl) + m * dL + alpha * J0;
}

// The three edge integrals I_u, I_v, I_w (see the header comment) of one chordwise edge.
// Out of line, as it was before the pieces above were shared: the tile loops compile to the
// code they were measured with (inlined, the loop bodies grow 2.5-fold).
__attribute__((noinline)) EdgeIntegrals edge_integrals(double X0, double z, double m,
                                                       double alpha, double p, double B,
                                                       double B2, double s1, double s2,
                                                       double rho2_min) {
  const EdgeSpan e = edge_span(X0, z, m, alpha, p, B, B2, s1, s2, rho2_min);
  if (e.empty) return {0.0, 0.0, 0.0};
  const double az = std::fabs(z);
  const double dth = az > 0.0 ? theta_difference(e, X0, m, az) : 0.0;
  const double sgz = (z > 0.0) ? 1.0 : ((z < 0.0) ? -1.0 : 0.0);
  EdgeIntegrals r;
  r.u = -sgz * dth;
  r.v = -z * (e.Ph - e.Pl) - m * r.u;
  r.w = normal_integral(e, m, alpha, p, B, B2);
  return r;
}

// Both tiles' work items: a chunk of points x a run of consecutive panels, handed to
// run(ib, ie, jb, je) as tile-relative ranges [ib, ie) of points and [jb, je) of panels.
// Along a run, a panel whose leading edge is bit-identical to the previous panel's trailing
// edge (chordwise neighbours) reuses that edge's integrals; the edge result depends on the
// edge alone, so the tile is bit-identical whatever the blocking.
// B^2 = M^2 - 1 of a tile's Mach number; std::domain_error naming the tile unless M > 1.
inline double supersonic_B2(const char* who, double mach) {
  if (!(mach > 1.0)) throw std::domain_error(std::string(who) + " needs M > 1, got " + std::to_string(mach));
  return mach * mach - 1.0;
}

template <class Run>
void for_each_chunk_run(Block block, Run&& run) {
  using idx = std::ptrdiff_t;
  const idx ni = static_cast<idx>(block.i1 - block.i0);
  const idx nj = static_cast<idx>(block.j1 - block.j0);
  const idx nchunk = (ni + static_cast<idx>(kChunk) - 1) / static_cast<idx>(kChunk);
  const idx nrun = (nj + static_cast<idx>(kPanelRun) - 1) / static_cast<idx>(kPanelRun);
#pragma omp parallel for collapse(2) schedule(dynamic, 1)
  for (idx cc = 0; cc < nchunk; ++cc) {
    for (idx rr = 0; rr < nrun; ++rr) {
      const idx ib = cc * static_cast<idx>(kChunk);
      const idx jb = rr * static_cast<idx>(kPanelRun);
      run(ib, std::min(ni, ib + static_cast<idx>(kChunk)), jb, std::min(nj, jb + static_cast<idx>(kPanelRun)));
    }
  }
}

// A field point in a panel's frame: x, the span station eta along t, the normal offset
// zeta (0 in the plane: the mean of the two faces), the edges' span [s1, s2] relative to it.
struct LocalPoint {
  double x, eta, zeta, s1, s2;
};

inline LocalPoint local_point(const SupersonicFrame& f, double x, double y, double z) {
  const double dyp = y - f.ya, dzp = z - f.za;
  LocalPoint p;
  p.x = x;
  p.eta = dyp * f.ty + dzp * f.tz;
  p.zeta = -dyp * f.tz + dzp * f.ty;
  if (std::fabs(p.zeta) < f.eps_plane) p.zeta = 0.0;
  p.s1 = -p.eta;
  p.s2 = f.span - p.eta;
  return p;
}

// X0 of an edge through (x_edge, m) at the point's station; a point on the edge line itself
// is moved eps downstream of it.
inline double edge_offset(const LocalPoint& p, double x_edge, double m, double eps) {
  double X = p.x - (x_edge + m * p.eta);
  if (p.zeta == 0.0 && std::fabs(X) < eps) X = eps;
  return X;
}

}  // namespace

void velocity_tile_supersonic(const Panels& panels, const Points& points, double mach,
                              Block block, VelocityTile out) {
  const double B2 = supersonic_B2("velocity_tile_supersonic", mach);
  if (block.i1 <= block.i0 || block.j1 <= block.j0) return;
  const double B = std::sqrt(B2);
  const double scale = 1.0 / (4.0 * kPi);
  using idx = std::ptrdiff_t;
  const double* px = points.x; const double* py = points.y; const double* pz = points.z;
  double* ou = out.u; double* ov = out.v; double* ow = out.w;
  const std::size_t ld = out.ld;

  for_each_chunk_run(block, [&](idx ib, idx ie, idx jb, idx je) {
    double cache_u[kChunk], cache_v[kChunk], cache_w[kChunk];  // previous trailing edge
    SupersonicFrame prev;  // degenerate: nothing to reuse
    for (idx jj = jb; jj < je; ++jj) {
      const std::size_t j = block.j0 + static_cast<std::size_t>(jj);
      const std::size_t col = static_cast<std::size_t>(jj) * ld;
      const SupersonicFrame f(panels, j, B2);
      if (f.degenerate) {  // no area, no influence
        for (idx i = ib; i < ie; ++i) { ou[col + i] = 0.0; ov[col + i] = 0.0; ow[col + i] = 0.0; }
        prev = SupersonicFrame();
        continue;
      }
      const bool reuse = f.follows(prev);
      for (idx i = ib; i < ie; ++i) {
        const std::size_t ip = block.i0 + static_cast<std::size_t>(i);
        const idx k = i - ib;
        const LocalPoint p = local_point(f, px[ip], py[ip], pz[ip]);
        const EdgeIntegrals le =
            reuse ? EdgeIntegrals{cache_u[k], cache_v[k], cache_w[k]}
                  : edge_integrals(edge_offset(p, f.xa, f.m_le, f.eps_le), p.zeta, f.m_le, f.al_le, f.p_le, B, B2,
                                   p.s1, p.s2, f.rho2_min);
        const EdgeIntegrals te = edge_integrals(edge_offset(p, f.xte_a, f.m_te, f.eps_te), p.zeta, f.m_te, f.al_te,
                                                f.p_te, B, B2, p.s1, p.s2, f.rho2_min);
        cache_u[k] = te.u; cache_v[k] = te.v; cache_w[k] = te.w;
        const double ul = scale * (le.u - te.u);
        const double vl = scale * (le.v - te.v);
        const double wl = scale * (le.w - te.w);
        ou[col + i] = ul;
        ov[col + i] = vl * f.ty - wl * f.tz;
        ow[col + i] = vl * f.tz + wl * f.ty;
      }
      prev = f;
    }
  });
}

// ---------------------------------------------------------------------------------------
// Normalwash only: n . (u, v, w) for the AIC.
//
// The edge integrals are panel-frame components (I_u along x, I_v along t, I_w along the
// panel normal), so a point with normal n needs only the projection
//   cu I_u + ce I_v + cn I_w,  cu = n_x, ce = n . t, cn = n . n_p.
// The theta difference (one atan2 per edge, (P12u)) enters I_u and I_v only: a point whose
// normal has cu = ce = 0 (the AIC's mean-plane normals on panels of the same plane, and
// every in-plane point anyway) skips it, and ce = 0 skips the I_v algebra. The chordwise
// edge reuse of velocity_tile_supersonic carries over: the cached value is the projected
// trailing-edge integral, which depends on the edge and the point's normal only.
// ---------------------------------------------------------------------------------------
namespace {

__attribute__((noinline)) double edge_normalwash(double X0, double z, double m, double alpha,
                                                 double p, double B, double B2, double s1,
                                                 double s2, double rho2_min, double cu, double ce,
                                                 double cn) {
  const EdgeSpan e = edge_span(X0, z, m, alpha, p, B, B2, s1, s2, rho2_min);
  if (e.empty) return 0.0;
  // I_u (needed by cu and, through I_v = ... - m I_u, by ce).
  const double az = std::fabs(z);
  double iu = 0.0;
  if (az > 0.0 && (cu != 0.0 || ce != 0.0)) {
    const double sgz = (z > 0.0) ? 1.0 : -1.0;
    iu = -sgz * theta_difference(e, X0, m, az);
  }
  double res = cu * iu;
  if (ce != 0.0) res += ce * (-z * (e.Ph - e.Pl) - m * iu);
  if (cn != 0.0) res += cn * normal_integral(e, m, alpha, p, B, B2);
  return res;
}

}  // namespace

void normalwash_tile_supersonic(const Panels& panels, const Points& points, const Normals& normals,
                                double mach, Block block, double* tile, std::size_t ld) {
  const double B2 = supersonic_B2("normalwash_tile_supersonic", mach);
  if (block.i1 <= block.i0 || block.j1 <= block.j0) return;
  const double B = std::sqrt(B2);
  const double scale = 1.0 / (4.0 * kPi);
  using idx = std::ptrdiff_t;
  const double* px = points.x; const double* py = points.y; const double* pz = points.z;
  const double* nxs = normals.x; const double* nys = normals.y; const double* nzs = normals.z;

  for_each_chunk_run(block, [&](idx ib, idx ie, idx jb, idx je) {
    double cache[kChunk];  // previous panel's projected trailing-edge integral
    SupersonicFrame prev;  // degenerate: nothing to reuse
    for (idx jj = jb; jj < je; ++jj) {
      const std::size_t j = block.j0 + static_cast<std::size_t>(jj);
      double* col = tile + static_cast<std::size_t>(jj) * ld;
      const SupersonicFrame f(panels, j, B2);
      if (f.degenerate) {
        for (idx i = ib; i < ie; ++i) col[i] = 0.0;
        prev = SupersonicFrame();
        continue;
      }
      const bool reuse = f.follows(prev);
      const double ty = f.ty, tz = f.tz;
      for (idx i = ib; i < ie; ++i) {
        const std::size_t ip = block.i0 + static_cast<std::size_t>(i);
        const idx k = i - ib;
        const LocalPoint p = local_point(f, px[ip], py[ip], pz[ip]);
        const double cu = nxs[ip], ce = nys[ip] * ty + nzs[ip] * tz, cn = -nys[ip] * tz + nzs[ip] * ty;
        // Edges that miss the point's forward Mach cone: a point of the cone has
        // a = X0 - m s >= B rho >= B max(|s|, |z|). a - B |z| is linear in s and a - B |s|
        // concave and piecewise linear (kink at s = 0), so their maxima over the edge are
        // at its ends (and s = 0); if either is <= 0 no part of the edge is in the cone and
        // its integral is zero. Most pairs of a wing's own block (upstream, or beside the
        // cone) stop here, before the call, square root and divisions of edge_normalwash.
        const double bz = B * std::fabs(p.zeta);
        const bool straddle = p.s1 < 0.0 && p.s2 > 0.0;
        auto misses = [&](double X, double m) {
          const double a1 = X - m * p.s1, a2 = X - m * p.s2;
          const double g = std::max(a1 - B * std::fabs(p.s1), a2 - B * std::fabs(p.s2));
          return std::max(a1, a2) <= bz || (straddle ? std::max(g, X) : g) <= 0.0;
        };
        auto edge = [&](double X, double m, double alpha, double pm) {
          return misses(X, m) ? 0.0
                              : edge_normalwash(X, p.zeta, m, alpha, pm, B, B2, p.s1, p.s2, f.rho2_min, cu, ce, cn);
        };
        const double le = reuse ? cache[k] : edge(edge_offset(p, f.xa, f.m_le, f.eps_le), f.m_le, f.al_le, f.p_le);
        const double te = edge(edge_offset(p, f.xte_a, f.m_te, f.eps_te), f.m_te, f.al_te, f.p_te);
        cache[k] = te;
        col[i] = scale * (le - te);
      }
      prev = f;
    }
  });
}

}  // namespace flexstab::kernels
