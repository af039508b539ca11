#include "flexstab/structure/aero_coupling.hpp"

#include "flexstab/core/error.hpp"
#include "flexstab/structure/spline.hpp"

namespace flexstab::structure {

namespace {

/// The panel-set surface named `name` on `side`, or -1.
int find_surface(const geometry::PanelSet& ps, const std::string& name, int side) {
  for (std::size_t s = 0; s < ps.surfaces.size(); ++s) {
    const auto& surf = ps.surfaces[s];
    const bool same = surf.is_duplicate ? surf.name == name + " (YDUP)" : surf.name == name;
    if (same && (side < 0) == surf.is_duplicate) return static_cast<int>(s);
  }
  return -1;
}

}  // namespace

AeroStructureCoupling couple(const geometry::PanelSet& ps, double scale, const AssembledModel& am,
                             const BeamModel* axes, const std::vector<AxisLoading>& loading,
                             const std::vector<PlateSplineLoading>& plates) {
  if (!loading.empty() && (!axes || static_cast<int>(loading.size()) != axes->axis_count()))
    throw std::invalid_argument("couple: one AxisLoading per axis expected");
  // Spline of each surface: axes 0.., then plates; a surface may be carried once.
  std::vector<int> spline_of_surface(ps.surfaces.size(), -1);
  std::vector<std::string> spline_name;
  auto claim = [&](const std::string& what, const std::string& surface, int side, int line) {
    const int s = find_surface(ps, surface, side);
    if (s < 0)
      throw InputError("structure", line, what + " surface",
                       side < 0 ? "a surface with YDUPLICATE (the spline carries its image)" : "a surface of the geometry",
                       "'" + surface + "'");
    if (spline_of_surface[s] >= 0)
      throw InputError("structure", line, what + " surface", "a surface no other spline carries",
                       "'" + surface + "' (also on " + spline_name[spline_of_surface[s]] + ")");
    spline_of_surface[s] = static_cast<int>(spline_name.size());
  };
  for (std::size_t a = 0; a < loading.size(); ++a) {
    if (!loading[a].surface.empty()) claim("axis '" + axes->axis(static_cast<int>(a)).name + "'", loading[a].surface, loading[a].side, 0);
    spline_name.push_back("axis '" + axes->axis(static_cast<int>(a)).name + "'");
  }
  for (const auto& p : plates) {
    claim("plate spline", p.surface, p.side, p.line);
    spline_name.push_back("the plate spline of '" + p.surface + "'");
  }
  // Which spline carries each surface (loading with an empty surface claims nothing).
  std::vector<int> surface_spline(ps.surfaces.size(), -1);
  for (std::size_t s = 0; s < ps.surfaces.size(); ++s) surface_spline[s] = spline_of_surface[s];

  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  const Eigen::Index full = 6 * static_cast<Eigen::Index>(am.positions.size());
  Eigen::MatrixXd rot = Eigen::MatrixXd::Zero(3 * n, full), tra = Eigen::MatrixXd::Zero(3 * n, full),
                  trc = Eigen::MatrixXd::Zero(3 * n, full);
  AeroStructureCoupling out;
  out.panel_axis.assign(ps.size(), -1);
  for (std::size_t s = 0; s < ps.surfaces.size(); ++s)
    if (surface_spline[s] < 0) out.rigid_surfaces.push_back(ps.surfaces[s].name);
  // Panels of each spline.
  std::vector<std::vector<Eigen::Index>> members(spline_name.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const int sp = surface_spline[ps.strips[ps.strip[i]].surface];
    if (sp < 0) continue;
    out.panel_axis[i] = sp;
    members[sp].push_back(i);
  }
  for (std::size_t sp = 0; sp < spline_name.size(); ++sp) {
    const auto& idx = members[sp];
    if (idx.empty()) continue;
    std::vector<Vec3> cps, cen;
    for (const auto i : idx) {
      cps.push_back(ps.control_point(i) * scale);
      cen.push_back(ps.centroid(i) * scale);
    }
    if (sp < loading.size()) {
      // Beam spline over the axis: columns over every node of the model.
      const BeamSpline r = beam_spline(*axes, static_cast<int>(sp), cps);
      const BeamSpline t = beam_spline(*axes, static_cast<int>(sp), cen);
      for (std::size_t k = 0; k < idx.size(); ++k) {
        rot.middleRows(3 * idx[k], 3) = r.point_rotation(static_cast<int>(k));
        tra.middleRows(3 * idx[k], 3) = t.point_translation(static_cast<int>(k));
        trc.middleRows(3 * idx[k], 3) = r.point_translation(static_cast<int>(k));
      }
      continue;
    }
    // Plate spline: the plane through the grids' centroid, normal the surface's mean panel
    // normal, x streamwise; w along the normal.
    const PlateSplineLoading& pl = plates[sp - loading.size()];
    std::vector<Vec3> grid;
    Vec3 origin = Vec3::Zero(), normal = Vec3::Zero();
    for (int node : pl.nodes) {
      if (node < 0 || node >= static_cast<int>(am.positions.size()))
        throw InputError("structure", pl.line, "plate spline of '" + pl.surface + "' nodes",
                         "nodes of the structural model", std::to_string(node));
      grid.push_back(am.positions[node]);
      origin += am.positions[node];
    }
    if (!grid.empty()) origin /= static_cast<double>(grid.size());
    for (const auto i : idx) normal += ps.normal(i) * ps.area[i];
    SplinePlane plane{origin, normal.normalized(), Vec3::UnitX()};
    std::vector<Vec3> points = cps;
    points.insert(points.end(), cen.begin(), cen.end());
    const SurfaceSpline ips = infinite_plate_spline(grid, points, plane, {pl.smoothing});
    const Vec3 nn = plane.normal.normalized();
    const Vec3 ex = (Vec3::UnitX() - nn * nn.x()).normalized();
    const Vec3 ey = nn.cross(ex);
    const Eigen::Index m = static_cast<Eigen::Index>(idx.size());
    for (Eigen::Index k = 0; k < m; ++k)
      for (std::size_t g = 0; g < pl.nodes.size(); ++g) {
        const Eigen::Index col = 6 * pl.nodes[g];
        const Eigen::Index gi = static_cast<Eigen::Index>(g);
        // w_s = n . u of the grid; theta = (dw/dy) ex - (dw/dx) ey at the control point.
        rot.block(3 * idx[k], col, 3, 3) += (ex * ips.dGdy(k, gi) - ey * ips.dGdx(k, gi)) * nn.transpose();
        tra.block(3 * idx[k], col, 3, 3) += nn * ips.G(m + k, gi) * nn.transpose();
        trc.block(3 * idx[k], col, 3, 3) += nn * ips.G(k, gi) * nn.transpose();
      }
  }
  const Eigen::MatrixXd T = am.expansion();
  out.rotation = rot * T;
  out.translation = tra * T;
  out.control_translation = trc * T;
  return out;
}

AeroStructureCoupling couple_axes(const geometry::PanelSet& ps, double scale, const BeamModel& model,
                                  const AssembledModel& am, const std::vector<AxisLoading>& loading) {
  return couple(ps, scale, am, &model, loading, {});
}

Eigen::MatrixXd AeroStructureCoupling::incidence(const geometry::PanelSet& ps) const {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  Eigen::MatrixXd B(n, rotation.cols());
  const Vec3 w = Vec3::UnitX();
  for (Eigen::Index i = 0; i < n; ++i) {
    // NOALBE surface: the free stream does not enter its tangency condition, so neither does
    // the rotation of its normals (AVL asetup.f, GDCALC: VC = 0 where LVALBE is false).
    if (ps.surfaces[ps.strips[ps.strip[i]].surface].noalbe) {
      B.row(i).setZero();
      continue;
    }
    // -(w . (theta x e)) = -theta . (e x w)
    const Vec3 k = ps.effective_normal(i).cross(w);
    B.row(i) = -(k.transpose() * rotation.middleRows(3 * i, 3));
  }
  return B;
}

Eigen::MatrixXd AeroStructureCoupling::translation_incidence(const geometry::PanelSet& ps) const {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  Eigen::MatrixXd Bt(n, control_translation.cols());
  for (Eigen::Index i = 0; i < n; ++i) {
    // NOALBE: the motion of its points, like the free stream and the rotation, stays out.
    if (ps.surfaces[ps.strips[ps.strip[i]].surface].noalbe) {
      Bt.row(i).setZero();
      continue;
    }
    // The air relative to a point moving at u' is V w - u', so rhs_i = -(V_rel / V . e_i)
    // gains (u' / V) . e_i: the sign of the rotation columns, whose points move at Omega x r.
    const Vec3 e = ps.effective_normal(i);
    Bt.row(i) = e.transpose() * control_translation.middleRows(3 * i, 3);
  }
  return Bt;
}

Eigen::MatrixXd AeroStructureCoupling::load(const geometry::PanelSet& ps, double scale) const {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  Eigen::MatrixXd L(translation.cols(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 f = ps.normal(i) * (ps.area[i] * scale * scale);
    L.col(i) = translation.middleRows(3 * i, 3).transpose() * f;
  }
  return L;
}

}  // namespace flexstab::structure
