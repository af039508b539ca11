#include "flexstab/geometry/panel_set.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "flexstab/config/avl_model.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/core/memory.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/geometry/panel_checks.hpp"
#include "flexstab/geometry/spacing.hpp"
#include "flexstab/geometry/strip_matching.hpp"

namespace flexstab::geometry {

using core::kRadPerDeg;

namespace {

using Vec = Eigen::Vector3d;

Vec vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/// Spanwise node fractions for each section interval of a surface. With a surface-wide
/// Nspan the nodes are spread over the whole arc length with the surface spacing and each
/// interior section grabs its nearest node (as AVL does); per-section Nspan wins.
/// Explicit division fractions (a NASTRAN LSPAN/LCHORD list) refined: refine >= 1 splits
/// each interval into round(refine) equal parts; refine < 1 keeps every round(1/refine)-th
/// node (and the last), so that the coarser panelings of an error estimate or a convergence
/// study are coarser here too.
std::vector<double> refined_nodes(const std::vector<double>& d, double refine) {
  if (refine < 1.0) {
    const std::size_t m = static_cast<std::size_t>(std::max(1L, std::lround(1.0 / refine)));
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < d.size(); i += m) out.push_back(d[i]);
    out.push_back(1.0);
    return out;
  }
  const int k = std::max(1, static_cast<int>(std::lround(refine)));
  std::vector<double> out{d.front()};
  for (std::size_t i = 1; i < d.size(); ++i)
    for (int j = 1; j <= k; ++j) out.push_back(d[i - 1] + (d[i] - d[i - 1]) * j / k);
  out.back() = 1.0;
  return out;
}

std::vector<std::vector<double>> span_nodes(const config::AvlSurface& s, double refine,
                                            const std::string& file) {
  const std::size_t nint = s.sections.size() - 1;
  std::vector<double> len(nint);
  double total = 0;
  for (std::size_t k = 0; k < nint; ++k) {
    const Vec a = vec(s.sections[k].xle), b = vec(s.sections[k + 1].xle);
    len[k] = std::hypot(b.y() - a.y(), b.z() - a.z());
    total += len[k];
  }
  std::vector<std::vector<double>> out(nint);
  if (std::all_of(s.sections.begin(), s.sections.end() - 1, [](const auto& sec) { return !sec.span_nodes.empty(); })) {
    for (std::size_t k = 0; k < nint; ++k) out[k] = refined_nodes(s.sections[k].span_nodes, refine);
    return out;
  }
  const bool per_section = std::all_of(s.sections.begin(), s.sections.end() - 1,
                                       [](const auto& sec) { return sec.nspan > 0; });
  if (s.nspan <= 0 && !per_section)
    throw InputError(file, s.line, "SURFACE " + s.name + " Nspan",
                     "Nspan on the SURFACE line or on every SECTION", "neither");
  if (s.nspan > 0 && !per_section) {
    const int n = std::max<int>(static_cast<int>(nint), static_cast<int>(std::lround(s.nspan * refine)));
    std::vector<double> g = spacing_nodes(n, s.sspace);
    for (double& v : g) v *= total;
    // Snap the nearest node onto each interior section boundary.
    double acc = 0;
    std::vector<int> snap(nint + 1, 0);
    snap[nint] = n;
    for (std::size_t k = 1; k < nint; ++k) {
      acc += len[k - 1];
      int best = 1;
      for (int j = 1; j < n; ++j)
        if (std::abs(g[j] - acc) < std::abs(g[best] - acc)) best = j;
      best = std::max(best, snap[k - 1] + 1);
      snap[k] = best;
      g[best] = acc;
    }
    bool ok = true;
    for (std::size_t k = 0; k < nint; ++k) ok = ok && snap[k + 1] > snap[k] && snap[k + 1] <= n;
    if (ok) {
      double a0 = 0;
      for (std::size_t k = 0; k < nint; ++k) {
        for (int j = snap[k]; j <= snap[k + 1]; ++j)
          out[k].push_back(len[k] > 0 ? (g[j] - a0) / len[k] : double(j - snap[k]) / (snap[k + 1] - snap[k]));
        out[k].front() = 0.0;
        out[k].back() = 1.0;
        a0 += len[k];
      }
      return out;
    }
    // Too few nodes for the sections: fall back to a proportional share per interval.
    for (std::size_t k = 0; k < nint; ++k) {
      const int nk = std::max(1, static_cast<int>(std::lround(n * len[k] / total)));
      out[k] = spacing_nodes(nk, s.sspace);
    }
    return out;
  }
  for (std::size_t k = 0; k < nint; ++k) {
    const auto& sec = s.sections[k];
    const int nk = std::max(1, static_cast<int>(std::lround(sec.nspan * refine)));
    out[k] = spacing_nodes(nk, sec.sspace);
  }
  return out;
}

struct Builder {
  PanelSet& ps;
  double f;

  void add_panel(const Vec& la, double ca, const Vec& lb, double cb, const Vec& n_eff, int strip) {
    ps.xa.push_back(la.x()); ps.ya.push_back(la.y()); ps.za.push_back(la.z()); ps.ca.push_back(ca);
    ps.xb.push_back(lb.x()); ps.yb.push_back(lb.y()); ps.zb.push_back(lb.z()); ps.cb.push_back(cb);
    const double dy = lb.y() - la.y(), dz = lb.z() - la.z();
    const double w = std::hypot(dy, dz);
    const Vec n(0.0, -dz / w, dy / w);
    ps.nx.push_back(n.x()); ps.ny.push_back(n.y()); ps.nz.push_back(n.z());
    ps.ex.push_back(n_eff.x()); ps.ey.push_back(n_eff.y()); ps.ez.push_back(n_eff.z());
    const Vec mid = 0.5 * (la + lb);
    const double cm = 0.5 * (ca + cb);
    ps.cpx.push_back(mid.x() + f * cm); ps.cpy.push_back(mid.y()); ps.cpz.push_back(mid.z());
    // Trapezoid area and centroid: chord c(t) = ca + t (cb - ca), leading edge linear in t.
    const double A = w * cm;
    const double int_c = cm;
    const double int_tc = ca / 2 + (cb - ca) / 3;
    const double int_c2 = (ca * ca + ca * cb + cb * cb) / 3;
    const double tbar = int_tc / int_c;
    const double xbar = (la.x() * int_c + (lb.x() - la.x()) * int_tc + 0.5 * int_c2) / int_c;
    ps.area.push_back(A);
    ps.gx.push_back(xbar);
    ps.gy.push_back(la.y() + tbar * dy);
    ps.gz.push_back(la.z() + tbar * dz);
    ps.strip.push_back(strip);
  }
};

/// Rotate the mean-plane normal n about the strip's span axis by the local incidence
/// (nose up positive): the effective normal of the cambered, twisted surface.
Vec tilt(const Vec& n, const Vec& axis, double theta) {
  return n * std::cos(theta) + axis.cross(n) * std::sin(theta);
}

struct SectionControl {
  double gain, xhinge, sgn_dup;
  Vec hinge;
};

void build_surface(const config::AvlGeometry& g, const config::AvlSurface& s, int avl_index, bool duplicate,
                   const std::vector<std::vector<double>>& nodes, const PanelingOptions& opt, PanelSet& ps) {
  const std::vector<double> cnodes =
      s.chord_nodes.empty() ? spacing_nodes(std::max(1, static_cast<int>(std::lround(s.nchord * opt.refine))), s.cspace)
                            : refined_nodes(s.chord_nodes, opt.refine);
  const int nchord = static_cast<int>(cnodes.size()) - 1;
  const double ydup = s.ydup;
  auto place = [&](Vec p) {
    if (duplicate) p.y() = 2.0 * ydup - p.y();
    return p;
  };
  Surface surf;
  surf.name = duplicate ? s.name + " (YDUP)" : s.name;
  surf.noload = s.noload;
  surf.nowake = s.nowake;
  surf.noalbe = s.noalbe;
  surf.is_duplicate = duplicate;
  surf.avl_index = avl_index;
  surf.first_strip = static_cast<int>(ps.strips.size());
  Builder b{ps, opt.cp_chord_fraction};
  const int surface_index = static_cast<int>(ps.surfaces.size());

  // Section incidence with the DESIGN variables' increments (AVL: GAING x DELDES degrees).
  auto incidence = [&](const config::AvlSection& sec) {
    double deg = sec.ainc_deg;
    for (const auto& d : sec.designs) {
      const auto it = opt.design_deg.find(d.name);
      if (it != opt.design_deg.end()) deg += d.weight * it->second;
    }
    return deg * kRadPerDeg;
  };

  for (std::size_t k = 0; k + 1 < s.sections.size(); ++k) {
    const auto& A = s.sections[k];
    const auto& B = s.sections[k + 1];
    const Vec leA = vec(A.xle), leB = vec(B.xle);
    // Chord-line vectors c (cos a, sin a) of the two sections: AVL lofts the leading and
    // trailing edges linearly between sections, so the chord line of a strip is the linear
    // interpolation of these (amake.f, MAKESURF: "incidence angle is set by ATAN of chord
    // projections, not by linear interpolation of AINC").
    const double aA = incidence(A), aB = incidence(B);
    const double chcosA = A.chord * std::cos(aA), chsinA = A.chord * std::sin(aA);
    const double chcosB = B.chord * std::cos(aB), chsinB = B.chord * std::sin(aB);
    if (std::hypot(leB.y() - leA.y(), leB.z() - leA.z()) <= 1e-12 * std::max(1.0, A.chord))
      throw InputError(g.file, B.line, "SECTION Yle/Zle",
                       "a section apart from the previous one in the y-z plane",
                       fmt::format("both at y = {}, z = {}", leA.y(), leA.z()));
    if (!(A.chord >= 0.0 && B.chord >= 0.0) || (A.chord == 0.0 && B.chord == 0.0))
      throw InputError(g.file, B.line, "SECTION Chord",
                       "chords >= 0, not both 0 on neighbouring sections",
                       fmt::format("{} and {}", A.chord, B.chord));
    // Controls spanning this interval: declared on both bounding sections (AVL rule).
    std::vector<std::pair<std::size_t, SectionControl>> ctl;  // control index, data at A, B
    std::vector<SectionControl> ctlB;
    for (const auto& ca : A.controls) {
      auto it = std::find_if(B.controls.begin(), B.controls.end(),
                             [&](const auto& cb) { return cb.name == ca.name; });
      if (it == B.controls.end()) continue;
      auto pos = std::find(ps.control_names.begin(), ps.control_names.end(), ca.name);
      if (pos == ps.control_names.end()) {
        ps.control_names.push_back(ca.name);
        ps.controls.emplace_back();
        pos = ps.control_names.end() - 1;
      }
      const std::size_t ci = static_cast<std::size_t>(pos - ps.control_names.begin());
      Vec h = vec(ca.hinge_vector);
      if (h.norm() == 0.0) {
        // Default hinge: the hinge line from this section to the next (AVL).
        const Vec ha = leA + Vec(std::abs(ca.xhinge) * A.chord, 0, 0);
        const Vec hb = leB + Vec(std::abs(it->xhinge) * B.chord, 0, 0);
        h = hb - ha;
      }
      h.normalize();
      ctl.push_back({ci, SectionControl{ca.gain, ca.xhinge, ca.sgn_dup, h}});
      ctlB.push_back(SectionControl{it->gain, it->xhinge, it->sgn_dup, h});
    }

    const auto& t = nodes[k];
    for (std::size_t j = 0; j + 1 < t.size(); ++j) {
      const double t0 = t[j], t1 = t[j + 1], tm = 0.5 * (t0 + t1);
      const Vec la0 = leA + t0 * (leB - leA), la1 = leA + t1 * (leB - leA);
      const double c0 = A.chord + t0 * (B.chord - A.chord);
      const double c1 = A.chord + t1 * (B.chord - A.chord);
      // Side edge a is the one nearer the first section; on a duplicate the edges swap so
      // that the normal of the mirror image is the mirror image of the normal.
      Vec ea = place(la0), eb = place(la1);
      double cea = c0, ceb = c1;
      if (duplicate) { std::swap(ea, eb); std::swap(cea, ceb); }
      // AVL's strip quantities at the control-point station (amake.f, MAKESURF, FC = tm):
      // the strip chord is the interpolated chord (CHORDC), not the length of the lofted
      // chord line; the incidence is the lofted chord line's (AINC); camber slope and CLAF
      // are chord-weighted, (1 - t) (cA/c) x_A + t (cB/c) x_B, i.e. the camber heights are
      // lofted with the chord line (SLOPEC, CLAFC); the CDCL polar is interpolated plainly
      // (CLCD).
      const double cm = A.chord + tm * (B.chord - A.chord);
      const double ainc = std::atan2(chsinA + tm * (chsinB - chsinA), chcosA + tm * (chcosB - chcosA));
      const double wA = (1.0 - tm) * A.chord / cm, wB = tm * B.chord / cm;
      Strip st;
      st.surface = surface_index;
      st.first_panel = static_cast<int>(ps.size());
      st.panel_count = nchord;
      st.mid_le = 0.5 * (ea + eb);
      st.chord = 0.5 * (cea + ceb);
      st.width = std::hypot(eb.y() - ea.y(), eb.z() - ea.z());
      st.span_axis = Vec(0, eb.y() - ea.y(), eb.z() - ea.z()) / st.width;
      st.incidence = ainc;
      // Equal factors stay exact (wA + wB = 1 only to rounding): CLAF 1 leaves the AIC as is.
      st.claf = A.claf == B.claf ? A.claf : wA * A.claf + wB * B.claf;
      st.polar = config::ProfilePolar::blend(A.cdcl, B.cdcl, tm);
      const int strip_index = static_cast<int>(ps.strips.size());
      const Vec n(0, -st.span_axis.z(), st.span_axis.y());
      // Each panel's leading edge is computed as the previous panel's x + chord, so that
      // chordwise neighbours share their edge bit for bit and the supersonic kernel can
      // reuse its edge integrals.
      Vec pa = ea, pb = eb;
      // A control's hinge is a panel edge: the chordwise node nearest each hinge line moves
      // onto it, so that the deflected chord is the control's chord exactly and does not
      // jump with Nchord and Cspace (AVL instead deflects the panels whose control point lies
      // aft of the hinge, which makes the flap chord, and so C_m_delta, depend on where the
      // control points fall: +-6% on the T-tail reference deck between refinements).
      std::vector<double> sn = cnodes;
      for (std::size_t q = 0; q < ctl.size(); ++q) {
        const double xh = ctl[q].second.xhinge + tm * (ctlB[q].xhinge - ctl[q].second.xhinge);
        const double edge = std::abs(xh);
        if (!(edge > 0.0 && edge < 1.0) || nchord < 2) continue;
        int k = 1;
        for (int m = 2; m < nchord; ++m)
          if (std::abs(sn[m] - edge) < std::abs(sn[k] - edge)) k = m;
        if (edge > sn[k - 1] && edge < sn[k + 1]) sn[k] = edge;
      }
      for (int i = 0; i < nchord; ++i) {
        const double s0 = sn[i], s1 = sn[i + 1];
        const double xc = s0 + opt.cp_chord_fraction * (s1 - s0);  // CP chord fraction
        const double slope = wA * A.camber.slope(xc) + wB * B.camber.slope(xc);
        const double theta = ainc - std::atan(slope);
        const Vec neff = tilt(n, st.span_axis, theta);
        const int p = static_cast<int>(ps.size());
        const double cpa = (s1 - s0) * cea, cpb = (s1 - s0) * ceb;
        b.add_panel(pa, cpa, pb, cpb, neff, strip_index);
        pa.x() += cpa;
        pb.x() += cpb;
        for (std::size_t q = 0; q < ctl.size(); ++q) {
          const auto& [ci, ca] = ctl[q];
          const auto& cb = ctlB[q];
          const double xh = ca.xhinge + tm * (cb.xhinge - ca.xhinge);
          const bool on = xh >= 0 ? xc > xh : xc < -xh;  // negative xhinge: surface ahead
          if (!on) continue;
          double gain = (ca.gain + tm * (cb.gain - ca.gain));
          Vec h = ca.hinge;
          if (duplicate) {
            // Mirror image of a rotation about h is a rotation about -R h (R: y -> -y);
            // SgnDup then chooses symmetric (+1) or antisymmetric (-1) deflection.
            h = Vec(-h.x(), h.y(), -h.z());
            gain *= ca.sgn_dup;
          }
          ps.controls[ci].push_back(ControlLink{p, gain, h});
        }
      }
      ps.strips.push_back(st);
    }
  }
  surf.strip_count = static_cast<int>(ps.strips.size()) - surf.first_strip;
  ps.surfaces.push_back(surf);
}

/// Pair each panel with its mirror image in y = 0 by matching corner coordinates.
void find_mirrors(PanelSet& ps) {
  const std::size_t n = ps.size();
  ps.mirror.assign(n, -1);
  double scale = 1e-30;
  for (std::size_t i = 0; i < n; ++i)
    scale = std::max({scale, std::abs(ps.xa[i]) + ps.ca[i], std::abs(ps.ya[i]), std::abs(ps.za[i])});
  const double tol = 1e-9 * scale;
  auto key = [&](double x, double y, double z) {
    return std::array<long long, 3>{std::llround(x / tol / 16), std::llround(y / tol / 16),
                                    std::llround(z / tol / 16)};
  };
  std::map<std::array<long long, 3>, std::vector<int>> by_corner;
  for (std::size_t i = 0; i < n; ++i) by_corner[key(ps.xa[i], ps.ya[i], ps.za[i])].push_back(int(i));
  for (std::size_t i = 0; i < n; ++i) {
    // The mirror of panel i has edge a at the reflection of i's edge b.
    auto it = by_corner.find(key(ps.xb[i], -ps.yb[i], ps.zb[i]));
    if (it == by_corner.end()) continue;
    for (int j : it->second) {
      // The halves must also have the same AIC rows (NOWAKE, CLAF) to be solved as a pair
      // (CLAF to rounding: a half written from tip to root interpolates it the other way).
      const Strip& si = ps.strips[ps.strip[i]];
      const Strip& sj = ps.strips[ps.strip[j]];
      const bool match = std::abs(ps.xb[j] - ps.xa[i]) < tol && std::abs(ps.yb[j] + ps.ya[i]) < tol &&
                         std::abs(ps.zb[j] - ps.za[i]) < tol && std::abs(ps.ca[j] - ps.cb[i]) < tol &&
                         std::abs(ps.cb[j] - ps.ca[i]) < tol && std::abs(si.claf - sj.claf) < 1e-12 &&
                         ps.surfaces[si.surface].nowake == ps.surfaces[sj.surface].nowake;
      if (match) { ps.mirror[i] = j; break; }
    }
  }
  // Panels in the plane y = 0 (a centreline fin) are their own mirror; a panel straddling
  // the plane is not, and such a configuration is solved whole.
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(ps.ya[i]) < tol && std::abs(ps.yb[i]) < tol) ps.mirror[i] = static_cast<int>(i);
    else if (ps.mirror[i] == static_cast<int>(i)) ps.mirror[i] = -1;
}

}  // namespace

kernels::Panels PanelSet::kernel_panels() const {
  return kernels::Panels{size(), xa.data(), ya.data(), za.data(), ca.data(),
                         xb.data(), yb.data(), zb.data(), cb.data()};
}

kernels::Points PanelSet::control_points() const {
  return kernels::Points{size(), cpx.data(), cpy.data(), cpz.data()};
}

bool PanelSet::symmetric() const {
  return !mirror.empty() && std::all_of(mirror.begin(), mirror.end(), [](int m) { return m >= 0; });
}

double estimated_panel_count(const config::AvlGeometry& g, double refine) {
  double n = 0;
  for (const auto& s : g.surfaces) {
    if (s.sections.size() < 2) continue;
    const double intervals = static_cast<double>(s.sections.size() - 1);
    double strips = 0;
    const bool per_section = std::all_of(s.sections.begin(), s.sections.end() - 1,
                                         [](const auto& sec) { return sec.nspan > 0; });
    if (s.nspan > 0 && !per_section) {
      strips = std::max(intervals, std::round(s.nspan * refine));
    } else {
      for (std::size_t k = 0; k + 1 < s.sections.size(); ++k)
        strips += std::max(1.0, std::round(s.sections[k].nspan * refine));
    }
    const double chord = std::max(1.0, std::round(s.nchord * refine));
    n += strips * chord * ((s.yduplicate || g.iysym == 1) ? 2.0 : 1.0);
  }
  return n;
}

PanelSet build_panels(const config::AvlGeometry& g, const PanelingOptions& opt) {
  if (!(opt.cp_chord_fraction > 0.0 && opt.cp_chord_fraction < 1.0))
    throw InputError(g.file, 0, "control point chord fraction", "a value in (0, 1)",
                     fmt::format("{}", opt.cp_chord_fraction));
  if (g.izsym != 0)
    throw InputError(g.file, 0, "iZsym", "0 (ground-effect images are not supported yet)",
                     fmt::format("{}", g.izsym));
  for (const auto& [name, value] : opt.design_deg) {
    bool declared = false;
    for (const auto& s : g.surfaces)
      for (const auto& sec : s.sections)
        for (const auto& d : sec.designs) declared = declared || d.name == name;
    if (!declared)
      throw InputError(g.file, 0, "design variable '" + name + "'",
                       "the name of a DESIGN declared in the geometry", fmt::format("{} deg for an undeclared name", value));
  }
  // Before any strip or panel is made (issue 11: refine 1000 was std::bad_alloc a minute later).
  const double count = estimated_panel_count(g, opt.refine);
  core::require_memory(fmt::format("the paneling of {} ({:.3g} panels at refine {})", g.file, count, opt.refine),
                       core::bytes_of(count * kPanelBytes),
                       "lower paneling.refine (or --refine) or the Nchord and Nspan of the largest surfaces "
                       "(the dense AIC of N panels needs 8 N^2 bytes over all ranks besides)");
  check_mirror_planes(g);
  PanelSet ps;
  ps.cp_chord_fraction = opt.cp_chord_fraction;
  // Strip edges of every surface first (Nspan, Sspace, sections), then matched to the other
  // surfaces' trailing lines, then the panels.
  std::vector<SpanEdges> edges(g.surfaces.size());
  for (std::size_t b = 0; b < g.surfaces.size(); ++b) {
    const auto& s = g.surfaces[b];
    if (s.sections.size() < 2)
      throw InputError(g.file, s.line, "SURFACE " + s.name, "at least 2 SECTIONs",
                       fmt::format("{}", s.sections.size()));
    if (s.yduplicate && g.iysym == 1)
      throw InputError(g.file, s.line, "SURFACE " + s.name + " YDUPLICATE", "no YDUPLICATE when iYsym = 1",
                       "both (the surface would be mirrored twice)");
    edges[b].t = span_nodes(s, opt.refine, g.file);
    for (const auto& t : edges[b].t) {
      std::vector<char> fixed(t.size(), 0);
      fixed.front() = fixed.back() = 1;  // section edges stay (per-section snapping as before)
      edges[b].fixed.push_back(fixed);
      edges[b].origin.emplace_back(t.size(), -1);
    }
  }
  ps.paneling_warnings = junction_warnings(g);
  if (opt.strip_matching) ps.paneling_notes = match_strips(g, edges);
  for (std::size_t b = 0; b < g.surfaces.size(); ++b) {
    const auto& s = g.surfaces[b];
    build_surface(g, s, static_cast<int>(b), false, edges[b].t, opt, ps);
    // AVL's iYsym = 1 models the other half by images: here it is built explicitly.
    if (s.yduplicate || g.iysym == 1) {
      config::AvlSurface m = s;
      if (g.iysym == 1) m.ydup = 0.0;
      build_surface(g, m, static_cast<int>(b), true, edges[b].t, opt, ps);
    }
  }
  if (ps.size() == 0) throw InputError(g.file, 0, "SURFACE", "at least one surface", "none");
  check_panels(g, ps);
  find_mirrors(ps);
  const auto lines = trailing_line_warnings(g, ps, opt.strip_matching);
  ps.paneling_warnings.insert(ps.paneling_warnings.end(), lines.begin(), lines.end());
  return ps;
}

}  // namespace flexstab::geometry
