// ESIC: a NASTRAN bulk-data stick model read into the ISIC BeamModel. Cards and fields as
// in the MSC Nastran Quick Reference Guide (QRG), "Bulk Data Entries": free field (commas),
// small field (8 columns) and large field (16 columns, name with '*', continuation lines
// starting with '*'); continuation lines start with '+' or '*' or have a blank first field
// and must follow their parent line (the old sorted out-of-order continuations are not
// matched by marker). Read: GRID, CORD2R, CBAR, CBEAM, PBAR, PBEAM (constant section),
// MAT1, CONM2, RBAR, RBE2 (all six DOFs rigid), SPC1, SUPORT, PARAM WTMASS. Every other
// card is listed, once, in warnings[0]; a feature of a read card that would change the
// model and is not modelled (offsets, pin flags, tapered PBEAM, CD frames ...) is an
// InputError naming file, line, card and field. What is read and how is documented in
// docs/input-structure.md, "NASTRAN bulk data".
//
// Elements become elastic axes: maximal chains of CBAR/CBEAM elements through grids where
// exactly two elements meet whose element planes agree; a grid shared by several axes (a
// junction) is one node per axis, tied by zero-length rigid joints. Plane convention
// (QRG CBAR/PBAR): element x from GA to GB, v the orientation vector, z = x cross v,
// y = z cross x. The ISIC element frame uses the axis' plane normal n = z, so e2 = y and
// e3 = z; PBAR I1 (about z: bending in plane 1, deflection along y) gives
// BeamProperties::EI2 = E I1 and I2 (about y, deflection along z) gives EI1 = E I2.
#pragma once
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "flexstab/structure/beam_model.hpp"

namespace flexstab::structure {

struct BulkGrid {
  int id = 0;
  Vec3 position = Vec3::Zero();  ///< basic coordinates, m (the deck's length unit)
  /// Global BeamModel node of the grid (its first copy when on several axes); -1 when the
  /// grid is on no CBAR/CBEAM.
  int node = -1;
  /// For a grid on no element but tied by RBAR/RBE2 to one: the node it moves rigidly
  /// with (its masses are moved there); else -1.
  int attached_to = -1;
};

/// An SPC1 (set id, components, grid), a GRID PS field (set id 0) or a SUPORT (set id 0).
struct BulkConstraint {
  int set_id = 0;
  int grid = 0;
  std::string components;  ///< NASTRAN digits 1..6 (T1 T2 T3 R1 R2 R3), as written
  int line = 0;
};

// ---------------------------------------------------------------------------------------
// The static-aeroelastic (SOL 144) aerodynamic cards (QRG, "Bulk Data Entries"), read as
// written (deck units); config/nastran_geometry turns them into lifting surfaces and plate
// splines. Read: CAERO1 (panels and their divisions), PAERO1, AEFACT, AEROS (references and
// the X-Z symmetry), SET1, SPLINE1, SPLINE2, AESURF, AELIST, AESTAT, TRIM, PARAM AUNITS.
struct BulkCaero1 {
  int eid = 0, pid = 0, cp = 0, nspan = 0, nchord = 0, lspan = 0, lchord = 0, igid = 0;
  Vec3 p1 = Vec3::Zero(), p4 = Vec3::Zero();  ///< leading-edge points, basic (CP 0)
  double x12 = 0, x43 = 0;                    ///< streamwise chords at 1 and 4
  int line = 0;
  /// Both leading-edge points on y = 0: a panel in the plane of symmetry (a fin), its own
  /// image in a half model.
  bool in_plane() const {
    return std::abs(p1.y()) <= 1e-9 * (1.0 + p1.norm()) && std::abs(p4.y()) <= 1e-9 * (1.0 + p4.norm());
  }
};

struct BulkSpline1 {
  int eid = 0, caero = 0, box1 = 0, box2 = 0, setg = 0;
  double dz = 0;
  int line = 0;
};

/// A control surface: the boxes of AELIST ALID1 rotating about the y axis of CID1.
struct BulkAesurf {
  int id = 0;
  std::string label;
  int cid1 = 0, alid1 = 0;
  Vec3 hinge_axis = Vec3::UnitY();  ///< CID1's y axis in basic (positive deflection: right hand about it)
  int line = 0;
};

struct BulkAeros {
  int acsid = 0, rcsid = 0;
  double refc = 0, refb = 0, refs = 0;
  int symxz = 0, symxy = 0;
  int line = 0;
  /// RCSID resolved (basic): its origin is the moment reference of the deck's coefficients
  /// and its axes the frame of the TRIM's rigid-body accelerations URDD1..6 (rows: x, y, z).
  Vec3 reference_origin = Vec3::Zero();
  Eigen::Matrix3d reference_axes = Eigen::Matrix3d::Identity();
};

/// A beam (linear) spline (QRG SPLINE2): the boxes BOX1..BOX2 of CAERO `caero` follow the
/// grids of SET1 `setg` through a beam along the y axis of CID (projected onto the panel).
/// DTHX, DTHY < 0: that rotation of the grids is not attached; 0 rigid; > 0 flexible (deck
/// units). axis_origin / axis_y: CID's origin and y axis in basic.
struct BulkSpline2 {
  int eid = 0, caero = 0, box1 = 0, box2 = 0, setg = 0, cid = 0;
  double dz = 0, dtor = 1.0, dthx = 0, dthy = 0;
  Vec3 axis_origin = Vec3::Zero(), axis_y = Vec3::UnitY();
  int line = 0;
};

/// A TRIM entry (QRG TRIM): Mach, dynamic pressure (deck units), the fixed trim variables
/// (label, value) in the order written; every AESTAT / AESURF label not listed is free.
struct BulkTrim {
  int id = 0;
  double mach = 0, q = 0, aeqr = 1.0;
  std::vector<std::pair<std::string, double>> fixed;
  int line = 0;
};

struct BulkAero {
  std::map<int, BulkCaero1> caero1;
  std::map<int, int> paero1;                    ///< PID -> line
  std::map<int, std::vector<double>> aefact;    ///< SID -> values
  std::map<int, int> aefact_line;
  std::map<int, std::vector<int>> set1;         ///< SID -> grids (THRU expanded)
  std::map<int, int> set1_line;
  std::vector<BulkSpline1> spline1;
  std::vector<BulkSpline2> spline2;
  std::map<int, BulkTrim> trims;
  std::map<std::string, int> aestat;            ///< AESTAT label -> line (the rigid-body trim variables)
  double aunits = 1.0;                          ///< PARAM AUNITS (accelerations in g when 1/g)
  /// SUPORT components over the deck (QRG SUPORT: the rigid-body DOFs whose equations the
  /// free trim variables satisfy), and the line of the first SUPORT.
  int suport_components = 0, suport_line = 0;
  std::vector<BulkAesurf> aesurf;
  std::map<int, std::vector<int>> aelist;       ///< SID -> boxes (THRU expanded)
  std::map<int, int> aelist_line;
  std::optional<BulkAeros> aeros;
  /// read_nastran_aero: the aerodynamic cards of the deck it does not read (AESURF, TRIM,
  /// SPLINE2, CAERO2 ...), with counts, in one line; empty when none.
  std::string not_read;
  bool empty() const { return caero1.empty() && spline1.empty() && spline2.empty() && !aeros; }
  /// The division points of a CAERO1 along its span (1 -> 4) and chord (leading -> trailing
  /// edge), fractions 0 = d_0 < ... < d_n = 1: n equal boxes (NSPAN, NCHORD) or the AEFACT
  /// list LSPAN, LCHORD. InputError (file, line, field) on a missing or bad list.
  std::vector<double> span_divisions(const BulkCaero1& c, const std::string& source) const;
  std::vector<double> chord_divisions(const BulkCaero1& c, const std::string& source) const;
};

struct BulkModel {
  BeamModel beam;
  std::map<int, BulkGrid> grids;
  std::vector<BulkConstraint> spcs;     ///< SPC1 and GRID PS
  std::vector<BulkConstraint> suports;  ///< SUPORT
  double wtmass = 1.0;                  ///< PARAM WTMASS, already applied to every mass
  /// warnings[0] (when any) lists the cards not read, with counts, in one line; further
  /// entries note approximations (PBEAM shear flexibility ignored, ...).
  std::vector<std::string> warnings;
  /// The aerodynamic cards (empty when the deck has none).
  BulkAero aero;
  /// Node of a grid id (BulkGrid::node); InputError if the grid is unknown or on no element.
  int node_of(int grid_id) const;
};

/// Reads a bulk-data file (a whole NASTRAN input is accepted: everything before
/// BEGIN BULK is skipped, ENDDATA ends it; INCLUDE is refused).
BulkModel read_nastran_bulk(const std::string& path);
/// The aerodynamic cards of a deck alone (the structure's cards are not read: a deck of
/// panels only is fine). The same card rules and messages as read_nastran_bulk.
BulkAero read_nastran_aero(const std::string& path);
/// The same from text; `source` names it in messages.
BulkModel parse_nastran_bulk(const std::string& text, const std::string& source);

/// The model in SI from a deck written in `units` (a consistent system: WTMASS must already
/// make its masses that system's mass unit, e.g. lbf s^2/in for a deck in inches whose
/// masses are in pounds with WTMASS = 1/386.0886): the beam by structure::to_si, the grid
/// positions by the length factor.
BulkModel to_si(const BulkModel& deck, const core::UnitSystem& units);

}  // namespace flexstab::structure
