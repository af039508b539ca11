#include "flexstab/config/flight_input.hpp"

#include <cmath>
#include <fmt/format.h>

#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"

namespace flexstab::config {

void check_mach(double mach, const std::string& where) {
  if (!std::isfinite(mach) || mach < 0.0)
    throw InputError(where, 0, "Mach", "a number >= 0", fmt::format("{}", mach));
  if (std::abs(mach - 1.0) < 0.02)
    throw InputError(where, 0, "Mach",
                     "|M - 1| >= 0.02 (linearized potential flow has no transonic solution)",
                     fmt::format("{}", mach));
}

double default_cp_fraction(double mach) { return mach < 1.0 ? 0.85 : 0.95; }

std::vector<double> parse_control_settings(const std::vector<std::string>& settings,
                                           const std::vector<std::string>& names,
                                           const std::string& where) {
  std::vector<double> delta(names.size(), 0.0);
  for (const auto& s : settings) {
    const auto eq = s.find('=');
    if (eq == std::string::npos)
      throw InputError(where, 0, "control setting", "NAME=DEG", "'" + s + "'");
    const std::string name = s.substr(0, eq);
    double value = 0;
    try {
      std::size_t used = 0;
      value = std::stod(s.substr(eq + 1), &used);
      if (used != s.size() - eq - 1) throw std::invalid_argument("trailing characters");
    } catch (const std::exception&) {
      throw InputError(where, 0, "control " + name, "a deflection in degrees", "'" + s.substr(eq + 1) + "'");
    }
    std::size_t k = 0;
    while (k < names.size() && names[k] != name) ++k;
    if (k == names.size()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(where, 0, "control", "one of the geometry's controls (" +
                       (known.empty() ? std::string("none defined") : known) + ")", "'" + name + "'");
    }
    delta[k] = value * core::kRadPerDeg;
  }
  return delta;
}

aero::Reference reference_of(const AvlGeometry& g) {
  auto positive = [&](double v, const char* field) {
    if (!(v > 0.0)) throw InputError(g.file, 0, field, "a positive reference value", fmt::format("{}", v));
  };
  positive(g.sref, "Sref");
  positive(g.cref, "Cref");
  positive(g.bref, "Bref");
  aero::Reference r;
  r.sref = g.sref;
  r.cref = g.cref;
  r.bref = g.bref;
  r.point = Eigen::Vector3d(g.xyzref[0], g.xyzref[1], g.xyzref[2]);
  return r;
}

}  // namespace flexstab::config
