#include "flexstab/aero/vortex_forces.hpp"

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <map>
#include <numbers>
#include <span>
#include <stdexcept>

#include "kernels/mean_normalwash.hpp"

namespace flexstab::aero {

const char* to_string(ForceModel m) { return m == ForceModel::vortex ? "vortex" : "linear"; }

std::optional<ForceModel> force_model_named(const std::string& name) {
  for (ForceModel m : {ForceModel::vortex, ForceModel::linear})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

namespace {

using Key = std::array<long long, 4>;

/// Offset of a side-edge line's two evaluation points, in strip widths: far above the
/// kernels' regularization core (1e-10 panel sizes) and the rounding of the point's local
/// coordinates, close enough that the smooth part of the velocity is the line's own value.
constexpr double kEdgeOffset = 1e-4;

/// Segments of one surface share their side edges bit for bit (geometry/panel_set.cpp
/// builds a strip's edge b and the next strip's edge a from the same numbers), and the two
/// halves of a YDUPLICATE surface meet at y = 0 with the same chordwise nodes; a key on
/// rounded coordinates finds them.
struct SegmentKeys {
  double tol;
  Key operator()(double x0, double y, double z, double len) const {
    return {std::llround(x0 / tol), std::llround(y / tol), std::llround(z / tol), std::llround(len / tol)};
  }
};

/// m += a b (3-vector times row): written out, since Eigen sends an outer product through
/// its threaded matrix product, whose set-up costs more than this work.
template <class M>
void add_outer(M&& m, const Eigen::Vector3d& a, const Eigen::RowVectorXd& b) {
  for (Eigen::Index c = 0; c < b.size(); ++c)
    for (int i = 0; i < 3; ++i) m(i, c) += a(i) * b(c);
}

/// The coplanar strips of a panel set and their bound lines, for the mean-normalwash
/// corrections (see VortexElements::mean_coefficients) of a chord range at a station of any strip.
class CoplanarLines {
 public:
  explicit CoplanarLines(const geometry::PanelSet& ps) : ps_(ps), normal_(ps.strips.size()), edge_a_(ps.strips.size()) {
    for (std::size_t i = 0; i < ps.size(); ++i) scale_ = std::max({scale_, std::abs(ps.xa[i]) + ps.ca[i], std::abs(ps.ya[i]), std::abs(ps.za[i])});
    for (std::size_t s = 0; s < ps.strips.size(); ++s) {
      const auto& st = ps.strips[s];
      normal_[s] = Eigen::Vector3d(0, -st.span_axis.z(), st.span_axis.y());
      const int p = st.first_panel;
      edge_a_[s] = Eigen::Vector3d(0, ps.ya[p], ps.za[p]);
    }
  }
  const Eigen::Vector3d& normal(std::size_t strip) const { return normal_[strip]; }
  /// Span coordinate of (y, z) in the strip's frame (0 at its edge a).
  double station(std::size_t S, double y, double z) const {
    return (Eigen::Vector3d(0, y, z) - edge_a_[S]).dot(ps_.strips[S].span_axis);
  }
  /// The corrections' coefficients for the chord [le, le + c] at station sg of strip S, the
  /// velocity having been taken at x_at, at the Prandtl-Glauert factor beta: (panel q,
  /// coefficient of dCp_q), ascending q. Thread-safe after index_neighbours().
  std::vector<std::pair<int, double>> coefficients(std::size_t S, double sg, double le, double c, double x_at,
                                                   double beta) const {
    // Gather every line within reach as a record of kernels/mean_normalwash.hpp, evaluate
    // them in one vector pass, then sum each panel's two lines (leading edge first).
    thread_local Records rec;
    rec.clear();
    const double reach = kReach * c;
    for (const auto& nt : near_[S]) {
      const double lo = std::min(nt.s_a, nt.s_b), hi = std::max(nt.s_a, nt.s_b);
      if (std::max({0.0, lo - sg, sg - hi}) > reach) continue;
      const auto& tt = ps_.strips[nt.strip];
      for (int i = 0; i < tt.panel_count; ++i) {
        const int q = tt.first_panel + i;
        for (int line = 0; line < 2; ++line) {
          // The line through q's corners, in S's span coordinate.
          const double xa = ps_.xa[q] + (line ? ps_.ca[q] : 0.0), xb = ps_.xb[q] + (line ? ps_.cb[q] : 0.0);
          const double m = (xb - xa) / (nt.s_b - nt.s_a);
          const double x_line = xa + m * (sg - nt.s_a);
          const double u0 = le - x_line, u1 = u0 + c, u_at = x_at - x_line;
          const double gap = u0 > 0 ? u0 : (u1 < 0 ? -u1 : 0.0);
          if (gap > reach || std::abs(u_at) < 1e-12 * c) continue;
          // The segment's normalwash is sqrt(beta^2 + m^2)/(8 pi) times -[asinh(A2/|u|) -
          // asinh(A1/|u|)] per unit dCp_q, A = a (beta^2 + m^2)/beta (see
          // VortexElements::mean_coefficients).
          const double k2 = beta * beta + m * m, f = k2 / beta;
          rec.push(u0, u1, u_at, (lo - sg) * f, (hi - sg) * f, m / beta, q,
                   (line ? 1.0 : -1.0) * std::sqrt(k2) / (8.0 * std::numbers::pi));
        }
      }
    }
    rec.d.resize(rec.u0.size());
    kernels::mean_minus_point({rec.u0.size(), rec.u0.data(), rec.u1.data(), rec.u_at.data(), rec.a1.data(),
                               rec.a2.data(), rec.mu.data()},
                              rec.d.data());
    std::vector<std::pair<int, double>> out;
    for (std::size_t k = 0; k < rec.d.size(); ++k) {
      const double term = rec.weight[k] * rec.d[k];
      if (out.empty() || out.back().first != rec.panel[k]) out.push_back({rec.panel[k], term});
      else out.back().second += term;
    }
    std::sort(out.begin(), out.end());
    // Kept for the life of the elements, one list per panel and segment: no growth slack
    // (up to half of the lists' memory otherwise; 166 MB at N = 12000, bench/README.md).
    out.shrink_to_fit();
    return out;
  }
  /// The coplanar strips near each strip, for coefficients().
  void index_neighbours() {
    near_.assign(ps_.strips.size(), {});
    for (std::size_t S = 0; S < ps_.strips.size(); ++S) {
      const Eigen::Vector3d& sa = ps_.strips[S].span_axis;
      for (std::size_t T = 0; T < ps_.strips.size(); ++T) {
        if (std::abs(normal_[S].dot(normal_[T])) < 1.0 - 1e-12) continue;
        const int p = ps_.strips[T].first_panel;
        const Eigen::Vector3d a(0, ps_.ya[p], ps_.za[p]), b(0, ps_.yb[p], ps_.zb[p]);
        if (std::abs((a - edge_a_[S]).dot(normal_[S])) > 1e-9 * scale_) continue;
        near_[S].push_back({T, (a - edge_a_[S]).dot(sa), (b - edge_a_[S]).dot(sa)});
      }
    }
  }

 private:
  struct Records {
    std::vector<double> u0, u1, u_at, a1, a2, mu, weight, d;
    std::vector<int> panel;
    void clear() {
      for (auto* v : {&u0, &u1, &u_at, &a1, &a2, &mu, &weight, &d}) v->clear();
      panel.clear();
    }
    void push(double u0_, double u1_, double u_at_, double a1_, double a2_, double mu_, int q, double w) {
      u0.push_back(u0_), u1.push_back(u1_), u_at.push_back(u_at_), a1.push_back(a1_), a2.push_back(a2_);
      mu.push_back(mu_), panel.push_back(q), weight.push_back(w);
    }
  };
  static constexpr double kReach = 6.0;  // in chords: beyond it the correction is < 1e-3 of the log's
  struct Near { std::size_t strip; double s_a, s_b; };
  const geometry::PanelSet& ps_;
  double scale_ = 1e-30;
  std::vector<Eigen::Vector3d> normal_, edge_a_;
  std::vector<std::vector<Near>> near_;
};

}  // namespace

VortexElements vortex_elements(const geometry::PanelSet& ps, double mach, const parallel::Communicator* comm) {
  VortexElements e;
  const std::size_t n = ps.size();
  double scale = 1e-30;
  for (std::size_t i = 0; i < n; ++i)
    scale = std::max({scale, std::abs(ps.xa[i]) + ps.ca[i], std::abs(ps.ya[i]), std::abs(ps.za[i]),
                      std::abs(ps.xb[i]) + ps.cb[i], std::abs(ps.yb[i]), std::abs(ps.zb[i])});
  const SegmentKeys key{1e-10 * scale};

  e.px = ps.gx, e.py = ps.gy, e.pz = ps.gz;
  e.tau.resize(3, static_cast<Eigen::Index>(n));
  e.loaded.assign(n, 1);
  e.taper.assign(n, {});
  std::map<Key, int> by_key;  // segment index
  struct Into { Eigen::Vector3d dir = Eigen::Vector3d::Zero(); double width = 0.0; int strip = -1; };
  // Every strip edge on each geometric line (y, z), loaded or not: (panel, side sign).
  std::map<Key, std::vector<std::pair<int, int>>> lines;
  std::vector<std::array<Into, 2>> into;  // per segment: the strip on its a side, on its b side
  for (const auto& st : ps.strips) {
    const bool noload = ps.surfaces[st.surface].noload;
    const int p0 = st.first_panel, nc = st.panel_count;
    for (int r = 0; r < nc; ++r) {
      const int j = p0 + r;
      // Bound vortex lines parallel to the leading edge: s + (dx_le/ds) x.
      const double m = (ps.xb[j] - ps.xa[j]) / st.width;
      e.tau.col(j) = st.span_axis + m * Eigen::Vector3d::UnitX();
      e.loaded[j] = noload ? 0 : 1;
      if (noload) continue;
      // Taper sheets of the panels ahead in the strip, lying on panel j.
      for (int i = 0; i < r; ++i) {
        const int q = p0 + i;
        if (ps.cb[q] != ps.ca[q]) e.taper[j].push_back({q, -(ps.cb[q] - ps.ca[q]) / st.width});
      }
    }
    for (int side = 0; side < 2; ++side)
      for (int r = 0; r < nc; ++r) {
        const int j = p0 + r;
        lines[key(0.0, side == 0 ? ps.ya[j] : ps.yb[j], side == 0 ? ps.za[j] : ps.zb[j], 0.0)].push_back(
            {j, side == 0 ? -1 : 1});
      }
    if (noload) continue;
    // Side-edge lines: -dPhi at edge a, +dPhi at edge b.
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      for (int r = 0; r < nc; ++r) {
        const int j = p0 + r;
        const double x0 = side == 0 ? ps.xa[j] : ps.xb[j];
        const double len = side == 0 ? ps.ca[j] : ps.cb[j];
        const double y = side == 0 ? ps.ya[j] : ps.yb[j];
        const double z = side == 0 ? ps.za[j] : ps.zb[j];
        if (!(len > 0.0)) continue;  // a pointed tip: no line over the surface
        const Key k = key(x0, y, z, len);
        auto it = by_key.find(k);
        if (it == by_key.end()) {
          VortexElements::Segment s;
          s.x0 = x0, s.length = len, s.y = y, s.z = z;
          it = by_key.emplace(k, static_cast<int>(e.segments.size())).first;
          e.segments.push_back(std::move(s));
          into.emplace_back();
        }
        auto& s = e.segments[it->second];
        // The direction from the edge into this strip, in its plane.
        auto& d = into[it->second][side];
        if (d.width == 0.0) d = {side == 0 ? st.span_axis : Eigen::Vector3d(-st.span_axis), st.width, static_cast<int>(&st - ps.strips.data())};
        for (int i = 0; i < r; ++i) {
          const int q = p0 + i;
          s.constant.push_back({q, sign * (side == 0 ? ps.ca[q] : ps.cb[q])});
        }
        s.ramp.push_back({j, sign});
      }
    }
  }
  // Two evaluation points per segment, a small distance either side of the line in the
  // planes of the strips it bounds (a free edge: the outside point in the strip's plane
  // extended). Their mean is the velocity on the line without its own singular part: the
  // kernels' value exactly on an edge is the principal value only when the point lies on
  // the edge to the last bit, which rounding defeats on tilted panels. When the two sides
  // are not opposite (a dihedral break, the root of a wing with dihedral), the line's own
  // near field, s/(4 pi delta) x (x d) per unit strength s, does not cancel and is taken off
  // (VortexElements::Segment::self).
  for (std::size_t g = 0; g < e.segments.size(); ++g) {
    auto& s = e.segments[g];
    auto [da, db] = into[g];  // a side: strip on the +s side of the line; b side: on the -s side
    if (da.width == 0.0) da = {-db.dir, db.width, -1};
    if (db.width == 0.0) db = {-da.dir, da.width, -1};
    const double delta = kEdgeOffset * std::min(da.width, db.width);
    const Eigen::Vector3d mid(s.x0 + 0.5 * s.length, s.y, s.z);
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d p = mid + delta * (side == 0 ? da.dir : db.dir);
      s.points[side] = static_cast<int>(e.px.size());
      e.px.push_back(p.x()), e.py.push_back(p.y()), e.pz.push_back(p.z());
    }
    s.self = Eigen::Vector3d::UnitX().cross(0.5 * (da.dir + db.dir)) / (4.0 * std::numbers::pi * delta);
    // Everything on this line at the midpoint, of every surface, over the surface or in
    // its wake (two surfaces whose edges coincide, a tail root on a fin root).
    for (const auto& [j, sg] : lines[key(0.0, s.y, s.z, 0.0)]) {
      const bool a = sg < 0;
      const double x_le = a ? ps.xa[j] : ps.xb[j], c = a ? ps.ca[j] : ps.cb[j];
      const double l = std::clamp(mid.x() - x_le, 0.0, c);
      if (l > 0.0) s.on_line.push_back({j, sg * l});
    }
  }
  // Mean-normalwash corrections (subsonic; the supersonic near field is local): bound
  // sheets over their panel's chord at the centroid station, side-edge segments along their
  // own length, in the plane of the strip they bound (for a line between two coplanar strips
  // either gives the same lines). Each panel's and segment's list is independent of the others.
  CoplanarLines coplanar(ps);
  e.mean_coefficients.assign(n, {});
  std::vector<int> segment_strip(e.segments.size());
  for (std::size_t g = 0; g < e.segments.size(); ++g) {
    segment_strip[g] = into[g][0].strip >= 0 ? into[g][0].strip : into[g][1].strip;
    e.segments[g].normal = coplanar.normal(static_cast<std::size_t>(segment_strip[g]));
  }
  if (mach < 1.0) {
    const double beta = std::sqrt(1.0 - mach * mach);
    coplanar.index_neighbours();
    std::vector<std::pair<int, int>> panel_strip;  // (panel, strip) of the loaded panels
    for (std::size_t S = 0; S < ps.strips.size(); ++S)
      if (!ps.surfaces[ps.strips[S].surface].noload)
        for (int r = 0; r < ps.strips[S].panel_count; ++r) panel_strip.push_back({ps.strips[S].first_panel + r, static_cast<int>(S)});
    const long np = static_cast<long>(panel_strip.size()), ns = static_cast<long>(e.segments.size());
    auto list_of = [&](long t) -> std::vector<std::pair<int, double>>& {
      return t < np ? e.mean_coefficients[static_cast<std::size_t>(panel_strip[static_cast<std::size_t>(t)].first)]
                    : e.segments[static_cast<std::size_t>(t - np)].mean_coefficients;
    };
    const int rank = comm ? comm->rank() : 0, size = comm ? comm->size() : 1;
#pragma omp parallel for schedule(dynamic, 16)
    for (long t = rank; t < np + ns; t += size) {
      if (t < np) {
        const auto [j, S] = panel_strip[static_cast<std::size_t>(t)];
        const auto& st = ps.strips[S];
        const double sg = coplanar.station(S, ps.gy[j], ps.gz[j]);
        const double le_j = ps.xa[j] + (ps.xb[j] - ps.xa[j]) * sg / st.width;
        const double c_j = ps.ca[j] + (ps.cb[j] - ps.ca[j]) * sg / st.width;
        list_of(t) = coplanar.coefficients(S, sg, le_j, c_j, ps.gx[j], beta);
      } else {
        const auto& s = e.segments[static_cast<std::size_t>(t - np)];
        const auto S = static_cast<std::size_t>(segment_strip[static_cast<std::size_t>(t - np)]);
        list_of(t) = coplanar.coefficients(S, coplanar.station(S, s.y, s.z), s.x0, s.length, s.x0 + 0.5 * s.length, beta);
      }
    }
    // Each rank's lists to every other: lengths, panels, coefficients, one rank at a time.
    for (int r = 0; r < size && size > 1; ++r) {
      std::vector<int> len, panel;
      std::vector<double> value;
      if (r == rank)
        for (long t = r; t < np + ns; t += size) {
          len.push_back(static_cast<int>(list_of(t).size()));
          for (const auto& [q, c] : list_of(t)) panel.push_back(q), value.push_back(c);
        }
      int total[2] = {static_cast<int>(len.size()), static_cast<int>(panel.size())};
      comm->broadcast(std::span<int>(total, 2), r);
      len.resize(static_cast<std::size_t>(total[0]));
      panel.resize(static_cast<std::size_t>(total[1]));
      value.resize(static_cast<std::size_t>(total[1]));
      comm->broadcast(std::span<int>(len), r);
      comm->broadcast(std::span<int>(panel), r);
      comm->broadcast(std::span<double>(value), r);
      if (r == rank) continue;
      std::size_t at = 0, item = 0;
      for (long t = r; t < np + ns; t += size, ++item) {
        auto& list = list_of(t);
        list.resize(static_cast<std::size_t>(len[item]));
        for (auto& [q, c] : list) q = panel[at], c = value[at], ++at;
      }
    }
  }
  // Mirror partners of the points, when the panel set is symmetric.
  if (ps.symmetric()) {
    e.mirror.assign(e.px.size(), -1);
    for (std::size_t i = 0; i < n; ++i) e.mirror[i] = ps.mirror[i];
    // Points either side of a line are computed along each strip's own span axis: their
    // mirror images agree to rounding, not bit for bit, so match within a tolerance.
    const double cell = 1e-8 * scale;
    auto cell_of = [&](double x, double y, double z) {
      return std::array<long long, 3>{std::llround(x / cell), std::llround(y / cell), std::llround(z / cell)};
    };
    std::map<std::array<long long, 3>, std::vector<int>> by_cell;
    for (std::size_t p = n; p < e.px.size(); ++p) by_cell[cell_of(e.px[p], e.py[p], e.pz[p])].push_back(static_cast<int>(p));
    // The nearest image within the tolerance: points of very short segments (the tip of a
    // pointed or elliptic planform) lie closer together than the tolerance.
    bool complete = true;
    for (std::size_t p = n; p < e.px.size() && complete; ++p) {
      const auto c = cell_of(e.px[p], -e.py[p], e.pz[p]);
      int found = -1;
      double best = 1e-9 * scale;
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy)
          for (long long dz = -1; dz <= 1; ++dz) {
            const auto it = by_cell.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == by_cell.end()) continue;
            for (int q : it->second) {
              const double dist = std::abs(e.px[q] - e.px[p]) + std::abs(e.py[q] + e.py[p]) + std::abs(e.pz[q] - e.pz[p]);
              if (dist < best) best = dist, found = q;
            }
          }
      if (found < 0) complete = false;
      else e.mirror[p] = found;
    }
    // Images must pair up (each point the image of its image); otherwise no symmetry is used.
    for (std::size_t p = n; p < e.px.size() && complete; ++p)
      complete = e.mirror[static_cast<std::size_t>(e.mirror[p])] == static_cast<int>(p);
    if (!complete) e.mirror.clear();
  }
  return e;
}

namespace {

/// Every vortex element of the unit solutions (dcp n x K, vel 3P x K): its strength row
/// l (weight included: the force coefficient per q Sref is (l . c) (f c)), the force
/// direction per unit column f = (velocity columns) x d (3 x K), the point where it acts and
/// the panels it belongs to (for the load transfer to a structure).
using ElementVisitor = std::function<void(const Eigen::RowVectorXd& l, const Eigen::Matrix<double, 3, Eigen::Dynamic>& f,
                                          const Eigen::Vector3d& r, const std::vector<int>& panels)>;

void visit_elements(const geometry::PanelSet& ps, const VortexElements& el, const Reference& ref, double mach,
                    const Eigen::MatrixXd& dcp, const Eigen::MatrixXd& vel, const ElementVisitor& visit) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  const Eigen::Index k = dcp.cols();
  if (dcp.rows() != n || vel.rows() != 3 * static_cast<Eigen::Index>(el.point_count()) || vel.cols() != k || k < 6)
    throw std::invalid_argument("vortex forces: unit solutions do not match the panels or the force points");
  const double inv_s = 1.0 / ref.sref;
  (void)mach;  // its effect is in the elements' mean-normalwash coefficients
  std::vector<int> owners;
  auto add = [&](const Eigen::RowVectorXd& l, const Eigen::Vector3d& r, const Eigen::MatrixXd& v,
                 const Eigen::Vector3d& d) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> m = v;
    // Air velocity relative to the body per unit column: wind w, and -(Omega x rho) for
    // rotation (aero/boundary_conditions.hpp).
    const Eigen::Vector3d rho = r - ref.point;
    for (int c = 0; c < 3; ++c) {
      m(c, UnitRhs::wind + c) += 1.0;
      m.col(UnitRhs::rotation + c) -= Eigen::Vector3d::Unit(c).cross(rho);
    }
    Eigen::Matrix<double, 3, Eigen::Dynamic> f(3, k);
    for (Eigen::Index c = 0; c < k; ++c) f.col(c) = Eigen::Vector3d(m.col(c)).cross(d);
    visit(l, f, r, owners);
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!el.loaded[j]) continue;
    owners.assign(1, static_cast<int>(j));
    const Eigen::Vector3d g = ps.centroid(j);
    Eigen::MatrixXd v = vel.middleRows(3 * j, 3);
    if (!el.mean_coefficients[j].empty()) {
      Eigen::RowVectorXd dw = Eigen::RowVectorXd::Zero(k);
      for (const auto& [q, c] : el.mean_coefficients[j]) dw += c * dcp.row(q);
      add_outer(v, ps.normal(j), dw);
    }
    add(ps.area[j] * inv_s * dcp.row(j), g, v, el.tau.col(j));
    if (!el.taper[j].empty()) {
      Eigen::RowVectorXd t = Eigen::RowVectorXd::Zero(k);
      for (const auto& [q, a] : el.taper[j]) t += a * dcp.row(q);
      add(ps.area[j] * inv_s * t, g, vel.middleRows(3 * j, 3), Eigen::Vector3d::UnitX());
    }
  }
  // Two-point Gauss along each segment: exact for the strength (linear) times the free
  // stream and rotation (linear) times the moment arm (linear).
  const double g1 = 0.5 * (1.0 - 1.0 / std::sqrt(3.0)), g2 = 0.5 * (1.0 + 1.0 / std::sqrt(3.0));
  for (const auto& s : el.segments) {
    Eigen::RowVectorXd a = Eigen::RowVectorXd::Zero(k), b = Eigen::RowVectorXd::Zero(k);
    for (const auto& [q, c] : s.constant) a += c * dcp.row(q);
    for (const auto& [q, c] : s.ramp) b += c * dcp.row(q);
    Eigen::RowVectorXd on = Eigen::RowVectorXd::Zero(k);
    for (const auto& [q, c] : s.on_line) on += c * dcp.row(q);
    // Velocity on the line: mean of the two points, less the line's own near field there.
    Eigen::MatrixXd v = 0.5 * (vel.middleRows(3 * s.points[0], 3) + vel.middleRows(3 * s.points[1], 3));
    add_outer(v, -s.self, on);
    if (!s.mean_coefficients.empty()) {
      Eigen::RowVectorXd dw = Eigen::RowVectorXd::Zero(k);
      for (const auto& [q, c] : s.mean_coefficients) dw += c * dcp.row(q);
      add_outer(v, s.normal, dw);
    }
    // The line's load goes to the panels whose edge it is (their centroids carry it).
    owners.clear();
    for (const auto& [q, c] : s.ramp) owners.push_back(q);
    for (double t : {g1, g2}) {
      const double xi = t * s.length;
      add(0.5 * s.length * inv_s * (a + xi * b), Eigen::Vector3d(s.x0 + xi, s.y, s.z), v, Eigen::Vector3d::UnitX());
    }
  }
}

}  // namespace

QuadraticForces vortex_force_forms(const geometry::PanelSet& ps, const VortexElements& el, const Reference& ref,
                                   double mach, const Eigen::MatrixXd& dcp, const Eigen::MatrixXd& vel) {
  // Each element contributes (l . c)(f c) at arm rho: stacked, the forms are L^T R_i.
  const Eigen::Index k = dcp.cols();
  std::vector<Eigen::RowVectorXd> left;
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> fcol, mcol;
  visit_elements(ps, el, ref, mach, dcp, vel,
                 [&](const Eigen::RowVectorXd& l, const Eigen::Matrix<double, 3, Eigen::Dynamic>& f,
                     const Eigen::Vector3d& r, const std::vector<int>&) {
                   const Eigen::Vector3d rho = r - ref.point;
                   Eigen::Matrix<double, 3, Eigen::Dynamic> mo(3, k);
                   for (Eigen::Index c = 0; c < k; ++c) mo.col(c) = rho.cross(Eigen::Vector3d(f.col(c)));
                   left.push_back(l);
                   fcol.push_back(f);
                   mcol.push_back(std::move(mo));
                 });
  const Eigen::Index ne = static_cast<Eigen::Index>(left.size());
  Eigen::MatrixXd L(ne, k);
  for (Eigen::Index e = 0; e < ne; ++e) L.row(e) = left[e];
  QuadraticForces out;
  for (int i = 0; i < 3; ++i) {
    Eigen::MatrixXd rf(ne, k), rm(ne, k);
    for (Eigen::Index e = 0; e < ne; ++e) {
      rf.row(e) = fcol[e].row(i);
      rm.row(e) = mcol[e].row(i);
    }
    out.force[i] = L.transpose() * rf;
    out.moment[i] = L.transpose() * rm;
  }
  return out;
}

PanelForceJacobian vortex_panel_force_jacobian(const geometry::PanelSet& ps, const VortexElements& el,
                                               const Reference& ref, double mach, const Eigen::MatrixXd& dcp,
                                               const Eigen::MatrixXd& vel, const Eigen::VectorXd& z0) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size()), k = dcp.cols();
  if (z0.size() != k) throw std::invalid_argument("vortex_panel_force_jacobian: state does not match the columns");
  PanelForceJacobian out;
  out.force = Eigen::VectorXd::Zero(3 * n);
  out.jacobian = Eigen::MatrixXd::Zero(3 * n, k);
  visit_elements(ps, el, ref, mach, dcp, vel,
                 [&](const Eigen::RowVectorXd& l, const Eigen::Matrix<double, 3, Eigen::Dynamic>& f,
                     const Eigen::Vector3d&, const std::vector<int>& panels) {
                   // f_e(z) = (l . z)(f z): value and derivative at z0, shared among its panels.
                   const double s = l.dot(z0);
                   Eigen::Vector3d fz = Eigen::Vector3d::Zero();
                   for (Eigen::Index c = 0; c < k; ++c) fz += f.col(c) * z0(c);
                   const double share = 1.0 / static_cast<double>(panels.size());
                   for (int j : panels) {
                     out.force.segment(3 * j, 3) += share * s * fz;
                     auto rows = out.jacobian.middleRows(3 * j, 3);
                     rows += (share * s) * f;
                     add_outer(rows, share * fz, l);
                   }
                 });
  return out;
}

}  // namespace flexstab::aero
