// Printed and JSON forms of a paneling error estimate (analysis/error_estimate.hpp): for
// every figure its value, the Richardson-extrapolated value, the estimated error of this
// paneling and the observed order, and the order check's warnings naming the quantity.
// Layout in docs/output.md. No NaN reaches either: a non-finite number is an AnalysisError.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flexstab/analysis/error_estimate.hpp"

namespace flexstab::io {

/// {name: {"value", "extrapolated", "error", "observed_order" (null when not measured),
/// "order_expected", "order_check", "warning" (only when the check warns)}}.
nlohmann::json error_estimate_json(const analysis::ErrorEstimate& e);
/// {"refine": [...], "panels": [...], "notes": [...], "warnings": n}: the levels behind it.
nlohmann::json error_estimate_levels_json(const analysis::ErrorEstimate& e);

/// The block after a rigid (aero) table: the levels, coefficients as rows (value,
/// extrapolated, error, order), the derivative matrices extrapolated and estimated error
/// in the layout of `inputs`, and the order check.
std::string error_estimate_table(const analysis::ErrorEstimate& e, const std::vector<std::string>& inputs);

/// The block after an SD&SS table: one column per SD&SS column, rows the quantities of
/// analysis::column_values, extrapolated then estimated error, then each column's order
/// check. `columns` and `estimates` match.
std::string column_estimate_table(const std::vector<std::string>& columns,
                                  const std::vector<analysis::ErrorEstimate>& estimates);

}  // namespace flexstab::io
