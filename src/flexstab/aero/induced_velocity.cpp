#include "flexstab/aero/induced_velocity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <initializer_list>
#include <numeric>
#include <stdexcept>

#include "flexstab/core/tile_products.hpp"
#include "flexstab/core/error.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

namespace {

/// The planes of a panel set: panels grouped by their plane (normal and offset), and the
/// points that lie in one of them. A point in the plane of a panel sees no in-plane
/// velocity from it: the panel and its wake are a planar doublet sheet, whose potential
/// is odd in the normal coordinate, so the mean of the two faces (which the kernels give
/// there) of u and of the spanwise component is zero, and the velocity is n w_n. The
/// normalwash tile computes w_n alone (for two panels of one plane four logarithms and no
/// solid angles, kernels/panel_influence.hpp), a quarter of the velocity tile's work.
struct Planes {
  std::vector<Eigen::Vector3d> normal;
  std::vector<double> offset, size;  // n . P on the plane; its smallest panel dimension
  std::vector<int> of_panel;

  explicit Planes(const geometry::PanelSet& ps) : of_panel(ps.size()) {
    double scale = 1e-30;
    for (std::size_t j = 0; j < ps.size(); ++j)
      scale = std::max({scale, std::abs(ps.xa[j]) + ps.ca[j], std::abs(ps.ya[j]), std::abs(ps.za[j]),
                        std::abs(ps.xb[j]) + ps.cb[j], std::abs(ps.yb[j]), std::abs(ps.zb[j])});
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const Eigen::Vector3d n = ps.normal(j);
      const double d = n.dot(Eigen::Vector3d(ps.xa[j], ps.ya[j], ps.za[j]));
      const double sz = std::min(std::hypot(ps.yb[j] - ps.ya[j], ps.zb[j] - ps.za[j]), std::max(ps.ca[j], ps.cb[j]));
      int g = 0;
      for (; g < static_cast<int>(normal.size()); ++g)
        if ((normal[g] - n).cwiseAbs().maxCoeff() < 1e-13 && std::abs(offset[g] - d) < 1e-13 * scale) break;
      if (g == static_cast<int>(normal.size())) normal.push_back(n), offset.push_back(d), size.push_back(sz);
      size[g] = std::min(size[g], sz);
      of_panel[j] = g;
    }
  }
  /// The plane a point lies in, -1 for none. Tighter than the kernels' own in-plane rule
  /// (1e-12 of the panel size), so that every panel of the plane sees the point as in it.
  /// The rounding of n . P is allowed for, as the kernels allow for that of their zeta.
  int of_point(double x, double y, double z) const {
    constexpr double eps8 = 8.0 * std::numeric_limits<double>::epsilon();
    for (std::size_t g = 0; g < normal.size(); ++g) {
      const Eigen::Vector3d& n = normal[g];
      const double tol = 1e-13 * size[g] + eps8 * (std::abs(n.y() * y) + std::abs(n.z() * z) + std::abs(offset[g]));
      if (std::abs(n.dot(Eigen::Vector3d(x, y, z)) - offset[g]) <= tol) return static_cast<int>(g);
    }
    return -1;
  }
};

/// Contiguous index ranges of equal keys after a stable sort by key: (key, begin, end).
struct Range { int key; std::size_t begin, end; };
std::vector<Range> ranges_of(const std::vector<int>& key, std::vector<int>& order) {
  order.resize(key.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  std::vector<Range> out;
  for (std::size_t i = 0; i < order.size(); ++i)
    if (out.empty() || out.back().key != key[order[i]]) out.push_back({key[order[i]], i, i + 1});
    else out.back().end = i + 1;
  return out;
}

}  // namespace

Eigen::MatrixXd induced_velocity(const geometry::PanelSet& ps, const FieldPoints& pts, double mach,
                                 const Eigen::MatrixXd& dcp, const parallel::Communicator* comm) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  const Eigen::Index k = dcp.cols();
  const std::size_t np = pts.x.size();
  if (dcp.rows() != n) throw std::invalid_argument("induced_velocity: pressures do not match the panels");
  const bool sym = !pts.mirror.empty();
  if (sym && !ps.symmetric()) throw std::invalid_argument("induced_velocity: mirrored points need a symmetric panel set");

  // The points evaluated, and the pressure columns they are evaluated for: one of each
  // mirror pair (the one with the larger y, the smaller index when equal), and every point
  // that is its own image.
  std::vector<int> eval;
  for (std::size_t p = 0; p < np; ++p) {
    if (!sym) {
      eval.push_back(static_cast<int>(p));
      continue;
    }
    const int q = pts.mirror[p];
    if (q < 0 || static_cast<std::size_t>(q) >= np || pts.mirror[q] != static_cast<int>(p))
      throw std::invalid_argument("induced_velocity: mirror partners do not pair up");
    if (q == static_cast<int>(p) || pts.y[p] > pts.y[q] || (pts.y[p] == pts.y[q] && static_cast<int>(p) < q))
      eval.push_back(static_cast<int>(p));
  }
  Eigen::MatrixXd d(n, sym ? 2 * k : k);
  d.leftCols(k) = dcp;
  // The mirror image of pressures dCp: pairs swap; a panel in the plane y = 0 is its own
  // image with its normal reversed, so its image pressure is -dCp.
  if (sym)
    for (Eigen::Index j = 0; j < n; ++j)
      d.row(j).tail(k) = ps.mirror[j] == j ? Eigen::RowVectorXd(-dcp.row(j)) : Eigen::RowVectorXd(dcp.row(ps.mirror[j]));
  const Eigen::Index kk = d.cols();

  // Panels ordered plane by plane, points by the plane they lie in (none last), so that a
  // block pair of one plane takes the normalwash path.
  const Planes planes(ps);
  std::vector<int> pan_order, pt_order, pt_key(eval.size());
  const auto pan_ranges = ranges_of(planes.of_panel, pan_order);
  // Points sorted by plane, then by visibility group, so that a block is one of each.
  const bool grouped = pts.group && pts.group_ranges;
  const int groups = grouped ? static_cast<int>(pts.group_ranges->size()) : 0;
  const int none_key = static_cast<int>(planes.normal.size());
  const auto group_of = [&](int p) { return grouped ? (*pts.group)[static_cast<std::size_t>(p)] : -1; };
  for (std::size_t e = 0; e < eval.size(); ++e) {
    const int p = eval[e], g = planes.of_point(pts.x[p], pts.y[p], pts.z[p]);
    if (group_of(p) < -1 || group_of(p) >= groups) throw std::invalid_argument("induced_velocity: a point's group is out of range");
    // Only an `only` group needs blocks of its own (its points see few panels); the panels a
    // point does not see are masked out of the tiles instead (full-size blocks).
    pt_key[e] = (g < 0 ? none_key : g) * (groups + 1) + (pts.only ? group_of(p) + 1 : 0);
  }
  const auto pt_ranges = ranges_of(pt_key, pt_order);
  const std::size_t ne = eval.size();
  std::vector<double> ex(ne), ey(ne), ez(ne), nx(ne, 0.0), ny(ne, 0.0), nz(ne, 0.0);
  for (std::size_t e = 0; e < ne; ++e) {
    const int p = eval[pt_order[e]], g = pt_key[pt_order[e]] / (groups + 1);
    ex[e] = pts.x[p], ey[e] = pts.y[p], ez[e] = pts.z[p];
    if (g < static_cast<int>(planes.normal.size())) nx[e] = planes.normal[g].x(), ny[e] = planes.normal[g].y(), nz[e] = planes.normal[g].z();
  }
  std::vector<double> pxa(n), pya(n), pza(n), pca(n), pxb(n), pyb(n), pzb(n), pcb(n);
  Eigen::MatrixXd dp(n, kk);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int q = pan_order[j];
    pxa[j] = ps.xa[q], pya[j] = ps.ya[q], pza[j] = ps.za[q], pca[j] = ps.ca[q];
    pxb[j] = ps.xb[q], pyb[j] = ps.yb[q], pzb[j] = ps.zb[q], pcb[j] = ps.cb[q];
    dp.row(j) = d.row(q);
  }
  const kernels::Panels panels{static_cast<std::size_t>(n), pxa.data(), pya.data(), pza.data(), pca.data(),
                               pxb.data(), pyb.data(), pzb.data(), pcb.data()};
  const kernels::Points kp{ne, ex.data(), ey.data(), ez.data()};
  const kernels::Normals kn{ne, nx.data(), ny.data(), nz.data()};

  // Point blocks within one plane's points (or the rest), shared among the ranks.
  constexpr std::size_t kPointBlock = 128, kPanelBlock = 512;
  struct PointBlock { std::size_t i0, i1; int plane, group; };
  std::vector<PointBlock> blocks;
  for (const auto& r : pt_ranges) {
    const int plane = r.key / (groups + 1), group = r.key % (groups + 1) - 1;
    for (std::size_t i0 = r.begin; i0 < r.end; i0 += kPointBlock)
      blocks.push_back({i0, std::min(r.end, i0 + kPointBlock), plane < none_key ? plane : -1, group});
  }
  // Each group's panel ranges in plane order (the panels of a plane keep their order, so a
  // range within one plane, a strip's, stays one run).
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> visible(static_cast<std::size_t>(groups));
  if (grouped) {
    std::vector<std::size_t> pos(static_cast<std::size_t>(n));
    for (Eigen::Index j = 0; j < n; ++j) pos[static_cast<std::size_t>(pan_order[static_cast<std::size_t>(j)])] = static_cast<std::size_t>(j);
    for (int g = 0; g < groups; ++g)
      for (const auto& [b, e] : (*pts.group_ranges)[static_cast<std::size_t>(g)]) {
        if (b < 0 || e > n || b >= e) throw std::invalid_argument("induced_velocity: a group's panel range is empty or out of range");
        // In plane order a range is one run per plane it crosses.
        auto& v = visible[static_cast<std::size_t>(g)];
        for (int q = b; q < e; ++q) {
          const std::size_t at = pos[static_cast<std::size_t>(q)];
          if (q > b && v.back().second == at) ++v.back().second;
          else v.push_back({at, at + 1});
        }
      }
    for (auto& v : visible) {
      std::sort(v.begin(), v.end());
      std::vector<std::pair<std::size_t, std::size_t>> merged;
      for (const auto& r : v)
        if (!merged.empty() && merged.back().second >= r.first) merged.back().second = std::max(merged.back().second, r.second);
        else merged.push_back(r);
      v = std::move(merged);
    }
  }
  // The panel ranges a block's points see within one plane range [b, e): an `only` group's,
  // else all of it (masked below).
  const auto seen = [&](int group, std::size_t b, std::size_t e) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    if (group < 0 || !pts.only) {
      out.push_back({b, e});
      return out;
    }
    for (const auto& [rb, re] : visible[static_cast<std::size_t>(group)])
      if (std::max(rb, b) < std::min(re, e)) out.push_back({std::max(rb, b), std::min(re, e)});
    return out;
  };
  // Zero the tile entries of panels [j0, j1) that points [i0, i1) do not see (not-`only` groups).
  const auto mask = [&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, std::initializer_list<double*> tiles) {
    if (!grouped || pts.only) return;
    const std::size_t m = i1 - i0;
    for (std::size_t e = i0; e < i1; ++e) {
      const int g = group_of(eval[pt_order[e]]);
      if (g < 0) continue;
      for (const auto& [rb, re] : visible[static_cast<std::size_t>(g)])
        for (std::size_t j = std::max(rb, j0); j < std::min(re, j1); ++j)
          for (double* t : tiles) t[(e - i0) + (j - j0) * m] = 0.0;
    }
  };

  // y: 3 ne x kk, rows 3e..3e+2 for the e-th point in plane order.
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(3 * static_cast<Eigen::Index>(ne), kk);
  const int rank = comm ? comm->rank() : 0, size = comm ? comm->size() : 1;
  std::vector<double> u(kPointBlock * kPanelBlock), v(u.size()), w(u.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (static_cast<int>(b % static_cast<std::size_t>(size)) != rank) continue;
    const auto [i0, i1, plane, group] = blocks[b];
    const std::size_t m = i1 - i0;
    const Eigen::Index mm = static_cast<Eigen::Index>(m);
    // Per component, and the normalwash path's n w_n apart (one plane per point block).
    Eigen::MatrixXd acc[4];
    for (auto& a : acc) a = Eigen::MatrixXd::Zero(mm, kk);
    for (const auto& r : pan_ranges)
      for (const auto& [sb, se] : seen(group, r.begin, r.end))
      for (std::size_t j0 = sb; j0 < se; j0 += kPanelBlock) {
        const std::size_t j1 = std::min(se, j0 + kPanelBlock), nj = j1 - j0;
        const auto blk = dp.middleRows(static_cast<Eigen::Index>(j0), static_cast<Eigen::Index>(nj));
        const Eigen::Index jj = static_cast<Eigen::Index>(nj);
        if (plane >= 0 && plane == r.key) {
          kernels::normalwash_tile(panels, kp, kn, mach, {i0, i1, j0, j1}, w.data(), m);
          mask(i0, i1, j0, j1, {w.data()});
          core::gemm_accumulate(w.data(), mm, jj, mm, blk, acc[3]);
          continue;
        }
        kernels::velocity_tile(panels, kp, mach, {i0, i1, j0, j1}, {u.data(), v.data(), w.data(), m});
        mask(i0, i1, j0, j1, {u.data(), v.data(), w.data()});
        core::gemm_accumulate(u.data(), mm, jj, mm, blk, acc[0]);
        core::gemm_accumulate(v.data(), mm, jj, mm, blk, acc[1]);
        core::gemm_accumulate(w.data(), mm, jj, mm, blk, acc[2]);
      }
    if (plane >= 0)
      for (int c = 0; c < 3; ++c)
        if (planes.normal[plane](c) != 0.0) acc[c] += planes.normal[plane](c) * acc[3];
    for (Eigen::Index q = 0; q < mm; ++q)
      for (int c = 0; c < 3; ++c) y.row(3 * (static_cast<Eigen::Index>(i0) + q) + c) = acc[c].row(q);
  }
  if (comm && size > 1) comm->allreduce_sum_inplace({y.data(), static_cast<std::size_t>(y.size())});
  if (!y.allFinite())
    throw AnalysisError("induced velocity at the force points has non-finite values (a point on a singular line)");

  Eigen::MatrixXd out(3 * static_cast<Eigen::Index>(np), k);  // every row written below
  for (std::size_t e = 0; e < ne; ++e) {
    const int p = eval[pt_order[e]];
    const auto ye = y.middleRows(3 * static_cast<Eigen::Index>(e), 3);
    out.middleRows(3 * p, 3) = ye.leftCols(k);
    if (sym && pts.mirror[p] != p) {
      const int q = pts.mirror[p];
      out.middleRows(3 * q, 3) = ye.rightCols(k);
      out.row(3 * q + 1) *= -1.0;  // reflection in y = 0
    }
  }
  return out;
}

}  // namespace flexstab::aero
