#include "flexstab/config/nastran_geometry.hpp"

#include <cmath>
#include <map>
#include <set>

#include "flexstab/core/error.hpp"

namespace flexstab::config {

std::string caero1_surface_name(int eid) { return "CAERO1 " + std::to_string(eid); }

AvlGeometry nastran_geometry(const structure::BulkAero& aero, const std::string& source, double f) {
  if (!aero.aeros) throw InputError(source, 0, "AEROS", "an AEROS entry (the reference chord, span and area)", "none");
  const structure::BulkAeros& r = *aero.aeros;
  AvlGeometry g;
  g.file = source;
  g.title = "NASTRAN aerodynamic model " + source;
  const bool half = r.symxz == 1;
  g.sref = r.refs * f * f * (half ? 2.0 : 1.0);
  g.cref = r.refc * f;
  g.bref = r.refb * f;
  // The moment reference: RCSID's origin (QRG AEROS; the f06's coefficients are about it).
  g.xyzref = {r.reference_origin.x() * f, r.reference_origin.y() * f, r.reference_origin.z() * f};
  // Controls (AESURF): on each CAERO1 a control is the aft boxes, from one chordwise
  // division to the trailing edge, of a run of neighbouring strips; it becomes an AVL-style
  // CONTROL on the sections that bound the run (the panel is split there), hinge at that
  // chord fraction, rotating about CID1's y axis (QRG AESURF: positive by the right-hand rule
  // about it, as AVL's hinge vector), the image deflecting symmetrically (SgnDup +1: AEROS
  // SYMXZ = 1 is the symmetric solution).
  struct Span {
    std::string label;
    double s0, s1, xhinge;
    structure::Vec3 axis;
  };
  std::map<int, std::vector<Span>> spans;
  for (const auto& a : aero.aesurf) {
    std::map<int, std::map<int, std::set<int>>> boxes;  // CAERO1 -> strip -> chordwise boxes
    const std::string who = "AELIST " + std::to_string(a.alid1) + " (AESURF " + a.label + ")";
    const int list_line = aero.aelist_line.at(a.alid1);
    for (const int b : aero.aelist.at(a.alid1)) {
      bool found = false;
      for (const auto& [eid, c] : aero.caero1) {
        const int nc = static_cast<int>(aero.chord_divisions(c, source).size()) - 1;
        const int ns = static_cast<int>(aero.span_divisions(c, source).size()) - 1;
        if (b < eid || b >= eid + nc * ns) continue;
        boxes[eid][(b - eid) / nc].insert((b - eid) % nc);
        found = true;
      }
      if (!found) throw InputError(source, list_line, who + " box", "a box of a CAERO1", std::to_string(b));
    }
    for (const auto& [eid, strips] : boxes) {
      const auto& c = aero.caero1.at(eid);
      const std::vector<double> span = aero.span_divisions(c, source), chord = aero.chord_divisions(c, source);
      const int nc = static_cast<int>(chord.size()) - 1;
      const int i0 = strips.begin()->first, i1 = strips.rbegin()->first;
      const int j0 = *strips.begin()->second.begin();
      bool ok = i1 - i0 + 1 == static_cast<int>(strips.size());
      for (const auto& [i, js] : strips) {
        ok = ok && *js.begin() == j0 && static_cast<int>(js.size()) == nc - j0;
        (void)i;
      }
      if (!ok)
        throw InputError(source, list_line, who + " boxes of CAERO1 " + std::to_string(eid),
                         "the aft boxes of neighbouring strips, from one chordwise division to the trailing edge "
                         "(a trailing-edge or all-moving control)",
                         "another pattern");
      spans[eid].push_back({a.label, span[static_cast<std::size_t>(i0)], span[static_cast<std::size_t>(i1) + 1],
                            chord[static_cast<std::size_t>(j0)], a.hinge_axis});
    }
  }
  for (const auto& [eid, c] : aero.caero1) {
    AvlSurface s;
    s.name = caero1_surface_name(eid);
    s.line = c.line;
    const std::vector<double> span = aero.span_divisions(c, source), chord = aero.chord_divisions(c, source);
    s.nchord = static_cast<int>(chord.size()) - 1;
    if (c.nchord == 0) s.chord_nodes = chord;  // an LCHORD list; NCHORD equal boxes are cspace 0
    // A panel in the plane of symmetry (a fin) is its own image: the whole of it, no mirror.
    s.yduplicate = half && !c.in_plane();
    s.ydup = 0.0;
    // IGID (the interference group) is not AVL's COMPONENT (surfaces joined into one body,
    // checked at their junctions): every flexstab panel interferes with every other, so
    // each CAERO1 is a component of its own (0).
    s.component = 0;
    // Sections at the panel's ends and at every control's span ends (division nodes).
    std::set<double> cuts = {0.0, 1.0};
    for (const auto& sp : spans[eid]) cuts.insert(sp.s0), cuts.insert(sp.s1);
    const std::vector<double> at(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k < at.size(); ++k) {
      const double t = at[k];
      AvlSection sec;
      const structure::Vec3 le = c.p1 + t * (c.p4 - c.p1);
      sec.xle = {le.x() * f, le.y() * f, le.z() * f};
      sec.chord = (c.x12 + t * (c.x43 - c.x12)) * f;
      sec.line = c.line;
      if (k + 1 < at.size()) {
        // The deck's divisions inside this piece, as fractions of it.
        for (double d : span)
          if (d >= t - 1e-12 && d <= at[k + 1] + 1e-12) sec.span_nodes.push_back((d - t) / (at[k + 1] - t));
        sec.span_nodes.front() = 0.0, sec.span_nodes.back() = 1.0;
        sec.nspan = static_cast<int>(sec.span_nodes.size()) - 1;
        if (at.size() == 2 && c.nspan > 0) sec.span_nodes.clear();  // NSPAN equal boxes, no cut
      }
      for (const auto& sp : spans[eid])
        if (t >= sp.s0 - 1e-12 && t <= sp.s1 + 1e-12) {
          AvlControl ctl;
          ctl.name = sp.label;
          ctl.gain = 1.0;
          ctl.xhinge = sp.xhinge;
          ctl.hinge_vector = {sp.axis.x(), sp.axis.y(), sp.axis.z()};
          ctl.sgn_dup = 1.0;
          ctl.line = c.line;
          sec.controls.push_back(ctl);
        }
      s.sections.push_back(sec);
    }
    g.surfaces.push_back(s);
  }
  if (g.surfaces.empty()) throw InputError(source, r.line, "CAERO1", "at least one CAERO1 panel", "none");
  if (!aero.not_read.empty())
    g.warnings.push_back(source + ": aerodynamic cards not read (ignored): " + aero.not_read);
  return g;
}

}  // namespace flexstab::config
