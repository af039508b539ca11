#include "flexstab/io/case_results.hpp"

#include "flexstab/io/residual_elastic_report.hpp"


#include "flexstab/io/hdf5_file.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/core/version.hpp"

namespace flexstab::io {

void write_case_results(H5Group& f, const std::string& title, const std::string& case_file,
                        const geometry::PanelSet& ps, const std::vector<ConditionResult>& results) {
  f.attribute("title", title);
  f.attribute("case_file", case_file);
  f.attribute("flexstab_version", core::program_version());
  {
    auto g = f.group("geometry");
    auto p = g.group("panels");
    p.write("xa", ps.xa); p.write("ya", ps.ya); p.write("za", ps.za); p.write("ca", ps.ca);
    p.write("xb", ps.xb); p.write("yb", ps.yb); p.write("zb", ps.zb); p.write("cb", ps.cb);
    p.write("control_point_x", ps.cpx); p.write("control_point_y", ps.cpy); p.write("control_point_z", ps.cpz);
    p.write("normal_x", ps.nx); p.write("normal_y", ps.ny); p.write("normal_z", ps.nz);
    p.write("area", ps.area);
    p.write("strip", ps.strip);
    p.write("mirror", ps.mirror);
    std::vector<std::string> names;
    for (const auto& s : ps.surfaces) names.push_back(s.name);
    g.write_strings("surface_names", names);
    std::vector<int> strip_surface;
    for (const auto& s : ps.strips) strip_surface.push_back(s.surface);
    g.write("strip_surface", strip_surface);
    g.write_strings("control_names", ps.control_names);
  }
  {
    auto conds = f.group("conditions");
    const double deg = core::kDegPerRad;
    for (const auto& r : results) {
      auto g = conds.group(r.name);
      if (!r.fingerprint.empty()) g.attribute("input_fingerprint", r.fingerprint);
      const auto& fc = r.stability.condition;
      g.attribute("mach", r.mach);
      g.attribute("alpha_deg", fc.alpha * deg);
      g.attribute("beta_deg", fc.beta * deg);
      g.attribute("phat", fc.phat);
      g.attribute("qhat", fc.qhat);
      g.attribute("rhat", fc.rhat);
      std::vector<double> delta_deg;
      for (double d : fc.delta) delta_deg.push_back(d * deg);
      g.write("control_deflection_deg", delta_deg);
      g.write("dcp", std::vector<double>(r.dcp.data(), r.dcp.data() + r.dcp.size()));
      if (r.panels) {
        g.write("control_point_x", r.panels->cpx);
        g.write("control_point_y", r.panels->cpy);
        g.write("control_point_z", r.panels->cpz);
      }
      auto s = g.group("span_load");
      s.write("surface", r.span.surface);
      s.write("y", r.span.y);
      s.write("z", r.span.z);
      s.write("chord", r.span.chord);
      s.write("ccl_over_cref", r.span.ccl_over_cref);
      s.write("cl", r.span.cl);
      auto c = g.group("coefficients");
      const auto& k = r.stability.coefficients;
      c.attribute("CL", k.CL); c.attribute("CD", k.CD); c.attribute("CDi", k.CDi); c.attribute("CY", k.CY);
      c.attribute("Cl", k.Cl); c.attribute("Cm", k.Cm); c.attribute("Cn", k.Cn);
      if (k.CDv != 0.0) c.attribute("CDv", k.CDv);  // profile drag of the CDCL strips
      c.attribute("CL0", r.stability.at_zero.CL); c.attribute("Cm0", r.stability.at_zero.Cm);
      if (r.stability.x_np) c.attribute("x_np", *r.stability.x_np);
      auto d = g.group("derivatives");
      d.write("value", r.stability.derivatives.value);
      d.write_strings("outputs", {"CL", "CD", "CY", "Cl", "Cm", "Cn"});
      d.write_strings("inputs", r.stability.derivatives.inputs);
      d.attribute("units", "per radian; rates p b/2V, q c/2V, r b/2V; stability axes");
      if (r.stability.rate_derivatives) {
        // Seed Table 4 (aero/rate_influence.hpp).
        auto rd = g.group("rate_derivatives");
        rd.write("value", r.stability.rate_derivatives->value);
        rd.write_strings("outputs", {"CL", "CD", "CY", "Cl", "Cm", "Cn"});
        rd.write_strings("inputs", r.stability.rate_derivatives->inputs);
        rd.attribute("units",
                     "per alpha-dot c/2V, beta-dot b/2V, p-dot b^2/4V^2, q-dot c^2/4V^2, r-dot b^2/4V^2, control rate "
                     "c/2V; stability axes; pressure forces");
      }
      if (r.stability.speed_derivatives) {
        auto sd = g.group("speed_derivatives");
        sd.write("value", r.stability.speed_derivatives->value);
        sd.write_strings("outputs", {"CL", "CD", "CY", "Cl", "Cm", "Cn"});
        sd.attribute("units", "per u/U0: M dC/dM at the condition (compressibility)");
      }
      if (!r.columns.empty()) {
        auto sd = g.group("sdss");
        sd.write("moment_reference", std::vector<double>(r.moment_reference.begin(), r.moment_reference.end()));
        sd.write("cg_reference", std::vector<double>(r.cg_reference.begin(), r.cg_reference.end()));
        for (const auto& col : r.columns) {
          auto cg = sd.group(col.name);
          const auto& cf = col.stability.condition;
          cg.attribute("trim", col.trimmed ? "option 1" : (col.trim ? "option 3 (given)" : "none"));
          cg.attribute("alpha_deg", cf.alpha * deg);
          cg.attribute("qhat", cf.qhat);
          std::vector<double> dd;
          for (double x : cf.delta) dd.push_back(x * deg);
          cg.write("control_deflection_deg", dd);
          const auto& k2 = col.stability.coefficients;
          cg.attribute("CL", k2.CL); cg.attribute("CD", k2.CD); cg.attribute("Cm", k2.Cm);
          if (col.trim) cg.attribute("thrust_N", col.trim->thrust);
          if (col.statics.static_margin) cg.attribute("static_margin", *col.statics.static_margin);
          if (col.statics.maneuver_margin) cg.attribute("maneuver_margin", *col.statics.maneuver_margin);
          if (col.statics.elevator_per_g) cg.attribute("elevator_per_g_deg", *col.statics.elevator_per_g * deg);
          // Derivatives and zero-angle terms about the moment reference (the condition's
          // moment_reference attribute), the coefficients above about the c.g.
          const auto& rep = col.reported();
          const auto& z = rep.at_zero;
          cg.attribute("CL0", z.CL); cg.attribute("CD0", z.CD); cg.attribute("CY0", z.CY);
          cg.attribute("Cl0", z.Cl); cg.attribute("Cm0", z.Cm); cg.attribute("Cn0", z.Cn);
          cg.write("derivatives", rep.derivatives.value);
          if (rep.rate_derivatives) cg.write("rate_derivatives", rep.rate_derivatives->value);
          if (rep.speed_derivatives) cg.write("speed_derivatives", rep.speed_derivatives->value);
          cg.write("dcp", std::vector<double>(col.dcp.data(), col.dcp.data() + col.dcp.size()));
          if (col.dynamics) {
            std::vector<double> re, im;
            std::vector<std::string> names;
            for (const auto* axis : {&col.dynamics->longitudinal, &col.dynamics->lateral})
              if (*axis)
                for (const auto& m : (*axis)->modes) {
                  names.push_back(m.name);
                  re.push_back(m.root.real());
                  im.push_back(m.root.imag());
                }
            cg.write_strings("mode_names", names);
            cg.write("root_real", re);
            cg.write("root_imag", im);
          }
        }
        if (r.residual_elastic) {
          auto re = sd.group("residual_elastic");
          write_residual_elastic(re, *r.residual_elastic);
        }
        if (r.deflection_free_free.size())
          sd.write("deflection_free_free", std::vector<double>(r.deflection_free_free.data(),
                                                               r.deflection_free_free.data() + r.deflection_free_free.size()));
        if (r.deflection_fixed_free.size())
          sd.write("deflection_fixed_free", std::vector<double>(r.deflection_fixed_free.data(),
                                                                r.deflection_fixed_free.data() + r.deflection_fixed_free.size()));
      }
    }
  }
}

void verify_case_results(const std::string& path, const std::vector<std::string>& condition_names,
                         bool with_structure) {
  auto f = H5File::open_read_only(path);
  if (!f.has("geometry") || !f.group("geometry").has("panels"))
    throw std::runtime_error("no /geometry/panels in " + path);
  if (!f.has("conditions")) throw std::runtime_error("no /conditions in " + path);
  auto conds = f.group("conditions");
  for (const auto& name : condition_names)
    if (!conds.has(name)) throw std::runtime_error("no /conditions/" + name + " in " + path);
  if (with_structure && !f.has("structure")) throw std::runtime_error("no /structure in " + path);
}

}  // namespace flexstab::io
