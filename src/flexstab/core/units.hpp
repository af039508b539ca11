// Units of the input. Everything inside flexstab is SI; an input file states its system
// once and every dimensional value is converted on reading (DESIGN.md, "Conventions").
// Exact factors: 1 ft = 0.3048 m, 1 lbm = 0.45359237 kg, g0 = 9.80665 m/s^2, so
// 1 lbf = 4.4482216152605 N and 1 slug = 1 lbf s^2/ft = 14.593902937206 kg
// (NIST SP 811, 2008, appendix B).
#pragma once
#include <numbers>
#include <string>

namespace flexstab::core {

// Angles are radians inside; degrees only on reading and printing.
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

struct UnitSystem {
  std::string name = "SI";
  double length = 1.0;  ///< metres per input length unit
  double mass = 1.0;    ///< kilograms per input mass unit
  double force = 1.0;   ///< newtons per input force unit

  double area() const { return length * length; }
  double stiffness() const { return force * length * length; }     ///< EI, GJ
  double mass_per_length() const { return mass / length; }
  double inertia() const { return mass * length * length; }         ///< kg m^2
  double inertia_per_length() const { return mass * length; }       ///< kg m^2 / m
  double pressure() const { return force / (length * length); }
  double density() const { return mass / (length * length * length); }
  double speed() const { return length; }                           ///< per second
};

/// The printed names of a unit system's units (report labels).
struct UnitLabels {
  std::string length, mass, force, pressure, density, speed, inertia;
};
UnitLabels unit_labels(const UnitSystem& u);

/// "SI" (m, kg, N), "ft-slug" (ft, slug, lbf) or "in-lbf" (in, lbf s^2/in, lbf);
/// std::invalid_argument for any other name.
UnitSystem unit_system(const std::string& name);

/// The names unit_system accepts, for error messages.
const char* unit_system_names();

}  // namespace flexstab::core
