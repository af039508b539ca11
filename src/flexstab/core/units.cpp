#include "flexstab/core/units.hpp"

#include <stdexcept>

namespace flexstab::core {

namespace {
constexpr double foot = 0.3048;
constexpr double inch = 0.0254;
constexpr double pound_force = 0.45359237 * 9.80665;
}  // namespace

UnitSystem unit_system(const std::string& name) {
  if (name == "SI") return {"SI", 1.0, 1.0, 1.0};
  // A slug is the mass that 1 lbf accelerates at 1 ft/s^2.
  if (name == "ft-slug") return {"ft-slug", foot, pound_force / foot, pound_force};
  // The inch-based mass unit (lbf s^2 / in, "snail") that NASTRAN decks in inches use.
  if (name == "in-lbf") return {"in-lbf", inch, pound_force / inch, pound_force};
  throw std::invalid_argument("unknown unit system '" + name + "'");
}

UnitLabels unit_labels(const UnitSystem& u) {
  if (u.name == "ft-slug") return {"ft", "slug", "lbf", "lbf/ft^2", "slug/ft^3", "ft/s", "slug ft^2"};
  if (u.name == "in-lbf") return {"in", "lbf s^2/in", "lbf", "psi", "lbf s^2/in^4", "in/s", "lbf s^2 in"};
  return {"m", "kg", "N", "Pa", "kg/m^3", "m/s", "kg m^2"};
}

const char* unit_system_names() { return "SI, ft-slug, in-lbf"; }

}  // namespace flexstab::core
