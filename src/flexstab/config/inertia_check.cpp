#include "flexstab/config/inertia_check.hpp"

#include <fmt/format.h>

namespace flexstab::config {

void check_inertia(const Node& at, const Eigen::Matrix3d& J) {
  const Eigen::Vector3d p = J.selfadjointView<Eigen::Lower>().eigenvalues();  // ascending
  if (p.minCoeff() <= 0) at.fail("a positive definite inertia tensor", "one that is not");
  if (p(0) + p(1) < p(2) * (1.0 - 1e-6))
    at.fail("principal moments with I1 + I2 >= I3 (a real mass distribution)",
            fmt::format("principal moments {:.6g}, {:.6g}, {:.6g} kg m^2", p(0), p(1), p(2)));
}

}  // namespace flexstab::config
