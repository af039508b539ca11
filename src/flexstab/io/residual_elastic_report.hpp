// Residual-elastic dynamics in the seed's Table 8 layout: the classical modes side by side,
// rigid | quasi-static elastic (the static-elastic free-free column) | residual-elastic, then
// the elastic modes (in-vacuo and coupled), the modal truncation study and the notes; the
// same as JSON (summary.json) and HDF5 (results.h5), docs/output.md. No NaN reaches any of
// them: a non-finite number is an AnalysisError.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flexstab/analysis/flight_analysis.hpp"
#include "flexstab/analysis/residual_elastic.hpp"
#include "flexstab/io/hdf5_file.hpp"

namespace flexstab::io {

/// `columns`: the condition's SD&SS columns (their dynamics give the rigid and quasi-static
/// roots beside the residual-elastic ones).
std::string residual_elastic_table(const analysis::ResidualElasticResult& r,
                                   const std::vector<analysis::ColumnResult>& columns);

nlohmann::json residual_elastic_json(const analysis::ResidualElasticResult& r);

/// Into `g`: per system its states, plant matrix, roots and eigenvectors (real and
/// imaginary parts), the named modes, the generalized aerodynamic matrices and the study.
void write_residual_elastic(H5Group& g, const analysis::ResidualElasticResult& r);

}  // namespace flexstab::io
