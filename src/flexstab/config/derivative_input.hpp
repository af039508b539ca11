// A user-supplied derivative set (wind-tunnel or handbook data) for `flexstab stability`:
// reference geometry, mass and inertias, the reference flight and the non-dimensional
// derivatives by name (docs/input.md, "Derivative set"). Everything is converted to SI
// and per radian on reading; every bad value is an InputError with file, line and field.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flexstab/analysis/dynamic_stability.hpp"

namespace flexstab::config {

struct DerivativeSetInput {
  std::string file, title;
  std::string units;   ///< as stated in the file: "SI" or "ft-slug"
  bool angles_in_degrees = false;
  analysis::DynamicStabilityInput input;  ///< SI, per radian, stability-axis inertias
  // The reference flight as resolved (SI): what was given and what follows from it.
  std::optional<double> altitude;  ///< geometric, m, when the 1976 atmosphere was used
  std::optional<double> mach;      ///< when the speed of sound is known
  double true_airspeed = 0, equivalent_airspeed = 0, dynamic_pressure = 0;
  std::optional<double> speed_of_sound;
  /// The derivatives as given, in file order, converted to per radian.
  std::vector<std::pair<std::string, double>> derivatives;
  std::vector<std::string> notes;  ///< defaults taken on reading
  /// Accepted but suspicious input (the command prints them): CL more than
  /// kSteadyLiftTolerance from W cos(gamma) / (q S).
  std::vector<std::string> warnings;
};

/// Relative distance of a derivative set's CL from W cos(gamma) / (q S) beyond which it warns.
inline constexpr double kSteadyLiftTolerance = 0.2;

/// Read and check a derivative-set YAML file.
DerivativeSetInput read_derivative_set(const std::string& path);

/// Every derivative name the file may give, for messages and docs.
const std::vector<std::string>& derivative_names();

}  // namespace flexstab::config
