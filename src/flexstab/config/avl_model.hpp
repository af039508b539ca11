// Plain data read from an AVL geometry file (.avl), after the reader has applied each
// surface's SCALE, TRANSLATE and ANGLE.  No behaviour beyond the camber line's
// evaluation; the geometry builder turns this into panels (and mirrors YDUPLICATE
// surfaces).  See docs/input-avl.md for the format and what is supported.
//
// Units: lengths in the file's length unit ("Lunit"), angles in degrees, x/c chord
// fractions.  Axes as AVL: X downstream, Y out the right wing, Z up.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "flexstab/config/camber.hpp"
#include "flexstab/config/profile_drag.hpp"

namespace flexstab::config {

using Vec3 = std::array<double, 3>;

/// One CONTROL declaration of a section.
struct AvlControl {
  std::string name;          ///< control variable name (shared across sections/surfaces)
  double gain = 1.0;         ///< degrees of deflection per unit control variable
  double xhinge = 0.0;       ///< hinge x/c; > 0: surface Xhinge..1 (TE), < 0: 0..-Xhinge (LE)
  Vec3 hinge_vector{0, 0, 0};  ///< hinge axis as given; (0,0,0) means "along the hinge line"
  double sgn_dup = 1.0;      ///< deflection sign (and factor) on the YDUPLICATE image
  int line = 0;              ///< line of the CONTROL keyword
};

/// One DESIGN declaration of a section: its incidence changes by weight x the design
/// variable's value (degrees), AVL's GAING.
struct AvlDesign {
  std::string name;     ///< design variable name (shared across sections/surfaces)
  double weight = 1.0;  ///< Wdes; 1 when the line gives none (AVL)
  int line = 0;         ///< line of the DESIGN keyword
};

/// One SECTION of a surface (final values: SCALE/TRANSLATE/ANGLE applied).
struct AvlSection {
  Vec3 xle{0, 0, 0};    ///< leading-edge point
  double chord = 0.0;   ///< chord (scaled by the surface's x scale); 0 at a pointed tip
  double ainc_deg = 0.0;  ///< incidence, degrees (surface ANGLE added)
  int nspan = 0;        ///< spanwise vortices up to the next section; 0 if absent
  double sspace = 0.0;  ///< spanwise spacing parameter up to the next section
  /// Explicit spanwise division fractions up to the next section, 0 .. 1 (NASTRAN CAERO1
  /// LSPAN); when given they replace nspan and sspace.
  std::vector<double> span_nodes;
  CamberLine camber;    ///< flat unless NACA / AIRFOIL / AFILE given
  std::vector<AvlControl> controls;
  std::vector<AvlDesign> designs;
  double claf = 1.0;    ///< CLAF: section lift slope / (2 pi); 1 if not given
  /// CDCL polar (sorted by CL as AVL stores it); the surface's CDCL given before its first
  /// SECTION when the section gives none; empty (no profile drag) if neither.
  ProfilePolar cdcl;
  int line = 0;         ///< line of the SECTION keyword
};

/// One SURFACE.
struct AvlSurface {
  std::string name;
  int nchord = 0;       ///< chordwise vortices
  double cspace = 0.0;  ///< chordwise spacing parameter (0 uniform, 1 cosine, 2 sine, -2 -sine, blends)
  /// Explicit chordwise division fractions, 0 .. 1 (NASTRAN CAERO1 LCHORD); when given they
  /// replace nchord and cspace.
  std::vector<double> chord_nodes;
  int nspan = 0;        ///< spanwise vortices over the whole surface; 0 if given per section
  double sspace = 0.0;  ///< spanwise spacing parameter for the whole surface
  /// COMPONENT (or INDEX) value; 0 if none given (a component of its own). Surfaces with one
  /// nonzero value are one lifting body: their junctions are checked (geometry/strip_matching.hpp).
  int component = 0;
  bool yduplicate = false;  ///< mirror image about y = ydup to be created by the builder
  double ydup = 0.0;        ///< y of the mirror plane (final coordinates)
  bool nowake = false, noalbe = false, noload = false;
  std::vector<AvlSection> sections;  ///< in file order (root to tip); at least two
  int line = 0;         ///< line of the SURFACE keyword
};

/// A whole .avl file.
struct AvlGeometry {
  std::string file;     ///< the name the file was read under
  std::string title;
  double mach = 0.0;
  int mach_line = 0;  ///< line of the header's Mach (0: inline geometry)
  int iysym = 0, izsym = 0;  ///< -1, 0 or 1
  double zsym = 0.0;
  double sref = 0.0, cref = 0.0, bref = 0.0;
  Vec3 xyzref{0, 0, 0};
  double cdp = 0.0;     ///< 0 if the optional line is absent
  std::vector<AvlSurface> surfaces;
  /// Warnings, each "file:line: what" (extra values, repeated keywords, ...), and at most
  /// one "file: read but not honoured: ..." naming every input that flexstab does not
  /// honour (skipped bodies, CDCL without drag), with its lines.
  std::vector<std::string> warnings;
};

struct AvlReadOptions {
  /// Skip BODY blocks with a warning instead of rejecting the file.
  bool skip_bodies = false;
};

}  // namespace flexstab::config
