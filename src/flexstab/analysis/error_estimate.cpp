#include "flexstab/analysis/error_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

#include "flexstab/core/error.hpp"

namespace flexstab::analysis {

const char* to_string(OrderCheck c) {
  switch (c) {
    case OrderCheck::ok: return "ok";
    case OrderCheck::out_of_range: return "order out of range";
    case OrderCheck::not_monotone: return "not monotone";
    case OrderCheck::not_measurable: return "not measurable";
    case OrderCheck::not_checked: return "not checked";
  }
  return "";
}

const QuantityEstimate* ErrorEstimate::find(const std::string& name) const {
  for (const auto& q : quantities)
    if (q.name == name) return &q;
  return nullptr;
}

std::size_t ErrorEstimate::warning_count() const {
  return static_cast<std::size_t>(
      std::count_if(quantities.begin(), quantities.end(), [](const QuantityEstimate& q) { return q.warning(); }));
}

std::vector<double> estimate_levels(double refine, int levels) {
  std::vector<double> r;
  for (int k = 0; k < levels; ++k) r.push_back(refine / std::pow(2.0, k));
  return r;
}

namespace {

void check_order(QuantityEstimate& q, double floor, const ErrorEstimateOptions& opt) {
  if (!q.coarser) {
    q.check = OrderCheck::not_checked;
    return;
  }
  const double d_fine = q.coarse - q.value, d_coarse = *q.coarser - q.coarse;
  if (std::abs(d_fine) <= floor || std::abs(d_coarse) <= floor) {
    q.check = OrderCheck::not_measurable;
    q.message = fmt::format("{}: order not measurable (changes coarsest to coarse {:.3g}, coarse to this paneling "
                            "{:.3g}: one is below the noise floor {:.3g})",
                            q.name, -d_coarse, -d_fine, floor);
    return;
  }
  if ((d_fine > 0) != (d_coarse > 0)) {
    q.check = OrderCheck::not_monotone;
    q.message = fmt::format("{}: convergence not monotone (changes coarsest to coarse {:.3g}, coarse to this "
                            "paneling {:.3g}): no order, the estimate is not reliable",
                            q.name, -d_coarse, -d_fine);
    return;
  }
  const double p = std::log2(d_coarse / d_fine);
  q.observed_order = p;
  if (p < opt.order_low || p > opt.order_high) {
    q.check = OrderCheck::out_of_range;
    q.message = fmt::format("{}: observed order {:.2f} outside [{}, {}] (expected {}): the panelings are not in the "
                            "asymptotic range for it, the estimate is not reliable",
                            q.name, p, opt.order_low, opt.order_high, opt.expected_order);
  } else {
    q.check = OrderCheck::ok;
  }
}

}  // namespace

ErrorEstimate estimate_errors(const std::vector<std::size_t>& panels, const std::vector<double>& refine,
                              const std::vector<LevelValues>& levels, const ErrorEstimateOptions& opt) {
  if (levels.size() < 2 || levels.size() > 3)
    throw std::invalid_argument("an error estimate needs two or three paneling levels");
  if (panels.size() != levels.size() || refine.size() != levels.size())
    throw std::invalid_argument("an error estimate needs one panel count and one refine factor per level");
  ErrorEstimate e;
  e.panels = panels;
  e.refine = refine;
  if (panels[1] >= panels[0])
    e.notes.push_back(fmt::format("the paneling at refine {} has {} panels, not fewer than the {} of refine {}: "
                                  "the geometry cannot be coarsened, the estimate says nothing",
                                  refine[1], panels[1], panels[0], refine[0]));
  else if (levels.size() == 3 && panels[2] >= panels[1])
    e.notes.push_back(fmt::format("the paneling at refine {} has {} panels, not fewer than the {} of refine {}: "
                                  "no order check",
                                  refine[2], panels[2], panels[1], refine[1]));
  std::vector<std::map<std::string, double>> by_name(levels.size());
  for (std::size_t l = 1; l < levels.size(); ++l)
    for (const auto& v : levels[l]) by_name[l][v.name] = v.value;
  std::vector<std::string> absent_coarse, absent_coarser;
  for (const auto& v : levels[0]) {
    const auto c = by_name[1].find(v.name);
    if (c == by_name[1].end()) {
      absent_coarse.push_back(v.name);
      continue;
    }
    QuantityEstimate q;
    q.name = v.name;
    q.value = v.value;
    q.coarse = c->second;
    q.extrapolated = 2.0 * v.value - q.coarse;
    q.error = v.value - q.coarse;
    q.expected_order = opt.expected_order;
    if (levels.size() == 3) {
      const auto cc = by_name[2].find(v.name);
      if (cc != by_name[2].end())
        q.coarser = cc->second;
      else
        absent_coarser.push_back(v.name);
    }
    const bool flat_levels = panels[1] >= panels[0] || (levels.size() == 3 && panels[2] >= panels[1]);
    if (flat_levels && q.coarser) q.coarser.reset();  // the level-wide note says why
    check_order(q, opt.noise * std::abs(v.scale), opt);
    e.quantities.push_back(std::move(q));
  }
  auto list = [](const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  if (!absent_coarse.empty())
    e.notes.push_back("absent at the coarse paneling, no estimate: " + list(absent_coarse));
  if (!absent_coarser.empty())
    e.notes.push_back("absent at the coarsest paneling, order not checked: " + list(absent_coarser));
  return e;
}

ErrorEstimate estimate_paneling_error(double refine, const LevelEvaluation& evaluate, int levels,
                                      const ErrorEstimateOptions& opt) {
  const std::vector<double> r = estimate_levels(refine, levels);
  std::vector<std::size_t> panels;
  std::vector<LevelValues> values;
  std::string failed;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (k == 0) {
      auto [n, v] = evaluate(r[k]);
      panels.push_back(n), values.push_back(std::move(v));
      continue;
    }
    try {
      auto [n, v] = evaluate(r[k]);
      panels.push_back(n), values.push_back(std::move(v));
    } catch (const AnalysisError& e) {
      failed = fmt::format("the paneling at refine {} could not be analysed ({})", r[k], e.what());
      break;
    }
  }
  if (values.size() < 2) {
    ErrorEstimate e;
    e.panels = panels;
    e.refine = {r[0]};
    e.notes.push_back(failed + ": no error estimate");
    return e;
  }
  const std::vector<double> used(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(values.size()));
  ErrorEstimate e = estimate_errors(panels, used, values, opt);
  if (!failed.empty()) e.notes.push_back(failed + ": no order check");
  return e;
}

LevelValues stability_values(const StabilityResult& r, double cref) {
  const auto& c = r.coefficients;
  const auto& d = r.derivatives;
  // One scale for the whole table: a coefficient or derivative that is zero by symmetry is
  // measured against the airplane's largest, not against its own round-off.
  double scale = d.value.size() ? d.value.cwiseAbs().maxCoeff() : 0.0;
  for (double v : {c.CL, c.CD, c.CDi, c.CY, c.Cl, c.Cm, c.Cn}) scale = std::max(scale, std::abs(v));
  scale = std::max(scale, 1e-300);
  LevelValues out = {{"CL", c.CL, scale},         {"CD", c.CD, scale},   {"CDi", c.CDi, scale},
                     {"CY", c.CY, scale},         {"Cl", c.Cl, scale},   {"Cm", c.Cm, scale},
                     {"Cn", c.Cn, scale},         {"CL0", r.at_zero.CL, scale}, {"CD0", r.at_zero.CD, scale},
                     {"Cm0", r.at_zero.Cm, scale}};
  if (r.CDi_trefftz) out.push_back({"CDff", *r.CDi_trefftz, scale});
  static const char* short_input[] = {"alpha", "beta", "p", "q", "r"};
  for (int o = 0; o < 6; ++o)
    for (std::size_t k = 0; k < d.inputs.size(); ++k)
      out.push_back({std::string(DerivativeTable::outputs[o]) + "_" + (k < 5 ? short_input[k] : d.inputs[k]),
                     d.value(o, static_cast<Eigen::Index>(k)), scale});
  if (r.x_np) out.push_back({"x_np", *r.x_np, std::max(cref, std::abs(*r.x_np))});
  return out;
}

LevelValues column_values(const ColumnResult& col, const std::vector<std::string>& controls, double cref) {
  LevelValues out;
  const auto& st = col.stability;
  if (col.trimmed) {
    // A trimmed state depends on the paneling; a given one does not (and would only be
    // "not measurable"). Angles in radians, measured against one radian.
    out.push_back({"alpha", st.condition.alpha, 1.0});
    out.push_back({"beta", st.condition.beta, 1.0});
    for (std::size_t k = 0; k < controls.size() && k < st.condition.delta.size(); ++k)
      out.push_back({"delta_" + controls[k], st.condition.delta[k], 1.0});
  }
  const LevelValues table = stability_values(st, cref);
  for (const auto& v : table) {
    // summary.json's columns carry CL CD CY Cl Cm Cn and the derivatives.
    static const char* kept[] = {"CL", "CD", "CY", "Cl", "Cm", "Cn"};
    const bool coefficient = std::find(std::begin(kept), std::end(kept), v.name) != std::end(kept);
    const bool derivative = v.name.find('_') != std::string::npos && v.name != "x_np";  // x_np: the statics' neutral_point
    if (coefficient || derivative) out.push_back(v);
  }
  const auto& s = col.statics;
  auto add = [&](const char* name, const std::optional<double>& v, double scale) {
    if (v) out.push_back({name, *v, scale});
  };
  add("neutral_point", s.neutral_point, std::max(cref, s.neutral_point ? std::abs(*s.neutral_point) : 0.0));
  add("static_margin", s.static_margin, 1.0);
  add("maneuver_point", s.maneuver_point, std::max(cref, s.maneuver_point ? std::abs(*s.maneuver_point) : 0.0));
  add("maneuver_margin", s.maneuver_margin, 1.0);
  add("elevator_per_g_rad", s.elevator_per_g, s.elevator_per_g ? std::abs(*s.elevator_per_g) : 0.0);
  add("alpha_per_g_rad", s.alpha_per_g, s.alpha_per_g ? std::abs(*s.alpha_per_g) : 0.0);
  add("elevator_per_speed_rad_s_m", s.elevator_per_speed, s.elevator_per_speed ? std::abs(*s.elevator_per_speed) : 0.0);
  add("alpha_per_speed_rad_s_m", s.alpha_per_speed, s.alpha_per_speed ? std::abs(*s.alpha_per_speed) : 0.0);
  return out;
}

}  // namespace flexstab::analysis
