#include "flexstab/config/nastran_geometry.hpp"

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
  g.xyzref = {0.0, 0.0, 0.0};  // RCSID 0: the rigid-body reference at the basic origin
  for (const auto& [eid, c] : aero.caero1) {
    AvlSurface s;
    s.name = caero1_surface_name(eid);
    s.line = c.line;
    const std::vector<double> span = aero.span_divisions(c, source), chord = aero.chord_divisions(c, source);
    s.nchord = static_cast<int>(chord.size()) - 1;
    if (c.nchord == 0) s.chord_nodes = chord;  // an LCHORD list; NCHORD equal boxes are cspace 0
    s.yduplicate = half;
    s.ydup = 0.0;
    s.component = c.igid;  // one interference group: one lifting body (strip junction checks)
    AvlSection root, tip;
    root.xle = {c.p1.x() * f, c.p1.y() * f, c.p1.z() * f};
    root.chord = c.x12 * f;
    root.nspan = static_cast<int>(span.size()) - 1;
    if (c.nspan == 0) root.span_nodes = span;
    root.line = tip.line = c.line;
    tip.xle = {c.p4.x() * f, c.p4.y() * f, c.p4.z() * f};
    tip.chord = c.x43 * f;
    s.sections = {root, tip};
    g.surfaces.push_back(s);
  }
  if (g.surfaces.empty()) throw InputError(source, r.line, "CAERO1", "at least one CAERO1 panel", "none");
  if (!aero.not_read.empty())
    g.warnings.push_back(source + ": aerodynamic cards not read (ignored): " + aero.not_read +
                         " (controls, trim and beam splines are given in the case)");
  return g;
}

}  // namespace flexstab::config
