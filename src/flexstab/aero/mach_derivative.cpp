#include "flexstab/aero/mach_derivative.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "flexstab/aero/aic_system.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

double mach_step(double mach) {
  if (mach <= 0.0) return 0.0;
  double h = 1e-4 * mach;
  if (mach < 1.0) h = std::min(h, 0.5 * std::max(0.98 - mach, 0.0));
  else h = std::min(h, 0.5 * std::max(mach - 1.02, 0.0));
  return h;
}

Eigen::MatrixXd aic_mach_derivative_times(const geometry::PanelSet& ps, double mach, const Eigen::MatrixXd& x,
                                          const parallel::Communicator* comm) {
  const std::size_t n = ps.size();
  if (static_cast<std::size_t>(x.rows()) != n) throw std::invalid_argument("aic_mach_derivative_times: wrong rows");
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  const double h = mach_step(mach);
  if (h == 0.0 || n == 0) return out;
  const StripConditions up(ps, mach + h), down(ps, mach - h);
  const kernels::Panels panels = ps.kernel_panels();
  const kernels::Points pts = ps.control_points();
  const kernels::Normals nrm{n, ps.nx.data(), ps.ny.data(), ps.nz.data()};
  constexpr std::size_t kRows = 64;
  const std::size_t blocks = (n + kRows - 1) / kRows;
  const std::size_t rank = comm ? static_cast<std::size_t>(comm->rank()) : 0;
  const std::size_t size = comm ? static_cast<std::size_t>(comm->size()) : 1;
  std::vector<double> tp, tm;
  for (std::size_t b = rank; b < blocks; b += size) {
    const std::size_t i0 = b * kRows, i1 = std::min(n, i0 + kRows), m = i1 - i0;
    tp.assign(m * n, 0.0), tm.assign(m * n, 0.0);
    kernels::normalwash_tile(panels, pts, nrm, mach + h, {i0, i1, 0, n}, tp.data(), m);
    kernels::normalwash_tile(panels, pts, nrm, mach - h, {i0, i1, 0, n}, tm.data(), m);
    Eigen::MatrixXd d(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < m; ++i) {
        const int ii = static_cast<int>(i0 + i), jj = static_cast<int>(j);
        const double ap = up.empty() ? tp[i + j * m] : up.entry(ii, jj, tp[i + j * m]);
        const double am = down.empty() ? tm[i + j * m] : down.entry(ii, jj, tm[i + j * m]);
        d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (ap - am) / (2.0 * h);
      }
    out.middleRows(static_cast<Eigen::Index>(i0), static_cast<Eigen::Index>(m)) = d * x;
  }
  if (comm && comm->size() > 1)
    comm->allreduce_sum_inplace(std::span<double>(out.data(), static_cast<std::size_t>(out.size())));
  return out;
}

}  // namespace flexstab::aero
