#include "flexstab/aero/induced_velocity.hpp"

#include <algorithm>
#include <stdexcept>

#include "flexstab/core/error.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

Eigen::MatrixXd induced_velocity(const geometry::PanelSet& ps, const FieldPoints& pts, double mach,
                                 const Eigen::MatrixXd& dcp, const parallel::Communicator* comm) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  const Eigen::Index k = dcp.cols();
  const std::size_t np = pts.x.size();
  if (dcp.rows() != n) throw std::invalid_argument("induced_velocity: pressures do not match the panels");
  const bool sym = !pts.mirror.empty();
  if (sym && !ps.symmetric()) throw std::invalid_argument("induced_velocity: mirrored points need a symmetric panel set");

  // The points evaluated, and the pressure columns they are evaluated for.
  std::vector<int> eval;
  for (std::size_t p = 0; p < np; ++p)
    if (!sym || pts.mirror[p] == static_cast<int>(p) || pts.y[p] > 0.0) eval.push_back(static_cast<int>(p));
  Eigen::MatrixXd d(n, sym ? 2 * k : k);
  d.leftCols(k) = dcp;
  // The mirror image of pressures dCp: pairs swap; a panel in the plane y = 0 is its own
  // image with its normal reversed, so its image pressure is -dCp.
  if (sym)
    for (Eigen::Index j = 0; j < n; ++j)
      d.row(j).tail(k) = ps.mirror[j] == j ? Eigen::RowVectorXd(-dcp.row(j)) : Eigen::RowVectorXd(dcp.row(ps.mirror[j]));
  const Eigen::Index kk = d.cols();

  std::vector<double> ex, ey, ez;
  for (int p : eval) ex.push_back(pts.x[p]), ey.push_back(pts.y[p]), ez.push_back(pts.z[p]);
  const std::size_t ne = eval.size();
  const kernels::Points kp{ne, ex.data(), ey.data(), ez.data()};
  const kernels::Panels panels = ps.kernel_panels();

  // y: 3 ne x kk, rows 3e..3e+2 for evaluated point e.
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(3 * static_cast<Eigen::Index>(ne), kk);
  constexpr std::size_t kPointBlock = 128, kPanelBlock = 512;
  const std::size_t nblocks = (ne + kPointBlock - 1) / kPointBlock;
  const int rank = comm ? comm->rank() : 0, size = comm ? comm->size() : 1;
  std::vector<double> u(kPointBlock * kPanelBlock), v(u.size()), w(u.size());
  for (std::size_t b = 0; b < nblocks; ++b) {
    if (static_cast<int>(b % static_cast<std::size_t>(size)) != rank) continue;
    const std::size_t i0 = b * kPointBlock, i1 = std::min(ne, i0 + kPointBlock), m = i1 - i0;
    Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(3 * static_cast<Eigen::Index>(m), kk);
    for (std::size_t j0 = 0; j0 < ps.size(); j0 += kPanelBlock) {
      const std::size_t j1 = std::min(ps.size(), j0 + kPanelBlock), nj = j1 - j0;
      kernels::velocity_tile(panels, kp, mach, {i0, i1, j0, j1}, {u.data(), v.data(), w.data(), m});
      const auto blk = d.middleRows(static_cast<Eigen::Index>(j0), static_cast<Eigen::Index>(nj));
      using Map = Eigen::Map<const Eigen::MatrixXd>;
      const Eigen::Index mm = static_cast<Eigen::Index>(m), jj = static_cast<Eigen::Index>(nj);
      const Eigen::MatrixXd cu = Map(u.data(), mm, jj) * blk, cv = Map(v.data(), mm, jj) * blk,
                            cw = Map(w.data(), mm, jj) * blk;
      for (Eigen::Index r = 0; r < mm; ++r) {
        acc.row(3 * r) += cu.row(r);
        acc.row(3 * r + 1) += cv.row(r);
        acc.row(3 * r + 2) += cw.row(r);
      }
    }
    y.middleRows(3 * static_cast<Eigen::Index>(i0), acc.rows()) = acc;
  }
  if (comm && size > 1) comm->allreduce_sum_inplace({y.data(), static_cast<std::size_t>(y.size())});
  if (!y.allFinite())
    throw AnalysisError("induced velocity at the force points has non-finite values (a point on a singular line)");

  Eigen::MatrixXd out(3 * static_cast<Eigen::Index>(np), k);
  for (std::size_t e = 0; e < ne; ++e) {
    const int p = eval[e];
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
