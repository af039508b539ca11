#include "flexstab/aero/boundary_conditions.hpp"

namespace flexstab::aero {

UnitRhs unit_right_hand_sides(const geometry::PanelSet& ps, const Reference& ref) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  const std::size_t nc = ps.control_names.size();
  UnitRhs out;
  out.control_count = nc;
  out.columns = Eigen::MatrixXd::Zero(n, UnitRhs::controls + 3 * static_cast<Eigen::Index>(nc));
  // NOALBE (AVL asetup.f, GUCALC: LVALBE false): the free-stream velocity and rotation do not
  // enter the tangency condition of the surface's control points, so their rows stay 0 in
  // every wind, rotation and (since those multiply the same velocity) control column.
  auto noalbe = [&](Eigen::Index i) { return ps.surfaces[ps.strips[ps.strip[i]].surface].noalbe; };
  for (Eigen::Index i = 0; i < n; ++i) {
    if (noalbe(i)) continue;
    const Eigen::Vector3d e = ps.effective_normal(i);
    const Eigen::Vector3d rho = ps.control_point(i) - ref.point;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d ek = Eigen::Vector3d::Unit(k);
      out.columns(i, UnitRhs::wind + k) = -e(k);
      out.columns(i, UnitRhs::rotation + k) = ek.cross(rho).dot(e);
    }
  }
  // A deflection delta rotates e about the hinge h: e -> e + delta g (h x e), to first order.
  for (std::size_t c = 0; c < nc; ++c)
    for (const auto& link : ps.controls[c]) {
      if (noalbe(link.panel)) continue;
      const Eigen::Vector3d de = link.gain * link.hinge.cross(ps.effective_normal(link.panel));
      for (int k = 0; k < 3; ++k)
        out.columns(link.panel, UnitRhs::controls + 3 * static_cast<Eigen::Index>(c) + k) = -de(k);
    }
  return out;
}

}  // namespace flexstab::aero
