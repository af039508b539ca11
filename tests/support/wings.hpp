// Planforms for tests, built directly as AVL geometry (no files): rectangular, delta and
// elliptic wings with the paneling the test asks for.
#pragma once
#include <cmath>
#include <numbers>
#include <string>

#include "flexstab/config/avl_model.hpp"

namespace flexstab::support {

inline config::AvlSection section(double x, double y, double z, double chord, int nspan = 0,
                                  double sspace = 0.0, double ainc = 0.0) {
  config::AvlSection s;
  s.xle = {x, y, z};
  s.chord = chord;
  s.nspan = nspan;
  s.sspace = sspace;
  s.ainc_deg = ainc;
  s.camber = config::flat_camber();
  return s;
}

inline config::AvlGeometry header(double sref, double cref, double bref, double xref = 0.0) {
  config::AvlGeometry g;
  g.file = "test-geometry";
  g.title = "test";
  g.sref = sref;
  g.cref = cref;
  g.bref = bref;
  g.xyzref = {xref, 0.0, 0.0};
  return g;
}

/// Rectangular wing, chord 1, span A, duplicated about y = 0.
inline config::AvlGeometry rectangular_wing(double aspect, int nchord, int nspan_half,
                                            double cspace = 0.0, double sspace = 0.0) {
  auto g = header(aspect, 1.0, aspect);
  config::AvlSurface s;
  s.name = "wing";
  s.nchord = nchord;
  s.cspace = cspace;
  s.yduplicate = true;
  s.sections = {section(0, 0, 0, 1.0, nspan_half, sspace), section(0, 0.5 * aspect, 0, 1.0)};
  g.surfaces.push_back(s);
  return g;
}

/// Delta wing of aspect ratio A, root chord 1, apex at the origin, trailing edge at x = 1.
/// Reference: S = A/4 (span A/2), Cref = 2/3 (mean aerodynamic chord), Bref = A/2.
inline config::AvlGeometry delta_wing(double aspect, int nchord, int nspan_half,
                                      double cspace = 0.0, double sspace = 0.0) {
  const double span = aspect / 2.0;  // S = b c_r / 2 = b/2, A = b^2/S = 2b
  auto g = header(span / 2.0, 2.0 / 3.0, span);
  config::AvlSurface s;
  s.name = "delta";
  s.nchord = nchord;
  s.cspace = cspace;
  s.yduplicate = true;
  // A pointed tip: chord 0 at the tip section (AVL accepts it; the tip strip's panels are
  // triangles).
  s.sections = {section(0, 0, 0, 1.0, nspan_half, sspace), section(1.0, 0.5 * span, 0, 0.0)};
  g.surfaces.push_back(s);
  return g;
}

/// Elliptic wing with straight quarter-chord line, root chord c0 = 4 b / (pi A), span b = 1
/// scaled by A; one section at every strip edge (cosine spacing) so that the chords are
/// exact at the strip edges.
inline config::AvlGeometry elliptic_wing(double aspect, int nchord, int nspan_half) {
  const double b = aspect, c0 = 4.0 * b / (std::numbers::pi * aspect);
  const double S = std::numbers::pi * b * c0 / 4.0;
  auto g = header(S, S / b, b);
  config::AvlSurface s;
  s.name = "elliptic";
  s.nchord = nchord;
  s.cspace = 1.0;
  s.yduplicate = true;
  for (int k = 0; k <= nspan_half; ++k) {
    const double th = 0.5 * std::numbers::pi * k / nspan_half;
    const double y = 0.5 * b * std::sin(th);
    const double c = std::max(c0 * std::cos(th), 1e-9 * c0);
    s.sections.push_back(section(-0.25 * c, y, 0, c, 1, 0.0));
  }
  g.surfaces.push_back(s);
  return g;
}

}  // namespace flexstab::support
