#include "flexstab/aero/forces.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace flexstab::aero {

ForceMaps build_force_maps(const geometry::PanelSet& ps, const Reference& ref) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  const Eigen::Index ns = static_cast<Eigen::Index>(ps.strips.size());
  ForceMaps f;
  f.force = Eigen::MatrixXd::Zero(3, n);
  f.moment = Eigen::MatrixXd::Zero(3, n);
  f.nearfield = Eigen::MatrixXd::Zero(3, n);
  std::vector<Eigen::Triplet<double>> circulation;
  circulation.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& strip = ps.strips[ps.strip[i]];
    // Circulation of a strip: Gamma = integral of dmu/dx = (V dCp / 2) * chord (panel sum).
    circulation.emplace_back(ps.strip[i], i, 0.25 * (ps.ca[i] + ps.cb[i]));
    if (ps.surfaces[strip.surface].noload) continue;
    const double a = ps.area[i] / ref.sref;
    const Eigen::Vector3d nv = ps.normal(i);
    f.force.col(i) = a * nv;
    f.moment.col(i) = a * (ps.centroid(i) - ref.point).cross(nv);
    f.nearfield.col(i) = a * ps.effective_normal(i);
  }
  f.circulation.resize(ns, n);
  f.circulation.setFromTriplets(circulation.begin(), circulation.end());
  // Trefftz plane: strip s sheds -Gamma_s at edge a and +Gamma_s at edge b (vortices along
  // +x); the normalwash at strip midpoints gives CDi = -(1/S) sum_t Gamma_t (v_t . n_t) w_t.
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(ns, ns);
  std::vector<Eigen::Vector2d> ea(ns), eb(ns), mid(ns), nrm(ns);
  std::vector<double> width(ns);
  for (Eigen::Index s = 0; s < ns; ++s) {
    const auto& st = ps.strips[s];
    const int p = st.first_panel;
    ea[s] = {ps.ya[p], ps.za[p]};
    eb[s] = {ps.yb[p], ps.zb[p]};
    mid[s] = 0.5 * (ea[s] + eb[s]);
    width[s] = (eb[s] - ea[s]).norm();
    nrm[s] = Eigen::Vector2d(-(eb[s] - ea[s]).y(), (eb[s] - ea[s]).x()) / width[s];
  }
  auto induced = [](const Eigen::Vector2d& m, const Eigen::Vector2d& q, const Eigen::Vector2d& n) {
    const Eigen::Vector2d d = m - q;
    const double r2 = d.squaredNorm();
    if (r2 < 1e-24) return 0.0;
    return (n.x() * (-d.y()) + n.y() * d.x()) / (2.0 * std::numbers::pi * r2);
  };
  for (Eigen::Index t = 0; t < ns; ++t) {
    if (ps.surfaces[ps.strips[t].surface].noload) continue;
    for (Eigen::Index s = 0; s < ns; ++s)
      k(t, s) = -width[t] / ref.sref * (induced(mid[t], eb[s], nrm[t]) - induced(mid[t], ea[s], nrm[t]));
  }
  f.trefftz = 0.5 * (k + k.transpose());
  return f;
}

SpanLoad span_loading(const geometry::PanelSet& ps, const Reference& ref, const Eigen::VectorXd& dcp) {
  SpanLoad out;
  for (std::size_t s = 0; s < ps.strips.size(); ++s) {
    const auto& st = ps.strips[s];
    double load = 0;  // lift per unit span over q: sum of dCp * panel area / strip width
    for (int i = st.first_panel; i < st.first_panel + st.panel_count; ++i) load += dcp[i] * ps.area[i];
    load /= st.width;
    out.surface.push_back(st.surface);
    out.y.push_back(st.mid_le.y());
    out.z.push_back(st.mid_le.z());
    out.chord.push_back(st.chord);
    out.ccl_over_cref.push_back(load / ref.cref);
    out.cl.push_back(load / st.chord);
  }
  return out;
}

}  // namespace flexstab::aero
