// The `structure:` block of a case file (docs/input.md, "Structure"): elastic axes made of
// piecewise-straight segments with EI, GJ (and optionally EA) and mass per segment, rigid
// joints between axes, concentrated masses, the fixed-free reference node, and which
// lifting surface loads which axis. Read into the ISIC model (structure::BeamModel), SI.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "flexstab/core/units.hpp"
#include "flexstab/structure/aero_coupling.hpp"
#include "flexstab/structure/beam_assembly.hpp"
#include "flexstab/structure/beam_model.hpp"

namespace YAML {
class Node;
}

namespace flexstab::config {

/// `dynamics:` of the structure: the residual-elastic dynamic stability
/// (analysis/residual_elastic.hpp). The retained modes are given one way: the lowest
/// `count`, the mode numbers `numbers` (1-based among the free-free elastic modes), or the
/// frequency band `band_hz` (every elastic mode in it). Damping: `zeta` (one value for all,
/// or one per mode of `numbers` / `count`), or `structural_g` (zeta = g / 2 at each mode's
/// frequency, the equivalent viscous damping at resonance).
struct DynamicsInput {
  std::optional<int> count;
  std::vector<int> numbers;
  std::optional<std::pair<double, double>> band_hz;
  std::vector<double> zeta;
  std::optional<double> structural_g;
  bool residual = true;    ///< truncated modes as residual flexibility
  /// The truncation study (2 (n + 1) residual airplanes per condition: opt-in).
  bool truncation = false;
  int line = 0;            ///< of `dynamics:`
  int modes_line = 0;      ///< of the key giving the modes
  std::string modes_field; ///< its path, for errors
};

struct StructureInput {
  /// The beam model: the elastic axes written in the case, or a NASTRAN bulk-data stick
  /// model (`nastran: FILE`, whose axes carry no panels: plate splines do).
  structure::BeamModel model;
  /// An external model given as matrices (`external: FILE.h5`); then `model` is empty and
  /// this is the structure.
  std::optional<structure::AssembledModel> assembled;
  std::vector<std::string> warnings;  ///< from the NASTRAN reader (cards not read ...)
  std::string source = "elastic axes";
  structure::MassFormulation mass = structure::MassFormulation::Consistent;
  /// What carries each lifting surface: axes (`surface:` of an axis, one name or a list;
  /// an axis in the plane of symmetry carries a surface's YDUPLICATE image too, a mirrored
  /// axis' image carries the image), plate splines (`splines:`), rigid attachments
  /// (`attach:`). Every surface must be carried (structure::couple).
  structure::SurfaceLoading loading;
  /// The deck's unit system (`nastran: {file, units}` or `external: {..., units}`; the case's
  /// units by default), converted to SI on reading.
  std::string deck_units;
  /// Global node of the fixed-free reference (the clamp), -1 when none was given.
  int clamp_node = -1;
  int elastic_modes = 10;  ///< free-free elastic modes written to results.h5 and the XDMF
  std::optional<DynamicsInput> dynamics;
  int line = 0;
};

/// Read `node` (the structure mapping) of `file`, dimensional values in `units`.
/// InputError with the file, line and field path (case.structure.axes[0].segments[1].GJ).
StructureInput read_structure(const std::string& file, const YAML::Node& node, const core::UnitSystem& units);

}  // namespace flexstab::config
