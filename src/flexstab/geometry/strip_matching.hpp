// GD: strip edges of one surface on the trailing lines of the others (automatic strip
// matching), COMPONENT junctions, and the warning for trailing lines that still pass next
// to a control point. Theory and the choice of every fraction: docs/theory.md, "Trailing
// lines near other surfaces".
//
// A constant-pressure panel sheds a vortex line along each streamwise side edge, from its
// leading-edge corner to x = +infinity. A control point of another surface next to such a
// line sees a normalwash ~ Gamma / (2 pi d): nearly singular, and the answer then depends
// on how the strips of the two surfaces happen to line up (AVL's primer, "vortex-spacing
// rules" 1: such surfaces "MUST have the same spanwise vortex spacing"; AVL softens it with
// a finite vortex core between components, flexstab keeps the exact kernel and lines the
// strips up instead).
#pragma once
#include <string>
#include <vector>

namespace flexstab::config {
struct AvlGeometry;
}

namespace flexstab::geometry {

struct PanelSet;

/// Strip edges of one AVL SURFACE before its panels are built: for each section interval
/// k, the edge fractions t[k] along the interval (first 0, last 1; the ends are shared with
/// the neighbouring intervals) and, per edge, whether it may still move (section ends and
/// edges that a trailing line was matched to are fixed). A YDUPLICATE image (or iYsym = 1
/// image) is built from the same edges, mirrored.
struct SpanEdges {
  std::vector<std::vector<double>> t;
  std::vector<std::vector<char>> fixed;
  /// Per edge, the AVL surface whose trailing line it was put on (-1: none). Such an edge
  /// is not a line that surface is matched to in turn: it stands beside that surface's own
  /// line, and matching it back would cascade towards the point where two span lines cross.
  std::vector<std::vector<int>> origin;
};

/// Fractions of the local strip width w (docs/theory.md, "Trailing lines near other surfaces").
struct StripMatchingRules {
  double near = 0.5;   ///< a line within near x w of the span line (perpendicular) is matched
  double snap = 0.25;  ///< a free edge within snap x w of the line moves onto it, else the strip is split
  double on_edge = 1e-6;  ///< a line within on_edge x w of an edge is on it
  double warn = 0.1;   ///< a line within warn x w of a control point of another surface is warned about
};

/// Match every surface's strip edges to the trailing lines of the other surfaces (their
/// strip side edges and those of their images) that pass within `near` of its span line,
/// wherever they start (the Trefftz plane sees every line; NOWAKE lines only beside the
/// chord). Surfaces are taken from the most upstream leading edge aft; the first sweep
/// matches each to those ahead of it, later sweeps to all, until a sweep changes nothing.
/// Mirror symmetry is exact: a surface with an image is matched to the lines and their
/// mirror images about its plane. Returns one note per surface that changed, e.g.
/// "wing: 3 strip edges snapped and 2 strips split at canard trailing lines".
std::vector<std::string> match_strips(const config::AvlGeometry& g, std::vector<SpanEdges>& edges,
                                      const StripMatchingRules& rules = {});

/// COMPONENT junctions: the end sections of two surfaces of one component (Lcomp != 0) that
/// meet at one station of the y-z plane must coincide (leading edge and chord) when one goes
/// on where the other ends, or abut (leading edge behind at trailing edge ahead) when both
/// go the same way (a wing and its flap). One warning per open junction, "file:line: ...",
/// naming both surfaces, their SECTION lines and the station.
std::vector<std::string> junction_warnings(const config::AvlGeometry& g);

/// Trailing lines of one surface passing within `warn` x the strip width of a control point
/// of another surface, or through one of its strips in the strip's plane (to `on_edge`) and
/// not on an edge: one warning per pair of surfaces (and their mirror images), naming both,
/// the line's station (y, z) and the control point's. `matching_on` only chooses the advice.
std::vector<std::string> trailing_line_warnings(const config::AvlGeometry& g, const PanelSet& ps,
                                                bool matching_on, const StripMatchingRules& rules = {});

}  // namespace flexstab::geometry
