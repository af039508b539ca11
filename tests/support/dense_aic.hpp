// The whole aircraft's AIC written entry by entry for tests: the kernel normalwash
// n_i . v_j(P_i) / V from velocity_tile one pair at a time (no tiles, no symmetry, no
// normalwash shortcut), optionally with the strip conditions applied through
// StripConditions::entry. The reference the distributed and split assemblies are held to.
#pragma once
#include <Eigen/Dense>

#include "flexstab/aero/aic_system.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::support {

inline Eigen::MatrixXd dense_kernel_aic(const geometry::PanelSet& ps, double mach, bool strip_conditions = false) {
  const aero::StripConditions cond(ps, mach);
  const auto p = ps.kernel_panels();
  const auto q = ps.control_points();
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      double u = 0, v = 0, w = 0;
      const std::size_t r = static_cast<std::size_t>(i), c = static_cast<std::size_t>(j);
      kernels::velocity_tile(p, q, mach, {r, r + 1, c, c + 1}, {&u, &v, &w, 1});
      const double k = ps.nx[r] * u + ps.ny[r] * v + ps.nz[r] * w;
      a(i, j) = strip_conditions && !cond.empty() ? cond.entry(static_cast<int>(i), static_cast<int>(j), k) : k;
    }
  return a;
}

}  // namespace flexstab::support
