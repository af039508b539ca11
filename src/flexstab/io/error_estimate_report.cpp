#include "flexstab/io/error_estimate_report.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "flexstab/core/error.hpp"

namespace flexstab::io {

namespace {

double finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw AnalysisError("error estimate of " + what + " is not finite");
  return v;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string levels_line(const analysis::ErrorEstimate& e) {
  std::string s = "  levels:";
  for (std::size_t k = 0; k < e.panels.size(); ++k)
    s += fmt::format("{} {} panels (refine {}{})", k ? " |" : "", e.panels[k], k < e.refine.size() ? e.refine[k] : 0.0,
                     k == 0 ? ", this paneling" : "");
  return s + "\n";
}

std::string preamble(const analysis::ErrorEstimate& e) {
  std::string s = levels_line(e);
  s += "  extrapolated = 2 value - coarse (Richardson, order 1, panel-size ratio 2); error = value - coarse =\n"
       "  extrapolated - value, the estimate of (exact - value); observed order p = log2((coarsest - coarse) /\n"
       "  (coarse - value)), expected 1, checked within [0.6, 1.6]\n";
  return s;
}

std::string order_cell(const analysis::QuantityEstimate& q, int width) {
  if (q.observed_order) return fmt::format(" {:>{}.2f}", finite(*q.observed_order, q.name), width);
  const char* mark = q.check == analysis::OrderCheck::not_monotone ? "?" : "-";
  return fmt::format(" {:>{}}", mark, width);
}

/// The order check of one estimate: warnings, the not-measurable list, the notes.
std::string order_check(const analysis::ErrorEstimate& e, const std::string& who) {
  std::string s;
  std::vector<std::string> quiet;
  for (const auto& q : e.quantities) {
    if (q.warning()) s += "  warning" + who + ": " + q.message + "\n";
    if (q.check == analysis::OrderCheck::not_measurable) quiet.push_back(q.name);
  }
  if (e.warning_count() == 0 && !e.quantities.empty() && e.panels.size() == 3)
    s += "  order check" + who + ": every measurable order within [0.6, 1.6]\n";
  if (!quiet.empty())
    s += "  order not measurable" + who +
         " (differences between panelings below the noise floor: zero by symmetry, or independent of the "
         "paneling): " +
         join(quiet) + "\n";
  for (const auto& n : e.notes) s += "  note" + who + ": " + n + "\n";
  return s;
}

}  // namespace

nlohmann::json error_estimate_json(const analysis::ErrorEstimate& e) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& q : e.quantities) {
    nlohmann::json k;
    k["value"] = finite(q.value, q.name);
    k["extrapolated"] = finite(q.extrapolated, q.name);
    k["error"] = finite(q.error, q.name);
    k["observed_order"] = q.observed_order ? nlohmann::json(finite(*q.observed_order, q.name)) : nlohmann::json(nullptr);
    k["order_expected"] = q.expected_order;
    k["order_check"] = analysis::to_string(q.check);
    if (q.warning()) k["warning"] = q.message;
    j[q.name] = k;
  }
  return j;
}

nlohmann::json error_estimate_levels_json(const analysis::ErrorEstimate& e) {
  return {{"refine", e.refine}, {"panels", e.panels}, {"notes", e.notes}, {"warnings", e.warning_count()}};
}

std::string error_estimate_table(const analysis::ErrorEstimate& e, const std::vector<std::string>& inputs) {
  std::string s = "\n  ERROR ESTIMATE OF THIS PANELING (Richardson-extrapolated, first order | estimated error)\n";
  s += preamble(e);
  if (e.quantities.empty()) return s + order_check(e, "");
  s += fmt::format("\n  {:<8} {:>13} {:>13} {:>11} {:>6}\n", "", "value", "extrapolated", "error", "order");
  for (const auto& q : e.quantities) {
    if (q.name.find('_') != std::string::npos && q.name != "x_np") continue;  // derivatives: the matrices below
    s += fmt::format("  {:<8} {:13.6f} {:13.6f} {:11.3e}", q.name, finite(q.value, q.name),
                     finite(q.extrapolated, q.name), finite(q.error, q.name)) +
         order_cell(q, 6) + "\n";
  }
  static const char* short_input[] = {"alpha", "beta", "p", "q", "r"};
  auto matrix = [&](const std::string& title, auto cell) {
    s += "\n  " + title + "\n" + fmt::format("  {:>8}", "");
    for (const auto& in : inputs) s += fmt::format(" {:>11}", in.size() > 11 ? in.substr(0, 11) : in);
    s += "\n";
    for (const char* out : analysis::DerivativeTable::outputs) {
      s += fmt::format("  {:>8}", out);
      for (std::size_t k = 0; k < inputs.size(); ++k) {
        const auto* q = e.find(std::string(out) + "_" + (k < 5 ? short_input[k] : inputs[k]));
        s += q ? cell(*q) : fmt::format(" {:>11}", "-");
      }
      s += "\n";
    }
  };
  matrix("Stability derivatives, Richardson-extrapolated (first order), per radian", [](const auto& q) {
    return fmt::format(" {:11.6f}", finite(q.extrapolated, q.name));
  });
  matrix("Estimated error of this paneling (extrapolated - value), per radian", [](const auto& q) {
    return fmt::format(" {:11.3e}", finite(q.error, q.name));
  });
  matrix("Observed order ('-' not measurable, '?' not monotone)", [](const auto& q) { return order_cell(q, 11); });
  return s + order_check(e, "");
}

std::string column_estimate_table(const std::vector<std::string>& columns,
                                  const std::vector<analysis::ErrorEstimate>& estimates) {
  std::string s = "\n  ERROR ESTIMATE OF THIS PANELING (Richardson-extrapolated, first order | estimated error)\n";
  if (estimates.empty()) return s;
  s += preamble(estimates.front());
  std::string head = fmt::format("  {:<26}", "");
  for (const auto& c : columns) head += fmt::format(" {:>14}", c.size() > 14 ? c.substr(c.size() - 14) : c);
  // The rows: every quantity of any column, in the first column's order.
  std::vector<std::string> names;
  for (const auto& e : estimates)
    for (const auto& q : e.quantities)
      if (std::find(names.begin(), names.end(), q.name) == names.end()) names.push_back(q.name);
  auto block = [&](const std::string& title, auto cell) {
    s += "\n  " + title + "\n" + head + "\n";
    for (const auto& n : names) {
      std::string line = fmt::format("  {:<26}", n.size() > 26 ? n.substr(0, 26) : n);
      for (const auto& e : estimates) {
        const auto* q = e.find(n);
        line += q ? cell(*q) : fmt::format(" {:>14}", "-");
      }
      s += line + "\n";
    }
  };
  block("Richardson-extrapolated (angles rad, derivatives per rad)",
        [](const auto& q) { return fmt::format(" {:14.6f}", finite(q.extrapolated, q.name)); });
  block("Estimated error of this paneling (extrapolated - value)",
        [](const auto& q) { return fmt::format(" {:14.3e}", finite(q.error, q.name)); });
  block("Observed order ('-' not measurable, '?' not monotone)", [](const auto& q) { return order_cell(q, 14); });
  for (std::size_t c = 0; c < estimates.size() && c < columns.size(); ++c)
    s += order_check(estimates[c], " (" + columns[c] + ")");
  return s;
}

}  // namespace flexstab::io
