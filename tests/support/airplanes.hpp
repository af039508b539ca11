// Multi-surface airplanes for the strip-matching tests, built directly as AVL geometry:
// a canard-wing and a wing + T-tail + fin, each with its controls, paneled three ways
// (strips lined up by hand, cosine spacing everywhere, strip counts that do not line up).
#pragma once
#include <cmath>
#include <numbers>

#include "tests/support/wings.hpp"

namespace flexstab::support {

/// Spanwise paneling of a test airplane.
enum class Spanwise {
  aligned,     ///< uniform strips whose edges continue the other surfaces' strip edges
  cosine,      ///< cosine spacing on every surface (Sspace 1)
  mismatched,  ///< uniform strips whose counts do not line up
};

inline config::AvlControl control(const char* name, double xhinge, double sgn_dup, config::Vec3 hinge = {0, 0, 0}) {
  return config::AvlControl{name, 1.0, xhinge, hinge, sgn_dup, 0};
}

/// Canard-wing: canard chord 0.6, span 3, leading edge at x = -3, z = 0, full-span elevator
/// (Xhinge 0.7, SgnDup +1); wing chord 1, span 10, leading edge at x = 0, z = 0, aileron on
/// the outer 40% of each half (Xhinge 0.75, SgnDup -1). Both duplicated about y = 0.
/// Reference: the wing (S 10, c 1, b 10), moments about x = 0.
/// Chordwise: 10 canard and 4 wing panels (x `level`), so that both hinges lie on panel
/// edges at every level. Spanwise, strips per half (x `level`):
///  - aligned: canard 5 (width 0.3), wing 10 from y = 0 to 3 (width 0.3: every canard strip
///    edge continues into a wing strip edge) and 7 from 3 to 5;
///  - cosine: canard 5, wing 17 over its half (surface-wide Nspan), both Sspace 1;
///  - mismatched: canard 5 against `wing_nspan` wing strips over the half (surface-wide
///    Nspan, one node snapped onto the aileron's section at y = 3).
inline config::AvlGeometry canard_wing(Spanwise paneling, int level = 1, int wing_nspan = 18, int span_level = 0) {
  if (span_level == 0) span_level = level;
  auto g = header(10.0, 1.0, 10.0, 0.0);
  g.title = "canard-wing";
  const auto elevator = control("elevator", 0.7, 1.0);
  const auto aileron = control("aileron", 0.75, -1.0);
  const double ss = paneling == Spanwise::cosine ? 1.0 : 0.0;
  config::AvlSurface c;
  c.name = "canard";
  c.nchord = 10 * level;
  c.yduplicate = true;
  c.nspan = 5 * span_level;
  c.sspace = ss;
  c.sections = {section(-3.0, 0.0, 0.0, 0.6), section(-3.0, 1.5, 0.0, 0.6)};
  for (auto& s : c.sections) s.controls = {elevator};
  config::AvlSurface w;
  w.name = "wing";
  w.nchord = 4 * level;
  w.yduplicate = true;
  w.sections = {section(0.0, 0.0, 0.0, 1.0), section(0.0, 3.0, 0.0, 1.0), section(0.0, 5.0, 0.0, 1.0)};
  w.sections[1].controls = {aileron};
  w.sections[2].controls = {aileron};
  // Per-section Nspan on the wing (10 + 7 aligned, 17 cosine, `wing_nspan` - 7 + 7 mismatched).
  w.sections[0].nspan = (paneling == Spanwise::mismatched ? wing_nspan - 7 : 10) * span_level;
  w.sections[1].nspan = 7 * span_level;
  w.sections[0].sspace = w.sections[1].sspace = ss;
  g.surfaces = {c, w};
  return g;
}

/// Wing + T-tail + fin: wing chord 1, span 10, 5 deg dihedral, leading edge x = 0, aileron
/// on the outer 40% (Xhinge 0.75, SgnDup -1); fin in y = 0, chord 1, leading edge x = 4.5,
/// from z = -0.4 to z = 1.6 (it spans the wing plane, so the wing's root trailing line runs
/// through it), rudder Xhinge 0.75; horizontal tail at the fin tip, z = 1.6, leading edge
/// x = 4.9 (over the fin's aft part), chord 0.8, span 3, elevator Xhinge 0.75, SgnDup +1.
/// Reference: the wing, moments about x = 0.25. Chordwise 4 panels per surface (x `level`).
/// Spanwise per half (x `level`):
///  - aligned: wing 10 + 7 (width 0.3 / 0.286), fin 10 (width 0.2, a strip edge at z = 0 on
///    the wing's root line), tail 5;
///  - cosine: wing 17, fin 10, tail 5, all Sspace 1;
///  - mismatched: wing `wing_nspan`, fin 7 (width 0.286: a control point 0.029 from the wing's
///    root line), tail 4.
inline config::AvlGeometry wing_ttail_fin(Spanwise paneling, int level = 1, int wing_nspan = 18, int fin_nspan = 7, int span_level = 0) {
  if (span_level == 0) span_level = level;
  auto g = header(10.0, 1.0, 10.0, 0.25);
  g.title = "wing-T-tail-fin";
  const double dihedral = std::tan(5.0 * std::numbers::pi / 180.0);
  const double ss = paneling == Spanwise::cosine ? 1.0 : 0.0;
  config::AvlSurface w;
  w.name = "wing";
  w.nchord = 4 * level;
  w.yduplicate = true;
  w.sections = {section(0.0, 0.0, 0.0, 1.0), section(0.0, 3.0, 3.0 * dihedral, 1.0),
                section(0.0, 5.0, 5.0 * dihedral, 1.0)};
  const auto aileron = control("aileron", 0.75, -1.0);
  w.sections[1].controls = {aileron};
  w.sections[2].controls = {aileron};
  config::AvlSurface f;
  f.name = "fin";
  f.nchord = 4 * level;
  f.sections = {section(4.5, 0.0, -0.4, 1.0), section(4.5, 0.0, 1.6, 1.0)};
  for (auto& s : f.sections) s.controls = {control("rudder", 0.75, 1.0)};
  config::AvlSurface t;
  t.name = "tail";
  t.nchord = 4 * level;
  t.yduplicate = true;
  t.sections = {section(4.9, 0.0, 1.6, 0.8), section(4.9, 1.5, 1.6, 0.8)};
  for (auto& s : t.sections) s.controls = {control("elevator", 0.75, 1.0)};
  const bool mis = paneling == Spanwise::mismatched;
  w.sections[0].nspan = (mis ? wing_nspan - 7 : 10) * span_level;
  w.sections[1].nspan = 7 * span_level;
  w.sections[0].sspace = w.sections[1].sspace = ss;
  f.nspan = (mis ? fin_nspan : 10) * span_level;
  t.nspan = (mis ? 4 : 5) * span_level;
  f.sspace = t.sspace = ss;
  g.surfaces = {w, f, t};
  return g;
}

}  // namespace flexstab::support
