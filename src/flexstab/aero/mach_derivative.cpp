#include "flexstab/aero/mach_derivative.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "flexstab/aero/aic_layout.hpp"
#include "flexstab/aero/aic_system.hpp"
#include "flexstab/core/tile_products.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

double mach_step(double mach) {
  if (mach <= 0.0) return 0.0;
  double h = 1e-4 * mach;
  if (mach < 1.0) h = std::min(h, 0.5 * std::max(0.98 - mach, 0.0));
  else h = std::min(h, 0.5 * std::max(mach - 1.02, 0.0));
  return h;
}

namespace {

/// (L(M + h) - L(M - h)) / 2h times x for the rows [i0, i1) and columns [j0, j1) of one
/// system, accumulated into y (rows i0.., columns of x), from its two generators.
struct Difference {
  std::vector<double> tp, tm;
  void add(parallel::DistMatrix::TileGenerator& gp, parallel::DistMatrix::TileGenerator& gm, double h,
           kernels::Block b, const Eigen::MatrixXd& x, Eigen::MatrixXd& y) {
    const std::size_t m = b.i1 - b.i0, w = b.j1 - b.j0;
    if (m == 0 || w == 0) return;
    tp.resize(m * w), tm.resize(m * w);
    gp(b.i0, b.i1, b.j0, b.j1, tp.data(), m);
    gm(b.i0, b.i1, b.j0, b.j1, tm.data(), m);
    for (std::size_t e = 0; e < m * w; ++e) tp[e] = (tp[e] - tm[e]) / (2.0 * h);
    core::gemm_accumulate(tp.data(), static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(w),
                          static_cast<Eigen::Index>(m), x.middleRows(static_cast<Eigen::Index>(b.j0), static_cast<Eigen::Index>(w)),
                          y.middleRows(static_cast<Eigen::Index>(b.i0), static_cast<Eigen::Index>(m)));
  }
};

}  // namespace

// On a symmetric panel set the product goes through the symmetric and antisymmetric
// systems (aic_layout.hpp), as AicSystem::solve does: x = xs + xa on a pair's primary
// panel, xs - xa on its partner, xa on the centre panels; then A x = S xs + A_a xa on the
// primary rows, S xs - A_a xa on their partners, A_a xa on the centre rows. Each kernel
// evaluation of the pair part serves both systems: n^2 / 2 evaluations per Mach number
// instead of n^2.
Eigen::MatrixXd aic_mach_derivative_times(const geometry::PanelSet& ps, double mach, const Eigen::MatrixXd& x,
                                          const parallel::Communicator* comm) {
  const std::size_t n = ps.size();
  if (static_cast<std::size_t>(x.rows()) != n) throw std::invalid_argument("aic_mach_derivative_times: wrong rows");
  const Eigen::Index k = x.cols();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(x.rows(), k);
  const double h = mach_step(mach);
  if (h == 0.0 || n == 0) return out;
  const StripConditions up(ps, mach + h), down(ps, mach - h);
  const SplitLayouts split = split_layouts(ps, true);
  constexpr std::size_t kRows = 64, kCols = 512;
  const std::size_t rank = comm ? static_cast<std::size_t>(comm->rank()) : 0;
  const std::size_t size = comm ? static_cast<std::size_t>(comm->size()) : 1;
  const auto sum = [&](Eigen::MatrixXd& y) {
    if (comm && comm->size() > 1)
      comm->allreduce_sum_inplace(std::span<double>(y.data(), static_cast<std::size_t>(y.size())));
  };
  Difference diff;
  if (!split.symmetric) {
    auto gp = normalwash_generator(split.full, mach + h, kRows, up), gm = normalwash_generator(split.full, mach - h, kRows, down);
    for (std::size_t i0 = rank * kRows; i0 < n; i0 += size * kRows)
      for (std::size_t j0 = 0; j0 < n; j0 += kCols)
        diff.add(gp, gm, h, {i0, std::min(n, i0 + kRows), j0, std::min(n, j0 + kCols)}, x, out);
    sum(out);
    return out;
  }
  const std::size_t hp = split.half.size(), na = split.anti->size();
  Eigen::MatrixXd xs(static_cast<Eigen::Index>(hp), k), xa(static_cast<Eigen::Index>(na), k);
  for (std::size_t r = 0; r < hp; ++r) {
    const int i = split.half[r], m = ps.mirror[static_cast<std::size_t>(i)];
    xs.row(static_cast<Eigen::Index>(r)) = 0.5 * (x.row(i) + x.row(m));
    xa.row(static_cast<Eigen::Index>(r)) = 0.5 * (x.row(i) - x.row(m));
  }
  for (std::size_t r = 0; r < split.centre.size(); ++r) xa.row(static_cast<Eigen::Index>(hp + r)) = x.row(split.centre[r]);
  Eigen::MatrixXd ys = Eigen::MatrixXd::Zero(xs.rows(), k), ya = Eigen::MatrixXd::Zero(xa.rows(), k);
  auto ap = normalwash_generator(split.anti, mach + h, kRows, up), am = normalwash_generator(split.anti, mach - h, kRows, down);
  std::vector<double> sp(kRows * kCols), sm(sp.size()), aap(sp.size()), aam(sp.size()), scratch;
  for (std::size_t i0 = rank * kRows; i0 < na; i0 += size * kRows) {
    const std::size_t i1 = std::min(na, i0 + kRows);
    for (std::size_t j0 = 0; j0 < na; j0 += kCols) {
      const std::size_t j1 = std::min(na, j0 + kCols);
      const std::size_t pi1 = std::min(i1, hp), pj1 = std::min(j1, hp);
      if (i0 < pi1 && j0 < pj1) {
        const std::size_t m = pi1 - i0, w = pj1 - j0;
        fill_pair_tiles(split, mach + h, up, {i0, pi1, j0, pj1}, sp.data(), m, aap.data(), m, scratch);
        fill_pair_tiles(split, mach - h, down, {i0, pi1, j0, pj1}, sm.data(), m, aam.data(), m, scratch);
        for (std::size_t e = 0; e < m * w; ++e) {
          sp[e] = (sp[e] - sm[e]) / (2.0 * h);
          aap[e] = (aap[e] - aam[e]) / (2.0 * h);
        }
        const Eigen::Index mi = static_cast<Eigen::Index>(m), wi = static_cast<Eigen::Index>(w);
        const Eigen::Index r0 = static_cast<Eigen::Index>(i0), c0 = static_cast<Eigen::Index>(j0);
        core::gemm_accumulate(sp.data(), mi, wi, mi, xs.middleRows(c0, wi), ys.middleRows(r0, mi));
        core::gemm_accumulate(aap.data(), mi, wi, mi, xa.middleRows(c0, wi), ya.middleRows(r0, mi));
        diff.add(ap, am, h, {i0, pi1, pj1, j1}, xa, ya);  // centre columns
      } else if (i0 < pi1) {
        diff.add(ap, am, h, {i0, pi1, j0, j1}, xa, ya);
      }
      if (i1 > hp) diff.add(ap, am, h, {std::max(i0, hp), i1, j0, j1}, xa, ya);  // centre rows
    }
  }
  sum(ys), sum(ya);
  for (std::size_t r = 0; r < hp; ++r) {
    const int i = split.half[r], m = ps.mirror[static_cast<std::size_t>(i)];
    const Eigen::Index ri = static_cast<Eigen::Index>(r);
    out.row(i) = ys.row(ri) + ya.row(ri);
    out.row(m) = ys.row(ri) - ya.row(ri);
  }
  for (std::size_t r = 0; r < split.centre.size(); ++r) out.row(split.centre[r]) = ya.row(static_cast<Eigen::Index>(hp + r));
  return out;
}

}  // namespace flexstab::aero
