// GD: the aircraft model as a set of Woodward constant-pressure panels.
//
// Every lifting surface is cut into spanwise strips whose side edges are streamwise, and
// each strip into chordwise trapezoids. The whole aircraft is built (duplicated halves
// included); panels mirrored in y = 0 know their partner, so the aerodynamics can solve
// the symmetric and antisymmetric parts separately on half the unknowns.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "flexstab/config/profile_drag.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::config {
struct AvlGeometry;
}

namespace flexstab::geometry {

/// One spanwise strip: a row of panels from leading to trailing edge.
struct Strip {
  int surface = 0;
  int first_panel = 0, panel_count = 0;
  Eigen::Vector3d mid_le;     ///< midspan leading-edge point
  double chord = 0;           ///< midspan chord
  double width = 0;           ///< length of the strip in the y-z plane
  Eigen::Vector3d span_axis;  ///< unit vector from side edge a to side edge b (x = 0)
  double incidence = 0;       ///< lofted chord-line incidence at midspan, radians (AVL AINC)
  /// CLAF at midspan, chord-weighted between the sections as AVL interpolates it (amake.f):
  /// the strip's 2-D lift slope is claf x 2 pi (subsonic) or claf x 4 / B (supersonic).
  double claf = 1.0;
  /// Profile-drag polar at midspan (AVL CLCD of the strip; empty: no profile drag): the
  /// law is config::profile_cd, the strip's drag force analysis/profile_drag_forces.hpp.
  config::ProfilePolar polar;
};

/// A panel lying on a control surface: its gain and hinge axis (unit, in geometry axes).
struct ControlLink {
  int panel = 0;
  double gain = 0;  ///< AVL gain x SgnDup for duplicated halves, per radian of deflection
  Eigen::Vector3d hinge;
};

struct Surface {
  std::string name;
  bool noload = false;
  /// AVL NOWAKE: sheds no wake; each strip's trailing-edge equation is replaced by zero net
  /// circulation of the strip (aero/aic_system.hpp).
  bool nowake = false;
  /// AVL NOALBE: flow tangency not affected by the free-stream direction and rotation (nor
  /// by control or elastic rotations in it); aero/boundary_conditions.hpp.
  bool noalbe = false;
  int first_strip = 0, strip_count = 0;
  bool is_duplicate = false;  ///< built by YDUPLICATE
  int avl_index = -1;         ///< the AVL SURFACE it was built from (config::AvlGeometry::surfaces)
};

/// Panels as structure of arrays (kernel geometry first), plus what the boundary
/// conditions and force integration need.
struct PanelSet {
  // Kernel geometry (see kernels::Panels for the meaning).
  std::vector<double> xa, ya, za, ca, xb, yb, zb, cb;
  // Control points, mean-plane normals, effective normals (tilted by incidence and camber).
  std::vector<double> cpx, cpy, cpz;
  std::vector<double> nx, ny, nz;
  std::vector<double> ex, ey, ez;
  // Area and centroid (the point where a constant-pressure panel's force acts).
  std::vector<double> area, gx, gy, gz;
  std::vector<int> strip;     ///< strip index of each panel
  std::vector<int> mirror;    ///< partner in y = 0 (itself on the plane), -1 if none

  std::vector<Strip> strips;
  std::vector<Surface> surfaces;
  std::vector<std::string> control_names;
  std::vector<std::vector<ControlLink>> controls;  ///< per control name

  double cp_chord_fraction = 0.85;

  /// What strip matching changed, one note per AVL surface that changed, e.g. "wing: 3
  /// strip edges snapped, 2 strips split at canard trailing lines" (the command line prints
  /// them as info lines). Empty when nothing was moved or matching is off.
  std::vector<std::string> paneling_notes;
  /// Paneling warnings, "file:line: ...": COMPONENT junctions that do not close, trailing
  /// lines still passing next to another surface's control points (geometry/strip_matching.hpp).
  std::vector<std::string> paneling_warnings;

  std::size_t size() const { return xa.size(); }
  kernels::Panels kernel_panels() const;
  kernels::Points control_points() const;
  /// True when every panel has a partner in y = 0 (the half model may be used).
  bool symmetric() const;
  Eigen::Vector3d normal(std::size_t i) const { return {nx[i], ny[i], nz[i]}; }
  Eigen::Vector3d effective_normal(std::size_t i) const { return {ex[i], ey[i], ez[i]}; }
  Eigen::Vector3d control_point(std::size_t i) const { return {cpx[i], cpy[i], cpz[i]}; }
  Eigen::Vector3d centroid(std::size_t i) const { return {gx[i], gy[i], gz[i]}; }
};

struct PanelingOptions {
  double cp_chord_fraction = 0.85;  ///< control point position in each panel's chord
  double refine = 1.0;              ///< multiply every Nchord and Nspan (convergence studies)
  /// Values of AVL DESIGN variables, degrees, by name: every section that declares the
  /// variable (DESIGN name weight) gets weight x value added to its incidence before the
  /// chord lines are lofted. Absent names are 0 (the geometry as written); a name that no
  /// section declares is an InputError.
  std::map<std::string, double> design_deg;
  /// Automatic strip matching (docs/theory.md, "Trailing lines near other surfaces"): a
  /// strip edge of each surface on every trailing line of the other surfaces that passes
  /// within half a strip width of its span line. On by default; off builds the strips exactly
  /// as Nspan/Sspace give them (as AVL does, which relies on its vortex core instead).
  bool strip_matching = true;
};

/// The number of panels build_panels makes at `refine`, counted from Nchord and Nspan before
/// anything is allocated (strip matching may add a few strips: a slight underestimate). A
/// double, so that an absurd refine is a large number, not an overflow.
double estimated_panel_count(const config::AvlGeometry& geometry, double refine);

/// Bytes the panel set holds per panel at its peak (22 double and 2 int arrays, twice while
/// they grow), for the memory check.
inline constexpr double kPanelBytes = 2.0 * (22 * 8 + 2 * 4);

/// Build the panel set of an AVL geometry. Refuses (AnalysisError, core/memory.hpp) before
/// allocating a paneling that cannot fit in this process's available memory. Throws InputError for geometry that cannot be
/// paneled (zero-width strips, non-streamwise section pairs are fine: side edges are
/// streamwise by construction). Strip matching, COMPONENT junction checks and the trailing-
/// line warnings fill paneling_notes and paneling_warnings.
PanelSet build_panels(const config::AvlGeometry& geometry, const PanelingOptions& options = {});

}  // namespace flexstab::geometry
