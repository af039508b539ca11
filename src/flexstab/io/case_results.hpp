// results.h5 of `flexstab run` (layout in docs/output.md): the panel geometry once, then one
// group per flight condition with its inputs, pressures, span loading, coefficients and
// derivative table.
#pragma once
#include <string>
#include <vector>

#include "flexstab/aero/forces.hpp"
#include "flexstab/analysis/flight_analysis.hpp"
#include "flexstab/analysis/residual_elastic.hpp"
#include "flexstab/io/hdf5_file.hpp"

namespace flexstab::io {

struct ConditionResult {
  std::string name;
  std::string fingerprint;  ///< of the condition's resolved input (config/input_fingerprint.hpp)
  double mach = 0;
  analysis::StabilityResult stability;
  Eigen::VectorXd dcp;
  aero::SpanLoad span;
  /// The paneling this condition was solved on (control points differ between subsonic
  /// and supersonic conditions: docs/theory.md).
  const geometry::PanelSet* panels = nullptr;
  /// SD&SS columns (rigid, static-elastic free-free, fixed-free) when a mass model, air
  /// data or a structure was given; the structural deflections (model DOFs) of the
  /// elastic columns at their trimmed states.
  std::vector<analysis::ColumnResult> columns;
  /// Geometry units: the columns' derivatives are about moment_reference, their trim and
  /// dynamics about cg_reference (analysis::ConditionHeader).
  std::array<double, 3> moment_reference{0, 0, 0}, cg_reference{0, 0, 0};
  Eigen::VectorXd deflection_free_free, deflection_fixed_free;
  std::optional<analysis::ResidualElasticResult> residual_elastic;  ///< `structure.dynamics`
};

/// Writes the geometry and every condition into `file` (results.h5's layout, docs/output.md);
/// the caller publishes it (publish_h5). std::runtime_error on HDF5 failures.
void write_case_results(H5Group& file, const std::string& title, const std::string& case_file,
                        const geometry::PanelSet& panels, const std::vector<ConditionResult>& results);

/// Reads `path` back: the file opens, and holds /geometry/panels and a group under
/// /conditions for each name (and /structure when `with_structure`). std::runtime_error
/// naming what is missing. Run on the temporary file before it is published.
void verify_case_results(const std::string& path, const std::vector<std::string>& condition_names,
                         bool with_structure);

}  // namespace flexstab::io
