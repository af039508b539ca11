#include "flexstab/config/derivative_input.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>

#include "flexstab/core/atmosphere.hpp"
#include "flexstab/config/inertia_check.hpp"
#include "flexstab/config/yaml_node.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"

namespace flexstab::config {

namespace {

const std::vector<std::string> kLongRequired{"CL", "CD", "CL_alpha", "CD_alpha", "Cm_alpha", "Cm_q"};
const std::vector<std::string> kLongOptional{"CL_q", "CD_q", "CL_u", "CD_u", "Cm_u", "CL_alphadot", "Cm_alphadot"};
const std::vector<std::string> kLatRequired{"CY_beta", "Cl_beta", "Cn_beta", "Cl_p", "Cn_p", "Cl_r", "Cn_r"};
const std::vector<std::string> kLatOptional{"CY_p", "CY_r"};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

core::UnitSystem read_units(const Node& top) {
  if (!top.has("units")) top["units"].fail("units: SI or ft-slug (stated in the file)", "nothing");
  const Node u = top["units"];
  const std::string s = u.text();
  if (s != "SI" && s != "ft-slug") u.fail("SI or ft-slug", u.found());
  return core::unit_system(s);
}

}  // namespace

const std::vector<std::string>& derivative_names() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = kLongRequired;
    v.insert(v.end(), kLongOptional.begin(), kLongOptional.end());
    v.insert(v.end(), kLatRequired.begin(), kLatRequired.end());
    v.insert(v.end(), kLatOptional.begin(), kLatOptional.end());
    return v;
  }();
  return all;
}

DerivativeSetInput read_derivative_set(const std::string& path) {
  const YAML::Node root = load_yaml(path);
  DerivativeSetInput out;
  out.file = path;
  const Node top{out.file, root, "derivatives_file", 1, 0};
  top.only({"title", "units", "angles", "reference", "mass", "flight", "derivatives"});
  out.title = top.has("title") ? top["title"].text() : "";
  const core::UnitSystem u = read_units(top);
  out.units = top["units"].text();
  if (top.has("angles")) {
    const Node a = top["angles"];
    const std::string s = a.text();
    if (s != "rad" && s != "deg") a.fail("rad or deg", a.found());
    out.angles_in_degrees = s == "deg";
  }
  auto& in = out.input;

  // Reference geometry.
  const Node ref = top["reference"];
  ref.only({"S", "c", "b"});
  in.geometry.S = ref["S"].positive() * u.length * u.length;
  in.geometry.c = ref["c"].positive() * u.length;
  in.geometry.b = ref["b"].positive() * u.length;

  // Flight condition (gravity first: a weight needs it).
  const Node fl = top["flight"];
  fl.only({"altitude", "density", "speed_of_sound", "mach", "tas", "eas", "flight_path_deg", "g"});
  in.flight.g = fl.has("g") ? fl["g"].positive() * u.length : core::us1976::g0;
  const std::string air = fl.one_of({"altitude", "density"});
  if (air == "altitude") {
    const Node h = fl["altitude"];
    const double z = h.number() * u.length;
    if (z < core::us1976::z_min || z > core::us1976::z_max)
      h.fail(fmt::format("a geometric altitude from {} to {} {} (U.S. Standard Atmosphere 1976)",
                         core::us1976::z_min / u.length, core::us1976::z_max / u.length,
                         out.units == "SI" ? "m" : "ft"),
             h.found());
    if (fl.has("speed_of_sound"))
      fl["speed_of_sound"].fail("no speed of sound with an altitude (the atmosphere gives it)", fl["speed_of_sound"].found());
    const auto atm = core::standard_atmosphere(z);
    out.altitude = z;
    in.flight.rho = atm.density;
    out.speed_of_sound = atm.speed_of_sound;
  } else {
    in.flight.rho = fl["density"].positive() * u.density();
    if (fl.has("speed_of_sound")) out.speed_of_sound = fl["speed_of_sound"].positive() * u.length;
  }
  const std::string speed = fl.one_of({"mach", "tas", "eas"});
  const double sigma = in.flight.rho / core::us1976::rho0;
  if (speed == "mach") {
    const Node m = fl["mach"];
    const double mach = m.positive();
    if (!out.speed_of_sound)
      fl["speed_of_sound"].fail("a positive speed of sound (needed with mach and density)", "nothing");
    out.mach = mach;
    in.flight.V = mach * *out.speed_of_sound;
  } else if (speed == "tas") {
    in.flight.V = fl["tas"].positive() * u.length;
  } else {
    in.flight.V = fl["eas"].positive() * u.length / std::sqrt(sigma);  // V = V_e / sqrt(sigma)
  }
  if (!out.mach && out.speed_of_sound) out.mach = in.flight.V / *out.speed_of_sound;
  out.true_airspeed = in.flight.V;
  out.equivalent_airspeed = in.flight.V * std::sqrt(sigma);
  out.dynamic_pressure = 0.5 * in.flight.rho * in.flight.V * in.flight.V;
  if (fl.has("flight_path_deg")) {
    const Node gm = fl["flight_path_deg"];
    const double deg = gm.number();
    if (!(std::abs(deg) < 90)) gm.fail("a flight-path angle between -90 and 90 deg", gm.found());
    in.flight.gamma = deg * core::kRadPerDeg;
  }

  // Mass and inertias.
  const Node ms = top["mass"];
  ms.only({"mass", "weight", "Ixx", "Iyy", "Izz", "Ixz", "axes", "alpha_body_deg"});
  if (ms.one_of({"mass", "weight"}) == "mass")
    in.mass.mass = ms["mass"].positive() * u.mass;
  else
    in.mass.mass = ms["weight"].positive() * u.force / in.flight.g;
  in.mass.Ixx = ms["Ixx"].positive() * u.inertia();
  in.mass.Iyy = ms["Iyy"].positive() * u.inertia();
  in.mass.Izz = ms["Izz"].positive() * u.inertia();
  in.mass.Ixz = ms.has("Ixz") ? ms["Ixz"].number() * u.inertia() : 0.0;
  if (!(in.mass.Ixx * in.mass.Izz > in.mass.Ixz * in.mass.Ixz))
    ms["Ixz"].fail("|Ixz| < sqrt(Ixx Izz) (a positive-definite inertia)", ms["Ixz"].found());
  {
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    J(0, 0) = in.mass.Ixx, J(1, 1) = in.mass.Iyy, J(2, 2) = in.mass.Izz;
    J(0, 2) = J(2, 0) = -in.mass.Ixz;
    check_inertia(ms, J);
  }
  const std::string axes = ms.has("axes") ? ms["axes"].text() : "stability";
  if (axes != "stability" && axes != "body") ms["axes"].fail("stability or body", ms["axes"].found());
  if (axes == "body") {
    if (!ms.has("alpha_body_deg"))
      ms["alpha_body_deg"].fail("the angle of the body x axis above the velocity, deg (with axes: body)", "nothing");
    in.mass = analysis::to_stability_axes(in.mass, ms["alpha_body_deg"].number() * core::kRadPerDeg);
  } else if (ms.has("alpha_body_deg")) {
    ms["alpha_body_deg"].fail("no alpha_body_deg with stability-axis inertias", ms["alpha_body_deg"].found());
  }

  // Derivatives by name; per radian unless `angles: deg` (then those with respect to alpha
  // and beta are per degree; rate and speed derivatives are per non-dimensional rate).
  const Node dv = top["derivatives"];
  dv.mapping();
  std::set<std::string> given;
  const double per_rad = out.angles_in_degrees ? core::kDegPerRad : 1.0;
  auto angle_derivative = [](const std::string& n) {
    return n.ends_with("_alpha") || n.ends_with("_beta");
  };
  for (const auto& kv : dv.node) {
    const std::string k = kv.first.Scalar();
    const auto& names = derivative_names();
    if (std::find(names.begin(), names.end(), k) == names.end())
      throw InputError(out.file, kv.first.Mark().line + 1, dv.path + "." + k, "a derivative name, one of: " + join(names),
                       "unknown derivative '" + k + "'");
    const double v = dv[k].number() * (angle_derivative(k) ? per_rad : 1.0);
    given.insert(k);
    out.derivatives.emplace_back(k, v);
  }
  auto value = [&](const std::string& n) {
    for (const auto& [k, v] : out.derivatives)
      if (k == n) return std::optional<double>(v);
    return std::optional<double>();
  };
  auto any_of = [&](const std::vector<std::string>& a, const std::vector<std::string>& b) {
    for (const auto* l : {&a, &b})
      for (const auto& n : *l)
        if (given.count(n)) return true;
    return false;
  };
  auto require_all = [&](const std::vector<std::string>& req, const char* set) {
    for (const auto& n : req)
      if (!given.count(n))
        dv[n].fail(fmt::format("a number (required in the {} set: {})", set, join(req)), "nothing");
  };
  if (any_of(kLongRequired, kLongOptional)) {
    require_all(kLongRequired, "longitudinal");
    analysis::LongitudinalDerivatives d;
    d.CL = *value("CL");
    d.CD = *value("CD");
    d.CL_alpha = *value("CL_alpha");
    d.CD_alpha = *value("CD_alpha");
    d.Cm_alpha = *value("Cm_alpha");
    d.Cm_q = *value("Cm_q");
    d.CL_q = value("CL_q");
    d.CD_q = value("CD_q");
    d.CL_u = value("CL_u");
    d.CD_u = value("CD_u");
    d.Cm_u = value("Cm_u");
    d.CL_alphadot = value("CL_alphadot");
    d.Cm_alphadot = value("Cm_alphadot");
    in.longitudinal = d;
    // The reference flight is steady: CL = W cos(gamma) / (q S). A set whose CL is far from
    // it describes another flight than the stated weight and speed (a warning, not an error:
    // thrust lift or a manoeuvre may be meant).
    const double cw = in.mass.mass * in.flight.g * std::cos(in.flight.gamma) / (out.dynamic_pressure * in.geometry.S);
    if (std::abs(d.CL - cw) > kSteadyLiftTolerance * cw)
      out.warnings.push_back(fmt::format(
          "{}:{}: derivatives.CL: CL {:.4g} is {:+.0f}% from W cos(gamma) / (q S) = {:.4g} (more than {:.0f}%): the "
          "set does not describe steady flight at the stated weight and speed",
          out.file, dv["CL"].line(), d.CL, 100.0 * (d.CL / cw - 1.0), cw, 100.0 * kSteadyLiftTolerance));
  }
  if (any_of(kLatRequired, kLatOptional)) {
    require_all(kLatRequired, "lateral");
    analysis::LateralDerivatives d;
    d.CY_beta = *value("CY_beta");
    d.Cl_beta = *value("Cl_beta");
    d.Cn_beta = *value("Cn_beta");
    d.CY_p = value("CY_p").value_or(0.0);
    d.Cl_p = *value("Cl_p");
    d.Cn_p = *value("Cn_p");
    d.CY_r = value("CY_r").value_or(0.0);
    d.Cl_r = *value("Cl_r");
    d.Cn_r = *value("Cn_r");
    std::vector<std::string> absent;
    for (const auto& n : kLatOptional)
      if (!given.count(n)) absent.push_back(n);
    if (!absent.empty()) out.notes.push_back(fmt::format("{} absent: taken as 0", join(absent)));
    in.lateral = d;
  }
  if (!in.longitudinal && !in.lateral)
    dv.fail("the longitudinal set (" + join(kLongRequired) + ") or the lateral set (" + join(kLatRequired) + ")",
            "no derivatives");
  return out;
}

}  // namespace flexstab::config
