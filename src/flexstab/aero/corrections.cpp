#include "flexstab/aero/corrections.hpp"

#include <cmath>

#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

std::vector<int> surface_panels(const geometry::PanelSet& ps, const std::string& name) {
  std::vector<int> out;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::string& s = ps.surfaces[ps.strips[ps.strip[i]].surface].name;
    if (s == name || s == name + " (YDUP)") out.push_back(static_cast<int>(i));
  }
  if (out.empty()) throw InputError("corrections", 0, "surface", "a surface of the geometry", "'" + name + "'");
  return out;
}

void apply_incidence(geometry::PanelSet& ps, const AeroCorrections& c) {
  for (const auto& [name, deg] : c.incidence_deg) {
    const double th = deg * core::kRadPerDeg;
    for (int i : surface_panels(ps, name)) {
      // Nose up about the strip's span axis, as the section incidence (geometry/panel_set.cpp).
      const Eigen::Vector3d axis = ps.strips[ps.strip[i]].span_axis;
      const Eigen::Vector3d e = ps.effective_normal(i);
      const Eigen::Vector3d t = e * std::cos(th) + axis.cross(e) * std::sin(th);
      ps.ex[i] = t.x(), ps.ey[i] = t.y(), ps.ez[i] = t.z();
    }
  }
}

namespace {
double kernel_entry(const geometry::PanelSet& ps, double mach, int row, int col) {
  const kernels::Panels p = ps.kernel_panels();
  const kernels::Points q = ps.control_points();
  double u = 0, v = 0, w = 0;
  const std::size_t i = static_cast<std::size_t>(row), j = static_cast<std::size_t>(col);
  kernels::velocity_tile(p, q, mach, {i, i + 1, j, j + 1}, {&u, &v, &w, 1});
  return ps.nx[i] * u + ps.ny[i] * v + ps.nz[i] * w;
}
}  // namespace

double aic_entry(const geometry::PanelSet& ps, double mach, int row, int col) {
  // As assembled: NOWAKE and CLAF rows included (StripConditions).
  return StripConditions(ps, mach).entry(row, col, kernel_entry(ps, mach, row, col));
}

CorrectedSolver::CorrectedSolver(const AicSystem& aic, const geometry::PanelSet& ps, const AeroCorrections& c)
    : aic_(aic) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  if (c.panel_factor.size() || !c.incidence_factor.empty()) {
    factor_ = c.panel_factor.size() ? c.panel_factor : Eigen::VectorXd::Ones(n);
    if (factor_.size() != n)
      throw InputError("corrections", 0, "incidence factors", std::to_string(n) + " values (one per panel)",
                       std::to_string(factor_.size()));
    for (const auto& [name, f] : c.incidence_factor)
      for (int i : surface_panels(ps, name)) factor_(i) *= f;
  }
  if (c.aic.empty()) return;
  const Eigen::Index k = static_cast<Eigen::Index>(c.aic.size());
  delta_.resize(k);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, k);
  for (Eigen::Index r = 0; r < k; ++r) {
    const AicEntry& e = c.aic[static_cast<std::size_t>(r)];
    if (e.row < 0 || e.row >= n || e.col < 0 || e.col >= n)
      throw InputError("corrections", 0, "aic entry", "panel indices 0.." + std::to_string(n - 1),
                       std::to_string(e.row) + ", " + std::to_string(e.col));
    // The identity needs A^-1 U, and solve() zeroes a NOWAKE circulation row of U.
    if (aic.strip_conditions().circulation_row(e.row))
      throw InputError("corrections", 0, "aic entry",
                       "a row that is not a NOWAKE strip's zero-circulation condition",
                       "row " + std::to_string(e.row));
    rows_.push_back(e.row);
    cols_.push_back(e.col);
    const double entry = aic.strip_conditions().entry(e.row, e.col, kernel_entry(ps, aic.mach(), e.row, e.col));
    delta_(r) = e.replace ? e.value - entry : e.value;
    U(e.row, r) = delta_(r);
  }
  AinvU_ = aic_.solve(U);
  Eigen::MatrixXd cap = Eigen::MatrixXd::Identity(k, k);
  for (Eigen::Index r = 0; r < k; ++r)
    for (Eigen::Index s = 0; s < k; ++s) cap(r, s) += AinvU_(cols_[static_cast<std::size_t>(r)], s);
  cap_.compute(cap);
  if (!(std::abs(cap_.determinant()) > 1e-12))
    throw AnalysisError("the corrected AIC is singular (the AIC corrections cancel a pivot)");
}

Eigen::MatrixXd CorrectedSolver::solve(const Eigen::MatrixXd& rhs) const {
  Eigen::MatrixXd b = rhs;
  if (factor_.size()) b = factor_.asDiagonal() * rhs;
  Eigen::MatrixXd x = aic_.solve(b);
  if (rows_.empty()) return x;
  Eigen::MatrixXd vx(static_cast<Eigen::Index>(cols_.size()), x.cols());
  for (std::size_t r = 0; r < cols_.size(); ++r) vx.row(static_cast<Eigen::Index>(r)) = x.row(cols_[r]);
  return x - AinvU_ * cap_.solve(vx);
}

}  // namespace flexstab::aero
