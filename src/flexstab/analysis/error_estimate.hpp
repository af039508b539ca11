// Discretization-error estimate of one paneling: the same geometry solved again at half the
// panel counts (and at a quarter, to check the order), Richardson-extrapolated at the order
// constant-pressure panels converge at, with the observed order as the check that the
// panelings are in the asymptotic range (Richardson 1911; Roache, Verification and
// Validation in Computational Science and Engineering, 1998, ch. 5; the order 1 of
// Woodward's panels is measured in docs/theory.md, "Convergence of constant-pressure panels").
//
// Levels: fine = the run's paneling (refine r), coarse = r/2, coarser = r/4 (every Nchord and
// Nspan scaled, rounded, at least 1: geometry::PanelingOptions::refine). With f(h) = f* + a h:
//   extrapolated = 2 fine - coarse           (Richardson, p = 1, panel-size ratio 2)
//   error        = fine - coarse              (= extrapolated - fine: the estimate of the
//                                              exact value minus the fine value, the sign
//                                              convention "true value minus approximation",
//                                              Chapra & Canale, Numerical Methods for Engineers, sec. 3.3)
//   observed p   = log2((coarser - coarse) / (coarse - fine))
// The order check flags p outside [0.6, 1.6] (the panelings are not in the asymptotic
// range for that quantity, and its estimate is not to be trusted), differences of opposite
// sign (no order), and says "not measurable" when a difference is below the noise floor
// (noise x the quantity's scale): a quantity that is zero by symmetry, or one that does not
// depend on the paneling, has no order to measure.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flexstab/analysis/flight_analysis.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"

namespace flexstab::analysis {

/// One named figure at one paneling. `scale` is the magnitude it is measured against (the
/// noise floor is ErrorEstimateOptions::noise x scale): for a coefficient or derivative the
/// largest magnitude of the whole table, so that a derivative that is zero by symmetry sits
/// below the floor rather than being "measured" in round-off.
struct NamedValue {
  std::string name;
  double value = 0;
  double scale = 1;
};
using LevelValues = std::vector<NamedValue>;

enum class OrderCheck {
  ok,              ///< observed order within the window
  out_of_range,    ///< observed order outside the window (warning)
  not_monotone,    ///< differences of opposite sign: no order (warning)
  not_measurable,  ///< a difference below the noise floor (a note, not a warning)
  not_checked,     ///< no third level (or the quantity is absent there)
};
const char* to_string(OrderCheck c);

struct QuantityEstimate {
  std::string name;
  double value = 0;         ///< at the fine (the run's) paneling
  double coarse = 0;        ///< at half the panel counts
  std::optional<double> coarser;  ///< at a quarter (absent: two levels only)
  double extrapolated = 0;  ///< 2 value - coarse
  double error = 0;         ///< value - coarse = extrapolated - value (signed)
  std::optional<double> observed_order;
  double expected_order = 1.0;
  OrderCheck check = OrderCheck::not_checked;
  /// Empty when the order check passed; otherwise one sentence naming the quantity.
  std::string message;
  bool warning() const { return check == OrderCheck::out_of_range || check == OrderCheck::not_monotone; }
};

struct ErrorEstimateOptions {
  double expected_order = 1.0;       ///< constant-pressure panels (docs/theory.md)
  double order_low = 0.6, order_high = 1.6;
  double noise = 1e-9;               ///< relative to each quantity's scale
};

struct ErrorEstimate {
  std::vector<std::size_t> panels;   ///< fine, coarse[, coarser]
  std::vector<double> refine;        ///< the refine factor of each level
  std::vector<QuantityEstimate> quantities;
  /// Level-wide remarks (a level that could not be coarsened, quantities absent at a
  /// coarser level).
  std::vector<std::string> notes;
  const QuantityEstimate* find(const std::string& name) const;
  std::size_t warning_count() const;
};

/// The refine factors of the levels for a run at refine r: r, r/2, r/4.
std::vector<double> estimate_levels(double refine, int levels = 3);

/// Estimates from the values of each level (fine first, then coarse, then coarser; two or
/// three levels). A quantity is estimated when the fine and the coarse level have it (by
/// name); one absent from a coarser level is named in the notes. std::invalid_argument for
/// fewer than two levels or a panel count per level that does not match.
ErrorEstimate estimate_errors(const std::vector<std::size_t>& panels, const std::vector<double>& refine,
                              const std::vector<LevelValues>& levels, const ErrorEstimateOptions& opt = {});

/// The panel count and the named figures of the same analysis at one refine factor.
using LevelEvaluation = std::function<std::pair<std::size_t, LevelValues>(double refine)>;

/// Evaluate the fine level (refine) and the coarser ones (estimate_levels) and estimate.
/// The fine level's exceptions propagate. An AnalysisError at a coarser level (a paneling
/// too coarse to solve) does not: with the coarse level failing the estimate has no
/// quantities and a note saying why, with only the coarsest failing it is made from two
/// levels with that note.
ErrorEstimate estimate_paneling_error(double refine, const LevelEvaluation& evaluate, int levels = 3,
                                      const ErrorEstimateOptions& opt = {});

/// The named figures of a rigid (or any model's) analysis: CL CD CDi CY Cl Cm Cn, CL0 CD0
/// Cm0, CDff (subsonic), every derivative OUT_IN (inputs alpha beta p q r and the control
/// names, per radian) and x_np (when it exists; scale: Cref).
LevelValues stability_values(const StabilityResult& r, double cref);

/// The named figures of an SD&SS column: the trimmed alpha, beta and deflections (only when
/// trimmed: a given state does not depend on the paneling), CL CD CY Cl Cm Cn, every
/// derivative, and the static-stability figures that exist (neutral_point, static_margin,
/// maneuver_point, maneuver_margin, elevator_per_g_rad, alpha_per_g_rad,
/// elevator_per_speed_rad_s_m, alpha_per_speed_rad_s_m); names as summary.json's.
LevelValues column_values(const ColumnResult& c, const std::vector<std::string>& controls, double cref);

}  // namespace flexstab::analysis
