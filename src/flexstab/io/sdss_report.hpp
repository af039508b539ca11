// SD&SS report of one flight condition in the layout of the seed's tables: columns rigid |
// static-elastic free-free | static-elastic fixed-free (Table 6), trim and static
// stability parameters (Tables 2 and 5), characteristic roots and mode characteristics
// (Table 8); and the same numbers as JSON (docs/output.md). No NaN reaches either: a
// non-finite number is an AnalysisError.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flexstab/analysis/flight_analysis.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/structure/beam_assembly.hpp"
#include "flexstab/structure/normal_modes.hpp"

namespace flexstab::io {

/// The structure's summary (FLEXSTAB's ISIC/NM printout): source, nodes and DOFs, total
/// mass, c.g. and inertia tensor about it, the free-free and fixed-free flexibility sizes,
/// and the vibration modes in Hz and rad/s.
/// `units`: the units of the printed figures (output.units; SI by default), each labelled.
std::string structure_table(const std::string& source, const structure::AssembledModel& model,
                            const structure::NormalModes& modes, int clamp_node, const core::UnitSystem& units = {});
nlohmann::json structure_json(const std::string& source, const structure::AssembledModel& model,
                              const structure::NormalModes& modes, int clamp_node);

std::string sdss_table(const analysis::ConditionHeader& h, const std::vector<analysis::ColumnResult>& columns,
                       const std::optional<analysis::ElasticSummary>& elastic, const core::UnitSystem& units = {});

nlohmann::json sdss_json(const analysis::ConditionHeader& h, const std::vector<analysis::ColumnResult>& columns,
                         const std::optional<analysis::ElasticSummary>& elastic);

}  // namespace flexstab::io
