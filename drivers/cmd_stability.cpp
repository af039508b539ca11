// flexstab stability DERIVS.yaml [--json FILE]: controls-fixed dynamic stability of a
// user-supplied derivative set, printed in the layout of the seed's Table 8 (one column per
// mode: period, times and cycles to half or double, |phi/beta| and phase), with the other
// characteristics FLEXSTAB lists (frequencies, damping, log decrement, modal coupling).
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "drivers/commands.hpp"
#include "flexstab/analysis/dynamic_stability.hpp"
#include "flexstab/config/derivative_input.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/io/atomic_file.hpp"

namespace flexstab::drivers {

namespace {

using analysis::AxisDynamics;
using analysis::ModeCharacteristics;

std::string root_text(std::complex<double> l, bool pair) {
  if (!pair) return fmt::format("{:.6g}", l.real());
  return fmt::format("{:.6g} +/- {:.6g}i", l.real(), std::abs(l.imag()));
}

std::string opt(const std::optional<double>& v, const char* f = "{:.4g}") {
  return v ? fmt::format(fmt::runtime(f), *v) : std::string("-");
}

std::string half_or_double(const ModeCharacteristics& m, const std::optional<double>& v, const char* half,
                           const char* dbl) {
  if (m.neutral) return "neutral";
  if (!v) return "-";
  return fmt::format("{} = {:.4g}", m.growing ? dbl : half, *v);
}

const analysis::ModalComponent* component(const ModeCharacteristics& m, const std::string& s) {
  for (const auto& c : m.coupling)
    if (c.state == s) return &c;
  return nullptr;
}

/// One table, one column per mode, one row per characteristic.
std::string axis_table(const char* title, const AxisDynamics& ax, bool lateral) {
  std::ostringstream o;
  o << title << "\n";
  o << "  roots (1/s):";
  for (const auto& l : ax.roots) o << fmt::format("  {:.6g}{:+.6g}i", l.real(), l.imag());
  o << "\n";
  std::vector<std::pair<std::string, std::vector<std::string>>> rows;
  auto row = [&](const std::string& label, auto f) {
    std::vector<std::string> cells;
    for (const auto& m : ax.modes) cells.push_back(f(m));
    rows.emplace_back(label, cells);
  };
  row("", [](const ModeCharacteristics& m) { return m.name; });
  row("root (1/s)", [](const ModeCharacteristics& m) { return root_text(m.root, m.oscillatory); });
  row("Period (sec)", [](const ModeCharacteristics& m) { return opt(m.period); });
  row("T1/2 or T2* (sec)", [](const ModeCharacteristics& m) { return half_or_double(m, m.time_half_or_double, "T1/2", "T2"); });
  row("C1/2 or C2* (cycles)", [](const ModeCharacteristics& m) {
    return m.cycles_half_or_double ? half_or_double(m, m.cycles_half_or_double, "C1/2", "C2") : std::string("-");
  });
  row("T1/10 or T10* (sec)", [](const ModeCharacteristics& m) {
    return half_or_double(m, m.time_tenth_or_tenfold, "T1/10", "T10");
  });
  row("undamped nat. freq. (rad/s)", [](const ModeCharacteristics& m) { return opt(m.omega_n); });
  row("damping ratio", [](const ModeCharacteristics& m) { return opt(m.zeta); });
  row("damped freq. (rad/s)", [](const ModeCharacteristics& m) { return opt(m.omega_d); });
  row("frequency (Hz)", [](const ModeCharacteristics& m) { return opt(m.frequency_hz); });
  row("log decrement", [](const ModeCharacteristics& m) { return opt(m.log_decrement); });
  row("ratio of successive maxima", [](const ModeCharacteristics& m) { return opt(m.successive_maxima_ratio); });
  row("time constant (sec)", [](const ModeCharacteristics& m) { return opt(m.time_constant); });
  if (lateral) {
    row("|phi/beta|", [](const ModeCharacteristics& m) {
      const auto* c = component(m, "phi");
      return m.reference_state == "beta" && c ? fmt::format("{:.4g}", c->amplitude) : std::string("-");
    });
    row("phase angle (deg)", [](const ModeCharacteristics& m) {
      const auto* c = component(m, "phi");
      return m.reference_state == "beta" && c ? fmt::format("{:.2f}", c->phase_deg) : std::string("-");
    });
  }
  std::size_t w0 = 0, w = 12;
  for (const auto& [label, cells] : rows) {
    w0 = std::max(w0, label.size());
    for (const auto& c : cells) w = std::max(w, c.size());
  }
  for (const auto& [label, cells] : rows) {
    o << "  " << fmt::format("{:<{}}", label, w0);
    for (const auto& c : cells) o << "  " << fmt::format("{:>{}}", c, w);
    o << "\n";
  }
  o << "  modal coupling (amplitude ratio and phase, deg, relative to the reference state):\n";
  for (const auto& m : ax.modes) {
    o << fmt::format("    {:<22} ref {:<6}", m.name, m.reference_state);
    for (const auto& c : m.coupling) o << fmt::format("  {} {:.4g} @ {:.1f}", c.state, c.amplitude, c.phase_deg);
    o << "\n";
  }
  return o.str();
}

std::string report(const config::DerivativeSetInput& d, const analysis::DynamicStabilityResult& r) {
  const auto& in = d.input;
  std::ostringstream o;
  o << "flexstab stability: " << (d.title.empty() ? d.file : d.title) << "\n";
  o << "  derivative set " << d.file << " (units " << d.units << " in the file; SI below; derivatives per rad,"
    << " rates p b/2V, q c/2V, r b/2V, alpha-dot c/2V, speed per u/U0)\n";
  o << "  controls fixed, stability axes, constant thrust along x\n\n";
  o << "Reference flight\n";
  if (d.altitude) o << fmt::format("  altitude {:.1f} m (U.S. Standard Atmosphere 1976)\n", *d.altitude);
  o << fmt::format("  density {:.6g} kg/m^3", in.flight.rho);
  if (d.speed_of_sound) o << fmt::format(", speed of sound {:.6g} m/s", *d.speed_of_sound);
  o << "\n";
  o << fmt::format("  V = {:.6g} m/s TAS, {:.6g} m/s EAS", d.true_airspeed, d.equivalent_airspeed);
  if (d.mach) o << fmt::format(", M = {:.4g}", *d.mach);
  o << fmt::format(", q = {:.6g} Pa, flight-path angle {:.3f} deg, g = {:.6g} m/s^2\n", d.dynamic_pressure,
                   in.flight.gamma * 180 / std::numbers::pi, in.flight.g);
  o << fmt::format("  S = {:.6g} m^2, c = {:.6g} m, b = {:.6g} m\n", in.geometry.S, in.geometry.c, in.geometry.b);
  o << fmt::format("  mass {:.6g} kg, Ixx {:.6g}, Iyy {:.6g}, Izz {:.6g}, Ixz {:.6g} kg m^2 (stability axes)\n",
                   in.mass.mass, in.mass.Ixx, in.mass.Iyy, in.mass.Izz, in.mass.Ixz);
  o << fmt::format("  C_W = W/(q S) = {:.4f}", r.weight_coefficient);
  if (r.longitudinal) o << fmt::format(", mu_c = 2m/(rho S c) = {:.4g}", r.mu_longitudinal);
  if (r.lateral) o << fmt::format(", mu_b = 2m/(rho S b) = {:.4g}", r.mu_lateral);
  o << "\n\nDerivatives as given (per rad)\n";
  int k = 0;
  for (const auto& [name, v] : d.derivatives)
    o << fmt::format("  {:<12} {:>11.5g}{}", name, v, (++k % 4 == 0) ? "\n" : "");
  if (k % 4 != 0) o << "\n";
  std::vector<std::string> notes = d.notes;
  notes.insert(notes.end(), r.notes.begin(), r.notes.end());
  if (!notes.empty()) {
    o << "\nNotes\n";
    for (const auto& n : notes) o << "  " << n << "\n";
  }
  o << "\n";
  if (r.longitudinal)
    o << axis_table("LONGITUDINAL DYNAMIC CHARACTERISTICS (state u, w, q, theta)", *r.longitudinal, false) << "\n";
  if (r.lateral)
    o << axis_table("LATERAL-DIRECTIONAL DYNAMIC CHARACTERISTICS (state beta, p, r, phi)", *r.lateral, true) << "\n";
  o << "* T2, C2, T10: time or cycles to double or tenfold amplitude (unstable mode).\n";
  return o.str();
}

nlohmann::json mode_json(const ModeCharacteristics& m) {
  nlohmann::json j;
  j["name"] = m.name;
  j["root"] = {{"re", m.root.real()}, {"im", m.root.imag()}};
  j["oscillatory"] = m.oscillatory;
  j["growing"] = m.growing;
  j["neutral"] = m.neutral;
  auto put = [&](const char* key, const std::optional<double>& v) {
    if (v) j[key] = *v;
  };
  put("omega_n", m.omega_n);
  put("zeta", m.zeta);
  put("omega_d", m.omega_d);
  put("frequency_hz", m.frequency_hz);
  put("period", m.period);
  put("time_half_or_double", m.time_half_or_double);
  put("time_tenth_or_tenfold", m.time_tenth_or_tenfold);
  put("cycles_half_or_double", m.cycles_half_or_double);
  put("log_decrement", m.log_decrement);
  put("successive_maxima_ratio", m.successive_maxima_ratio);
  put("time_constant", m.time_constant);
  j["reference_state"] = m.reference_state;
  j["coupling"] = nlohmann::json::array();
  for (const auto& c : m.coupling)
    j["coupling"].push_back({{"state", c.state}, {"amplitude", c.amplitude}, {"phase_deg", c.phase_deg}});
  return j;
}

nlohmann::json axis_json(const AxisDynamics& ax) {
  nlohmann::json j;
  j["states"] = ax.states;
  j["A"] = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) {
    nlohmann::json rowj = nlohmann::json::array();
    for (int k = 0; k < 4; ++k) rowj.push_back(ax.A(i, k));
    j["A"].push_back(rowj);
  }
  j["roots"] = nlohmann::json::array();
  for (const auto& l : ax.roots) j["roots"].push_back({{"re", l.real()}, {"im", l.imag()}});
  j["modes"] = nlohmann::json::array();
  for (const auto& m : ax.modes) j["modes"].push_back(mode_json(m));
  return j;
}

nlohmann::json result_json(const config::DerivativeSetInput& d, const analysis::DynamicStabilityResult& r) {
  const auto& in = d.input;
  nlohmann::json j;
  j["file"] = d.file;
  j["title"] = d.title;
  j["units"] = "SI (s, m, kg, rad); derivatives per rad";
  nlohmann::json f{{"density", in.flight.rho}, {"true_airspeed", d.true_airspeed},
                   {"equivalent_airspeed", d.equivalent_airspeed}, {"dynamic_pressure", d.dynamic_pressure},
                   {"flight_path_deg", in.flight.gamma * 180 / std::numbers::pi}, {"g", in.flight.g}};
  if (d.altitude) f["altitude"] = *d.altitude;
  if (d.mach) f["mach"] = *d.mach;
  if (d.speed_of_sound) f["speed_of_sound"] = *d.speed_of_sound;
  j["flight"] = f;
  j["reference"] = {{"S", in.geometry.S}, {"c", in.geometry.c}, {"b", in.geometry.b}};
  j["mass"] = {{"mass", in.mass.mass}, {"Ixx", in.mass.Ixx}, {"Iyy", in.mass.Iyy},
               {"Izz", in.mass.Izz}, {"Ixz", in.mass.Ixz}, {"axes", "stability"}};
  j["weight_coefficient"] = r.weight_coefficient;
  nlohmann::json dv = nlohmann::json::object();
  for (const auto& [name, v] : d.derivatives) dv[name] = v;
  j["derivatives"] = dv;
  std::vector<std::string> notes = d.notes;
  notes.insert(notes.end(), r.notes.begin(), r.notes.end());
  j["notes"] = notes;
  if (r.longitudinal) {
    j["longitudinal"] = axis_json(*r.longitudinal);
    j["longitudinal"]["mu"] = r.mu_longitudinal;
  }
  if (r.lateral) {
    j["lateral"] = axis_json(*r.lateral);
    j["lateral"]["mu"] = r.mu_lateral;
  }
  return j;
}

struct StabilityArgs {
  std::string file, json;
};

}  // namespace

void add_stability_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<StabilityArgs>();
  auto* cmd = app.add_subcommand("stability", "controls-fixed dynamic stability of a derivative set (YAML): "
                                              "roots and mode characteristics (FLEXSTAB Table 8)");
  cmd->add_option("derivatives", args->file, "derivative-set YAML file (docs/input.md)")->required();
  cmd->add_option("--json", args->json, "also write every number to this JSON file");
  cmd->callback([&action, args] {
    action = [args]() {
      const auto d = config::read_derivative_set(args->file);
      for (const auto& w : d.warnings) std::cerr << "flexstab: warning: " << w << "\n";
      const auto r = analysis::dynamic_stability(d.input);
      if (!args->json.empty()) {
        io::publish_text(args->json, result_json(d, r).dump(2) + "\n");
      }
      std::cout << report(d, r);
      return 0;
    };
  });
}

}  // namespace flexstab::drivers
