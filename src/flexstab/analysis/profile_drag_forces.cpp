#include "flexstab/analysis/profile_drag_forces.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

namespace flexstab::analysis {

ProfileDragStrips profile_drag_strips(const geometry::PanelSet& ps, const aero::Reference& ref,
                                      const Eigen::MatrixXd& dcp) {
  if (dcp.rows() != static_cast<Eigen::Index>(ps.size()))
    throw std::invalid_argument("profile drag: unit solutions do not match the panels");
  ProfileDragStrips out;
  std::vector<Eigen::RowVectorXd> rows;
  for (const auto& st : ps.strips) {
    // AVL: LVISCSTRP (CDmin of the interpolated polar not 0), and LFLOAD for the totals.
    if (st.polar.empty() || ps.surfaces[st.surface].noload) continue;
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(dcp.cols());
    double area = 0;
    for (int i = st.first_panel; i < st.first_panel + st.panel_count; ++i) {
      row += ps.area[i] * dcp.row(i);
      area += ps.area[i];
    }
    if (!(area > 0)) continue;  // a strip between two zero chords has no area (and no drag)
    // aero.f: XR = RLE(1,J) + 0.25*CR, YR = RLE(2,J), ZR = RLE(3,J).
    const Eigen::Vector3d arm = st.mid_le + Eigen::Vector3d(0.25 * st.chord, 0, 0) - ref.point;
    out.polar.push_back(st.polar);
    out.weight.push_back(area / ref.sref);
    out.ax.push_back(arm.x());
    out.ay.push_back(arm.y());
    out.az.push_back(arm.z());
    rows.push_back(row / area);
  }
  out.cl.resize(static_cast<Eigen::Index>(rows.size()), dcp.cols());
  for (std::size_t s = 0; s < rows.size(); ++s) out.cl.row(static_cast<Eigen::Index>(s)) = rows[s];
  return out;
}

template <class T>
void profile_drag_forces(const ProfileDragStrips& strips, const Eigen::Matrix<T, Eigen::Dynamic, 1>& c,
                         Eigen::Matrix<T, 3, 1>& force, Eigen::Matrix<T, 3, 1>& moment) {
  using std::sqrt;
  force.setConstant(T(0.0));
  moment.setConstant(T(0.0));
  if (strips.empty()) return;
  if (c.size() != strips.cl.cols() || c.size() < 6)
    throw std::invalid_argument("profile drag: the combination does not match the unit solutions");
  const T w[3] = {c(aero::UnitRhs::wind), c(aero::UnitRhs::wind + 1), c(aero::UnitRhs::wind + 2)};
  const T om[3] = {c(aero::UnitRhs::rotation), c(aero::UnitRhs::rotation + 1), c(aero::UnitRhs::rotation + 2)};
  for (std::size_t s = 0; s < strips.polar.size(); ++s) {
    const Eigen::Index r = static_cast<Eigen::Index>(s);
    T cl(0.0);
    for (Eigen::Index k = 0; k < c.size(); ++k) cl += strips.cl(r, k) * c(k);
    const T cd = config::profile_cd(strips.polar[s], cl);
    // VEFF = VINF + RROT x WROT at the quarter-chord point (aero.f), here w + a x Omega.
    const double a[3] = {strips.ax[s], strips.ay[s], strips.az[s]};
    const T v[3] = {w[0] + (a[1] * om[2] - a[2] * om[1]), w[1] + (a[2] * om[0] - a[0] * om[2]),
                    w[2] + (a[0] * om[1] - a[1] * om[0])};
    // DCVF = VEFF |VEFF| CDV per strip area; |VEFF| without conjugates (complex step).
    const T scale = strips.weight[s] * cd * sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const T f[3] = {scale * v[0], scale * v[1], scale * v[2]};
    for (int i = 0; i < 3; ++i) force(i) += f[i];
    moment(0) += a[1] * f[2] - a[2] * f[1];
    moment(1) += a[2] * f[0] - a[0] * f[2];
    moment(2) += a[0] * f[1] - a[1] * f[0];
  }
}

template void profile_drag_forces<double>(const ProfileDragStrips&, const Eigen::VectorXd&, Eigen::Vector3d&,
                                          Eigen::Vector3d&);
template void profile_drag_forces<std::complex<double>>(const ProfileDragStrips&, const Eigen::VectorXcd&,
                                                        Eigen::Vector3cd&, Eigen::Vector3cd&);

}  // namespace flexstab::analysis
