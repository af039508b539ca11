// flexstab aero GEOMETRY.avl --mach M --alpha DEG [...]: rigid coefficients and derivatives.
#include <iostream>
#include <numbers>

#include "drivers/commands.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/io/derivative_report.hpp"

namespace flexstab::drivers {

namespace {
struct AeroArgs {
  std::string geometry;
  double mach = -1, alpha = 0, beta = 0, p = 0, q = 0, r = 0;
  std::vector<std::string> controls;
  bool json = false, full_span = false, skip_bodies = false, linear_forces = false;
  double refine = 1.0, cp_fraction = -1;
};
}  // namespace

void add_aero_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<AeroArgs>();
  auto* cmd = app.add_subcommand("aero", "rigid aerodynamics of an AVL geometry: coefficients, "
                                         "stability and control derivatives, neutral point");
  cmd->add_option("geometry", args->geometry, "AVL geometry file (.avl)")->required();
  cmd->add_option("--mach", args->mach, "Mach number (default: the file's)");
  cmd->add_option("--alpha", args->alpha, "angle of attack, deg");
  cmd->add_option("--beta", args->beta, "sideslip angle, deg");
  cmd->add_option("--p", args->p, "roll rate p b/2V (stability axes)");
  cmd->add_option("--q", args->q, "pitch rate q c/2V");
  cmd->add_option("--r", args->r, "yaw rate r b/2V (stability axes)");
  cmd->add_option("--control", args->controls, "control deflection NAME=DEG (repeatable)");
  cmd->add_option("--refine", args->refine, "multiply every Nchord and Nspan by this factor");
  cmd->add_option("--cp-fraction", args->cp_fraction, "control-point chord fraction of each panel");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->add_flag("--full-span", args->full_span, "solve the whole span (no symmetry split)");
  cmd->add_flag("--skip-bodies", args->skip_bodies, "skip BODY blocks with a warning");
  cmd->add_flag("--linear-forces", args->linear_forces,
                "FLEXSTAB's linear pressure-times-normal forces instead of the vortex (Kutta-Joukowski) forces");
  cmd->callback([&action, args] {
    action = [args]() {
      const auto geo = load_geometry(args->geometry, args->skip_bodies);
      const double mach = command_mach(args->mach, geo);
      geometry::PanelingOptions popt;
      popt.refine = args->refine;
      popt.cp_chord_fraction = args->cp_fraction > 0 ? args->cp_fraction : config::default_cp_fraction(mach);
      const auto panels = geometry::build_panels(geo, popt);
      const aero::Reference ref = config::reference_of(geo);
      aero::AicOptions aopt;
      aopt.symmetry = args->full_span ? aero::SymmetryMode::Full : aero::SymmetryMode::Automatic;
      const analysis::RigidAerodynamics aero(panels, ref, mach, geo.cdp, aopt, {},
                                            args->linear_forces ? aero::ForceModel::linear : aero::ForceModel::vortex);
      const double deg = std::numbers::pi / 180.0;
      analysis::FlightCondition fc{args->alpha * deg, args->beta * deg, args->p, args->q, args->r, {}};
      fc.delta = config::parse_control_settings(args->controls, panels.control_names, "--control");
      const auto result = aero.analyse(fc);
      io::RunInfo info{geo.file, geo.title, mach, panels.size(), aero.aic().system_sizes(),
                       aero.aic().uses_symmetry()};
      if (args->json)
        std::cout << io::stability_json(result, aero, info).dump(2) << "\n";
      else
        std::cout << io::stability_table(result, aero, info);
      return 0;
    };
  });
}

}  // namespace flexstab::drivers
