#include "flexstab/io/avl_report.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/io/finite_result.hpp"
#include "flexstab/geometry/panel_set.hpp"

namespace flexstab::io {

using core::kRadPerDeg;

namespace {



/// Fortran G12.5 as gfortran writes it: F editing with 5 significant digits and 4 trailing
/// blanks for 0.1 <= |x| < 1e5 (and for 0), else E12.5.
std::string g12_5(double x) {
  const double a = std::abs(x);
  if (a == 0.0) return fmt::format("{:8.4f}    ", 0.0);
  if (a >= 0.1 && a < 1e5) {
    const int int_digits = a < 1.0 ? 0 : static_cast<int>(std::floor(std::log10(a))) + 1;
    return fmt::format("{:8.{}f}    ", x, 5 - int_digits);
  }
  const int e = static_cast<int>(std::floor(std::log10(a))) + 1;
  return fmt::format("{:>12}", fmt::format("{}0.{:05d}E{:+03d}", x < 0 ? "-" : "",
                                           static_cast<int>(std::lround(a / std::pow(10.0, e) * 1e5)), e));
}

}  // namespace

std::string avl_stability_file(const analysis::StabilityResult& r, const analysis::CoefficientModel& aero,
                               const RunInfo& info) {
  const auto& ps = aero.panels();
  const auto& ref = aero.reference();
  const auto& c = r.coefficients;
  const auto& d = r.derivatives;
  const auto& fc = r.condition;
  const double ca = std::cos(fc.alpha), sa = std::sin(fc.alpha);
  const std::size_t m = ps.control_names.size();
  const bool subsonic = info.mach < 1.0;
  auto der = [&](const char* out, const std::string& in) { return finite(d.get(out, in), std::string(out) + "_" + in); };

  // Trefftz-plane drag and its control derivatives. CDff is a quadratic form in the unit
  // solutions' combination, which is linear in each deflection, so a central difference
  // with any step is exact; one radian keeps the rounding at that of CDff itself.
  const double cdff = subsonic ? finite(r.CDi_trefftz.value_or(0.0), "CDff") : finite(c.CDi, "CDi");
  std::vector<double> cdff_d(m, 0.0);
  for (std::size_t k = 0; k < m; ++k) {
    if (!subsonic) {
      cdff_d[k] = der("CD", ps.control_names[k]);
      continue;
    }
    analysis::FlightCondition up = fc, down = fc;
    if (up.delta.empty()) up.delta.assign(m, 0.0), down.delta.assign(m, 0.0);
    up.delta[k] += 1.0;
    down.delta[k] -= 1.0;
    cdff_d[k] = finite((aero.analyse(up).CDi_trefftz.value_or(0.0) - aero.analyse(down).CDi_trefftz.value_or(0.0)) / 2.0,
                       "CDff_" + ps.control_names[k]);
  }
  // Span efficiency as AVL's SPANEF = (CLff^2 + CYff^2) / (pi A CDff), with the near-field
  // CL and CY; AVL prints 0 where there is no drag to divide by.
  const double aspect = ref.bref * ref.bref / ref.sref;
  const double lift2 = c.CL * c.CL + c.CY * c.CY;
  const bool has_e = cdff > 1e-12 * std::max(lift2, 1e-300) && cdff > 0.0;
  const double e = has_e ? lift2 / (std::numbers::pi * aspect * cdff) : 0.0;
  auto e_d = [&](std::size_t k) {
    if (!has_e) return 0.0;
    const std::string& n = ps.control_names[k];
    const double dl2 = 2.0 * (c.CL * der("CL", n) + c.CY * der("CY", n));
    return (dl2 * cdff - lift2 * cdff_d[k]) / (std::numbers::pi * aspect * cdff * cdff);
  };

  std::string s;
  // flexstab's header: what this layout is and how its numbers relate to flexstab's own.
  s += "# flexstab: AVL-compatible layout of AVL 3.32's stability-derivative file (OPER command ST).\n";
  s += "# A compatibility layout, not AVL output: every number is flexstab's (Woodward constant-pressure\n";
  s += "# panels, linearized potential flow), converted to AVL's units and axes.\n";
  s += "# flexstab's own output (--format table or json): stability axes, x forward along the wind\n";
  s += "# projected on the symmetry plane, y right, z down; every derivative per radian, controls per\n";
  s += "# radian of deflection; rates p b/2V, q c/2V, r b/2V about the stability axes.\n";
  s += "# Here, as AVL: alpha, beta and rate derivatives per radian and per unit p'b/2V, qc/2V, r'b/2V\n";
  s += "# (unchanged); control derivatives PER DEGREE, their Cl and Cn about the body axes;\n";
  s += "# Cl', Cn' stability axes; Cltot, Cntot, CXtot, CZtot body axes (standard orientation).\n";
  s += fmt::format("# # Vortices: flexstab's panels. CDvis = CD - CDi = CDp + CDv (CDv: CDCL profile drag). {}\n",
                   subsonic ? "CDff, CDffd: flexstab's Trefftz-plane drag."
                            : "Supersonic: CDff, CDffd are the near-field drag CDi (no Trefftz plane).");
  s += "# e, ed = (CL^2 + CY^2)/(pi A CDff) with flexstab's near-field CL, CY (no CLff, CYff computed).\n";
  std::string controls;
  for (std::size_t k = 0; k < m; ++k) controls += fmt::format("{}d{} = {}", k ? ", " : "", k + 1, ps.control_names[k]);
  s += "# Controls in the order of the geometry file: " + (m ? controls : std::string("none")) + "\n";
  s += fmt::format("# Geometry {}, Mach {:.4f}, forces {}.\n", info.geometry_file, info.mach,
                   aero::to_string(aero.force_model()));

  // OUTTOT.
  const std::string rule = " ---------------------------------------------------------------\n";
  s += rule + " Vortex Lattice Output -- Total Forces\n\n";
  s += fmt::format(" Configuration: {}\n", info.title.empty() ? info.geometry_file : info.title.substr(0, 60));
  s += fmt::format("     # Surfaces ={:4d}\n     # Strips   ={:4d}\n     # Vortices ={:4d}\n\n", ps.surfaces.size(),
                   ps.strips.size(), ps.size());
  s += "  Sref =" + g12_5(ref.sref) + "   Cref =" + g12_5(ref.cref) + "   Bref =" + g12_5(ref.bref) + "\n";
  s += "  Xref =" + g12_5(ref.point.x()) + "   Yref =" + g12_5(ref.point.y()) + "   Zref =" + g12_5(ref.point.z()) +
       "\n\n";
  s += " Standard axis orientation,  X fwd, Z down\n\n";
  s += " Run case:  flexstab\n\n";
  const double pb = fc.phat * ca - fc.rhat * sa, rb = fc.phat * sa + fc.rhat * ca;  // body rates
  s += fmt::format("  Alpha ={:10.5f}     pb/2V ={:10.5f}     p'b/2V ={:10.5f}\n", fc.alpha / kRadPerDeg, pb, fc.phat);
  s += fmt::format("  Beta  ={:10.5f}     qc/2V ={:10.5f}\n", fc.beta / kRadPerDeg, fc.qhat);
  s += fmt::format("  Mach  ={:10.3f}     rb/2V ={:10.5f}     r'b/2V ={:10.5f}\n\n", info.mach, rb, fc.rhat);
  const double cx = -c.CD * ca + c.CL * sa, cz = -(c.CD * sa + c.CL * ca);
  const double cl_body = c.Cl * ca - c.Cn * sa, cn_body = c.Cl * sa + c.Cn * ca;
  s += fmt::format("  CXtot ={:10.5f}     Cltot ={:10.5f}     Cl'tot ={:10.5f}\n", finite(cx, "CX"), finite(cl_body, "Cl"),
                   finite(c.Cl, "Cl"));
  s += fmt::format("  CYtot ={:10.5f}     Cmtot ={:10.5f}\n", finite(c.CY, "CY"), finite(c.Cm, "Cm"));
  s += fmt::format("  CZtot ={:10.5f}     Cntot ={:10.5f}     Cn'tot ={:10.5f}\n\n", finite(cz, "CZ"),
                   finite(cn_body, "Cn"), finite(c.Cn, "Cn"));
  s += fmt::format("  CLtot ={:10.5f}\n", finite(c.CL, "CL"));
  s += fmt::format("  CDtot ={:10.5f}\n", finite(c.CD, "CD"));
  s += fmt::format("  CDvis ={:10.5f}     CDind ={:10.5f}\n", finite(c.CD - c.CDi, "CDvis"), finite(c.CDi, "CDi"));
  s += fmt::format("  CDff  ={:10.5f}    | Trefftz\n", cdff);
  s += fmt::format("      e ={:10.4f}    | Plane\n\n", finite(e, "e"));
  for (std::size_t k = 0; k < m; ++k)
    s += fmt::format("   {:<16}={:10.5f}\n", ps.control_names[k],
                     (fc.delta.empty() ? 0.0 : fc.delta[k]) / kRadPerDeg);
  s += "\n" + rule + "\n Stability-axis derivatives...\n\n";

  // DERMATS.
  s += fmt::format("{:14}{:4}{:>16}{:4}{:>16}\n", "", "", "alpha", "", "beta");
  s += fmt::format("{:14}{:4}{:-<16}{:4}{:-<16}\n", "", "", "", "", "");
  const char* label[5] = {" z' force CL |", " y  force CY |", " x' mom.  Cl'|", " y  mom.  Cm |", " z' mom.  Cn'|"};
  const char* out[5] = {"CL", "CY", "Cl", "Cm", "Cn"};
  const char* suffix[5] = {"CL", "CY", "Cl", "Cm", "Cn"};
  for (int o = 0; o < 5; ++o)
    s += fmt::format("{}    {}a ={:11.6f}    {}b ={:11.6f}\n", label[o], suffix[o], der(out[o], "alpha"), suffix[o],
                     der(out[o], "beta"));
  s += fmt::format("\n{:14}{:4}{:>16}{:4}{:>16}{:4}{:>16}\n", "", "", "roll rate  p'", "", "pitch rate  q'", "",
                   "yaw rate  r'");
  s += fmt::format("{:14}{:4}{:-<16}{:4}{:-<16}{:4}{:-<16}\n", "", "", "", "", "", "", "");
  for (int o = 0; o < 5; ++o)
    s += fmt::format("{}    {}p ={:11.6f}    {}q ={:11.6f}    {}r ={:11.6f}\n", label[o], suffix[o], der(out[o], "p"),
                     suffix[o], der(out[o], "q"), suffix[o], der(out[o], "r"));
  if (m > 0) {
    std::string head = fmt::format("\n{:14}", ""), dash = fmt::format("{:14}", "");
    for (std::size_t k = 0; k < m; ++k) {
      head += fmt::format("    {:<12} d{} ", ps.control_names[k].substr(0, 12), k + 1);
      dash += "    ----------------";
    }
    s += head + "\n" + dash + "\n";
    // Per degree; Cl and Cn about the body axes, as DERMATS prints the control columns.
    auto row = [&](const char* lab, const char* name, auto value) {
      std::string line = lab;
      for (std::size_t k = 0; k < m; ++k)
        line += fmt::format(" {:>5}{} ={:11.6f}", name, k + 1, finite(value(k) * kRadPerDeg, std::string(name)));
      s += line + "\n";
    };
    const auto& cn = ps.control_names;
    row(label[0], "CLd", [&](std::size_t k) { return der("CL", cn[k]); });
    row(label[1], "CYd", [&](std::size_t k) { return der("CY", cn[k]); });
    row(label[2], "Cld", [&](std::size_t k) { return der("Cl", cn[k]) * ca - der("Cn", cn[k]) * sa; });
    row(label[3], "Cmd", [&](std::size_t k) { return der("Cm", cn[k]); });
    row(label[4], "Cnd", [&](std::size_t k) { return der("Cl", cn[k]) * sa + der("Cn", cn[k]) * ca; });
    row(" Trefftz drag|", "CDffd", [&](std::size_t k) { return cdff_d[k]; });
    row(" span eff.   |", "ed", [&](std::size_t k) { return e_d(k); });
    s += "\n\n";
  }
  if (r.x_np) s += fmt::format("\n Neutral point  Xnp ={:11.6f}\n", finite(*r.x_np, "x_np"));
  // DERMATS prints the spiral parameter when |Clr Cnb| (its rates per unit of 2V/b) exceeds 1e-4.
  const double clr = der("Cl", "r"), cnb = der("Cn", "beta");
  if (std::abs(clr * cnb) * ref.bref / 2.0 > 1e-4)
    s += fmt::format("\n Clb Cnr / Clr Cnb  ={:11.6f}    (  > 1 if spirally stable )\n",
                     finite(der("Cl", "beta") * der("Cn", "r") / (clr * cnb), "spiral parameter"));
  return s;
}

}  // namespace flexstab::io
