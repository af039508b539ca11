// Steps every geometry-reading command shares.
#include <iostream>
#include <set>

#include "drivers/commands.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"

namespace flexstab::drivers {

config::AvlGeometry load_geometry(const std::string& path, bool skip_bodies) {
  auto geo = config::read_avl(path, {skip_bodies});
  for (const auto& w : geo.warnings) std::cerr << "flexstab: warning: " << w << "\n";
  return geo;
}

double command_mach(double option, const config::AvlGeometry& geo) {
  const double mach = option >= 0 ? option : geo.mach;
  config::check_mach(mach, option >= 0 ? "--mach" : geo.file + ": Mach");
  return mach;
}

void print_paneling_notes(const geometry::PanelSet& ps) {
  static std::set<std::string> printed;  // a case builds its panels once per Mach number
  for (const auto& n : ps.paneling_notes)
    if (printed.insert(n).second) std::cerr << "flexstab: info: strip matching: " << n << "\n";
  for (const auto& w : ps.paneling_warnings)
    if (printed.insert(w).second) std::cerr << "flexstab: warning: " << w << "\n";
}

std::unique_ptr<geometry::PanelSet> case_panels(const config::CaseInput& c, double mach) {
  geometry::PanelingOptions popt;
  popt.refine = c.refine;
  popt.cp_chord_fraction = c.cp_chord_fraction.value_or(config::default_cp_fraction(mach));
  popt.strip_matching = c.strip_matching;
  auto ps = std::make_unique<geometry::PanelSet>(geometry::build_panels(c.geometry, popt));
  print_paneling_notes(*ps);
  try {
    aero::apply_incidence(*ps, c.corrections);
  } catch (const InputError& e) {
    throw InputError(c.file, 0, "case.corrections.incidence", "surfaces of the geometry", e.what());
  }
  return ps;
}

std::unique_ptr<analysis::RigidAerodynamics> case_aerodynamics(const config::CaseInput& c, const geometry::PanelSet& ps,
                                                               const aero::Reference& ref, double mach,
                                                               const aero::AicOptions& opt) {
  std::unique_ptr<analysis::RigidAerodynamics> a;
  try {
    a = std::make_unique<analysis::RigidAerodynamics>(ps, ref, mach, c.geometry.cdp, opt, c.corrections, c.forces);
  } catch (const InputError& e) {
    if (e.file() != "corrections") throw;
    throw InputError(c.file, 0, "case.corrections", "corrections that fit the paneling", e.what());
  }
  try {
    a->set_increments(c.increments);
  } catch (const std::invalid_argument& e) {
    throw InputError(c.file, 0, std::string("case.corrections.coefficients.") + e.what(),
                     "a coefficient (CL CD CY Cl Cm Cn) or a derivative OUT_IN (e.g. Cm_alpha, CL_elevator)",
                     std::string("'") + e.what() + "'");
  }
  return a;
}

}  // namespace flexstab::drivers
