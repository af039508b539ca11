#include "flexstab/config/nastran_trim.hpp"

#include <cmath>
#include <set>

#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"

namespace flexstab::config {

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}
}  // namespace

ConditionInput nastran_trim_condition(const structure::BulkAero& aero, int id, const std::string& source,
                                      const core::UnitSystem& u) {
  const auto it = aero.trims.find(id);
  if (it == aero.trims.end()) {
    std::vector<std::string> ids;
    for (const auto& [k, t] : aero.trims) ids.push_back(std::to_string(k));
    throw InputError(source, 0, "TRIM " + std::to_string(id), "a TRIM entry with that id (the deck has: " + join(ids) + ")",
                     "none");
  }
  const structure::BulkTrim& t = it->second;
  const std::string who = "TRIM " + std::to_string(id);
  auto fail = [&](const std::string& field, const std::string& expected, const std::string& found) {
    throw InputError(source, t.line, who + " " + field, expected, found);
  };
  std::set<std::string> controls;
  for (const auto& s : aero.aesurf) controls.insert(s.label);
  // Free: every trim variable of the deck the TRIM does not fix (QRG TRIM remark).
  std::set<std::string> fixed;
  for (const auto& [label, v] : t.fixed) fixed.insert(label);
  std::vector<std::string> free_vars;
  for (const auto& [label, line] : aero.aestat)
    if (!fixed.count(label)) free_vars.push_back(label);
  for (const auto& s : aero.aesurf)
    if (!fixed.count(s.label)) free_vars.push_back(s.label);
  const int equations = aero.suport_components > 0 ? aero.suport_components : 2;
  if (static_cast<int>(free_vars.size()) != equations)
    fail("trim variables",
         "as many free trim variables as equations, " + std::to_string(equations) +
             (aero.suport_components > 0 ? " (the SUPORT degrees of freedom, line " + std::to_string(aero.suport_line) + ")"
                                         : " (no SUPORT: the lift and pitching-moment equations)"),
         std::to_string(free_vars.size()) + " free: " + join(free_vars));
  ConditionInput ci;
  ci.name = "TRIM " + std::to_string(id);
  ci.line = t.line;
  ci.mach = t.mach;
  ci.dynamic_pressure = t.q * u.pressure();
  TrimInput tr;
  tr.line = t.line;
  bool alpha_free = false;
  for (const auto& v : free_vars) {
    if (v == "ANGLEA") {
      alpha_free = true;
    } else if (controls.count(v) && tr.pitch_control.empty()) {
      tr.pitch_control = v;
    } else {
      fail("free " + v,
           "ANGLEA and at most one control free (flexstab maps the symmetric trim: angle of attack and pitch control at "
           "a given load factor)",
           "free: " + join(free_vars));
    }
  }
  if (!alpha_free) fail("ANGLEA", "ANGLEA free (the angle of attack is what the trim finds)", "fixed");
  const Eigen::Matrix3d& R = aero.aeros ? aero.aeros->reference_axes : Eigen::Matrix3d::Identity();
  std::optional<double> urdd3;
  for (const auto& [label, v] : t.fixed) {
    if (controls.count(label)) {
      ci.controls_deg.emplace_back(label, v / core::kRadPerDeg);
    } else if (label == "URDD3") {
      urdd3 = v;
    } else if (label == "PITCH") {
      // PITCH is about RCSID's y: the same nose-up sense as flexstab's q when that y is the
      // basic y (RCSID basic, or turned 180 deg about y: x forward, z down).
      if (v != 0.0 && !(R.row(1).transpose() - Eigen::Vector3d::UnitY()).isZero(1e-9))
        fail("PITCH", "an RCSID whose y axis is the basic y (the pitch rate's sense)", "another frame");
      tr.qhat = v;
    } else if (v != 0.0) {
      fail(label,
           "0 (flexstab maps symmetric, steady TRIMs; a lateral trim is `trim: {roll_control, yaw_control}` in the case)",
           std::to_string(v));
    }
  }
  if (!tr.qhat) tr.qhat = 0.0;  // PITCH not a trim variable of the deck: no pitch rate
  if (!urdd3) fail("URDD3", "URDD3 fixed (the load factor)", "not given");
  const double zz = R.row(2).dot(Eigen::Vector3d::UnitZ());
  if (std::abs(std::abs(zz) - 1.0) > 1e-9)
    fail("URDD3", "an RCSID whose z axis is the basic +z or -z (the load factor's direction)", "a tilted frame");
  const double g = 9.80665 / u.length;  // deck length units per s^2
  tr.load_factor = zz * *urdd3 / (aero.aunits * g);
  if (!std::isfinite(tr.load_factor)) fail("URDD3", "a finite acceleration", std::to_string(*urdd3));
  ci.trim = tr;
  return ci;
}

}  // namespace flexstab::config
