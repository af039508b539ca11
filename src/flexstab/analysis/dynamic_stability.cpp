#include "flexstab/analysis/dynamic_stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <numbers>
#include <stdexcept>

#include "flexstab/core/error.hpp"

namespace flexstab::analysis {

namespace {

void require_positive(double v, const char* what) {
  if (!std::isfinite(v) || !(v > 0))
    throw AnalysisError(fmt::format("dynamic stability: {} must be finite and > 0, found {}", what, v));
}

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw AnalysisError(fmt::format("dynamic stability: {} is not finite ({})", what, v));
}

void check_flight(const ReferenceFlight& f) {
  require_positive(f.V, "true airspeed V");
  require_positive(f.rho, "density rho");
  require_positive(f.g, "gravity g");
  require_finite(f.gamma, "flight-path angle");
  if (std::abs(f.gamma) >= 0.5 * std::numbers::pi - 1e-6)
    throw AnalysisError(fmt::format("dynamic stability: flight-path angle {} deg is not below 90 deg in magnitude",
                                    f.gamma * 180 / std::numbers::pi));
}

/// A = E^-1 F for E x' = F x; E is the (invertible, checked) inertia-like matrix.
Eigen::Matrix4d solve_plant(const Eigen::Matrix4d& E, const Eigen::Matrix4d& F) {
  Eigen::FullPivLU<Eigen::Matrix4d> lu(E);
  if (!lu.isInvertible()) throw AnalysisError("dynamic stability: the mass matrix of the perturbation equations is singular");
  Eigen::Matrix4d A = lu.solve(F);
  if (!A.allFinite()) throw AnalysisError("dynamic stability: the plant matrix is not finite");
  return A;
}

struct Eigen4 {
  std::vector<std::complex<double>> values;
  std::vector<std::vector<std::complex<double>>> vectors;
};

Eigen4 eigen_solution(const Eigen::Matrix4d& A) {
  Eigen::EigenSolver<Eigen::Matrix4d> es(A, true);
  if (es.info() != Eigen::Success) throw AnalysisError("dynamic stability: the eigenvalue iteration did not converge");
  Eigen4 out;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    if (!std::isfinite(l.real()) || !std::isfinite(l.imag()))
      throw AnalysisError("dynamic stability: an eigenvalue is not finite");
    out.values.push_back(l);
    std::vector<std::complex<double>> v(4);
    for (int k = 0; k < 4; ++k) v[k] = es.eigenvectors()(k, i);
    out.vectors.push_back(v);
  }
  return out;
}

/// The roots grouped into modes: each oscillatory pair once (its positive-imaginary member),
/// each real root once. Index into the eigen solution.
struct Group {
  std::size_t index;
  bool pair;
};

constexpr double kImagTol = 1e-9;

bool is_complex(std::complex<double> l) { return std::abs(l.imag()) > kImagTol * std::max(std::abs(l), 1e-300); }

std::vector<Group> group_roots(const Eigen4& e) {
  std::vector<Group> g;
  for (std::size_t i = 0; i < e.values.size(); ++i) {
    if (!is_complex(e.values[i]))
      g.push_back({i, false});
    else if (e.values[i].imag() > 0)
      g.push_back({i, true});
  }
  return g;
}

ModeCharacteristics make_mode(const Eigen4& e, const Group& gr, const std::string& name,
                              const std::vector<std::string>& states, const std::vector<double>& scale,
                              std::size_t reference) {
  ModeCharacteristics m = characterise_root(e.values[gr.index], kImagTol);
  m.name = name;
  std::vector<std::complex<double>> v = e.vectors[gr.index];
  for (std::size_t k = 0; k < v.size(); ++k) v[k] *= scale[k];
  add_modal_coupling(m, v, states, reference);
  return m;
}

}  // namespace

std::vector<NamedRoot> longitudinal_modes(const std::vector<std::complex<double>>& values) {
  if (values.size() != 4) throw std::logic_error("longitudinal_modes: four roots expected");
  Eigen4 e;
  e.values = values;
  // The two roots of largest modulus belong to the short period, the two smallest to the
  // phugoid (the classical separation of the symmetric modes, Etkin & Reid sec. 6.2).
  std::vector<std::size_t> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(e.values[a]) > std::abs(e.values[b]);
  });
  auto same_pair = [&](std::size_t a, std::size_t b) {
    return is_complex(e.values[a]) && is_complex(e.values[b]) &&
           std::abs(e.values[a] - std::conj(e.values[b])) <= 1e-9 * std::abs(e.values[a]);
  };
  auto both_real = [&](std::size_t a, std::size_t b) { return !is_complex(e.values[a]) && !is_complex(e.values[b]); };
  auto name_of = [&](std::size_t idx) -> std::string {
    const bool in_sp = idx == order[0] || idx == order[1];
    const std::size_t a = in_sp ? order[0] : order[2], b = in_sp ? order[1] : order[3];
    const char* base = in_sp ? "short period" : "phugoid";
    if (same_pair(a, b)) return base;
    if (both_real(a, b)) return std::string(in_sp ? "short-period" : "phugoid") + " (real)";
    return "coupled";
  };
  // Short period first, then phugoid, as Table 8 lists them; relative to theta.
  std::vector<Group> sorted = group_roots(e);
  std::sort(sorted.begin(), sorted.end(), [&](const Group& a, const Group& b) {
    return std::abs(e.values[a.index]) > std::abs(e.values[b.index]);
  });
  std::vector<NamedRoot> out;
  for (const Group& gr : sorted) out.push_back({gr.index, gr.pair, name_of(gr.index), 3});
  return out;
}

std::vector<NamedRoot> lateral_modes(const std::vector<std::complex<double>>& values) {
  if (values.size() != 4) throw std::logic_error("lateral_modes: four roots expected");
  Eigen4 e;
  e.values = values;
  const auto groups = group_roots(e);
  std::vector<Group> pairs, reals;
  for (const auto& gr : groups) (gr.pair ? pairs : reals).push_back(gr);
  auto by_modulus = [&](const Group& a, const Group& b) { return std::abs(e.values[a.index]) > std::abs(e.values[b.index]); };
  std::sort(pairs.begin(), pairs.end(), by_modulus);
  std::sort(reals.begin(), reals.end(), by_modulus);
  // Dutch roll: the oscillatory pair (relative to beta, Table 8's |phi/beta|); roll
  // subsidence: the real root of large modulus; spiral: the small one (Etkin & Reid
  // sec. 6.8). Other patterns are named for what they are.
  std::vector<NamedRoot> out;
  if (pairs.size() == 1 && reals.size() == 2) {
    out.push_back({pairs[0].index, true, "Dutch roll", 0});
    out.push_back({reals[0].index, false, "roll", 3});
    out.push_back({reals[1].index, false, "spiral", 3});
  } else if (pairs.size() == 2) {
    out.push_back({pairs[0].index, true, "Dutch roll", 0});
    out.push_back({pairs[1].index, true, "roll-spiral (coupled)", 3});
  } else {
    for (std::size_t i = 0; i < reals.size(); ++i) {
      const std::string n = i == 0 ? "roll" : (i + 1 == reals.size() ? "spiral" : "coupled (real)");
      out.push_back({reals[i].index, false, n, i == 0 || i + 1 == reals.size() ? std::size_t{3} : std::size_t{0}});
    }
  }
  return out;
}

bool is_oscillatory(std::complex<double> root) { return is_complex(root); }

MassProperties to_stability_axes(const MassProperties& b, double a) {
  const double c = std::cos(a), s = std::sin(a);
  MassProperties out = b;
  out.Ixx = b.Ixx * c * c + b.Izz * s * s - b.Ixz * 2 * s * c;
  out.Izz = b.Ixx * s * s + b.Izz * c * c + b.Ixz * 2 * s * c;
  out.Ixz = 0.5 * (b.Ixx - b.Izz) * 2 * s * c + b.Ixz * (c * c - s * s);
  return out;
}

PlantEquations longitudinal_equations(const ReferenceGeometry& geo, const MassProperties& mp, const ReferenceFlight& f,
                                      const LongitudinalDerivatives& d) {
  check_flight(f);
  require_positive(geo.S, "reference area S");
  require_positive(geo.c, "reference chord c");
  require_positive(mp.mass, "mass");
  require_positive(mp.Iyy, "Iyy");
  for (double v : {d.CL, d.CD, d.CL_alpha, d.CD_alpha, d.Cm_alpha, d.Cm_q, d.CL_q.value_or(0), d.CD_q.value_or(0),
                   d.CL_u.value_or(0), d.CD_u.value_or(0), d.Cm_u.value_or(0), d.CL_alphadot.value_or(0),
                   d.Cm_alphadot.value_or(0)})
    require_finite(v, "a longitudinal derivative");
  const double rho = f.rho, U = f.V, S = geo.S, c = geo.c, m = mp.mass, g = f.g;
  // Dimensional derivatives (Etkin & Reid Table 4.4; Nelson Table 3.5) in stability axes,
  // where C_X = -C_D (+ thrust) and C_Z = -C_L: C_Xalpha = C_L - C_Dalpha,
  // C_Zalpha = -(C_Lalpha + C_D). Constant thrust: dX/du = -rho U S (C_D + C_D_u / 2).
  const double Xu = -rho * U * S * (d.CD + 0.5 * d.CD_u.value_or(0));
  const double Xw = 0.5 * rho * U * S * (d.CL - d.CD_alpha);
  const double Xq = -0.25 * rho * U * c * S * d.CD_q.value_or(0);
  const double Zu = -rho * U * S * (d.CL + 0.5 * d.CL_u.value_or(0));
  const double Zw = -0.5 * rho * U * S * (d.CL_alpha + d.CD);
  const double Zwd = -0.25 * rho * c * S * d.CL_alphadot.value_or(0);
  const double Zq = -0.25 * rho * U * c * S * d.CL_q.value_or(0);
  const double Mu = 0.5 * rho * U * c * S * d.Cm_u.value_or(0);
  const double Mw = 0.5 * rho * U * c * S * d.Cm_alpha;
  const double Mwd = 0.25 * rho * c * c * S * d.Cm_alphadot.value_or(0);
  const double Mq = 0.25 * rho * U * c * c * S * d.Cm_q;
  const double th0 = f.gamma;
  // E x' = F x with x = (u, w, q, theta): Etkin & Reid eq. 4.9,18 before E is inverted.
  Eigen::Matrix4d E = Eigen::Matrix4d::Zero(), F = Eigen::Matrix4d::Zero();
  E(0, 0) = m;
  E(1, 1) = m - Zwd;
  E(2, 1) = -Mwd;
  E(2, 2) = mp.Iyy;
  E(3, 3) = 1;
  F.row(0) << Xu, Xw, Xq, -m * g * std::cos(th0);
  F.row(1) << Zu, Zw, Zq + m * U, -m * g * std::sin(th0);
  F.row(2) << Mu, Mw, Mq, 0;
  F.row(3) << 0, 0, 1, 0;
  if (!(m - Zwd > 0))
    throw AnalysisError(fmt::format("dynamic stability: m - Z_wdot = {} kg is not positive (CL_alphadot too large)", m - Zwd));
  return {E, F};
}

Eigen::Matrix4d longitudinal_matrix(const ReferenceGeometry& geo, const MassProperties& mp, const ReferenceFlight& f,
                                    const LongitudinalDerivatives& d) {
  const PlantEquations p = longitudinal_equations(geo, mp, f, d);
  return solve_plant(p.E, p.F);
}

PlantEquations lateral_equations(const ReferenceGeometry& geo, const MassProperties& mp, const ReferenceFlight& f,
                                 const LateralDerivatives& d) {
  check_flight(f);
  require_positive(geo.S, "reference area S");
  require_positive(geo.b, "reference span b");
  require_positive(mp.mass, "mass");
  require_positive(mp.Ixx, "Ixx");
  require_positive(mp.Izz, "Izz");
  require_finite(mp.Ixz, "Ixz");
  if (!(mp.Ixx * mp.Izz - mp.Ixz * mp.Ixz > 0))
    throw AnalysisError(fmt::format("dynamic stability: Ixx Izz - Ixz^2 = {} is not positive", mp.Ixx * mp.Izz - mp.Ixz * mp.Ixz));
  for (double v : {d.CY_beta, d.Cl_beta, d.Cn_beta, d.CY_p, d.Cl_p, d.Cn_p, d.CY_r, d.Cl_r, d.Cn_r})
    require_finite(v, "a lateral derivative");
  const double rho = f.rho, U = f.V, S = geo.S, b = geo.b, m = mp.mass, g = f.g;
  const double q = 0.5 * rho * U * U;
  // Etkin & Reid Table 4.5 (Nelson Table 3.6), with v = U beta: Y_beta = U Y_v = q S C_Ybeta.
  const double Yb = q * S * d.CY_beta, Yp = 0.25 * rho * U * b * S * d.CY_p, Yr = 0.25 * rho * U * b * S * d.CY_r;
  const double Lb = q * S * b * d.Cl_beta, Lp = 0.25 * rho * U * b * b * S * d.Cl_p,
               Lr = 0.25 * rho * U * b * b * S * d.Cl_r;
  const double Nb = q * S * b * d.Cn_beta, Np = 0.25 * rho * U * b * b * S * d.Cn_p,
               Nr = 0.25 * rho * U * b * b * S * d.Cn_r;
  const double th0 = f.gamma;
  // E x' = F x with x = (beta, p, r, phi): Etkin & Reid eq. 4.9,19, the side-force equation
  // divided through by nothing (m U beta' on the left) and the roll-yaw product coupling
  // L = Ix p' - Izx r', N = -Izx p' + Iz r' kept on the left.
  Eigen::Matrix4d E = Eigen::Matrix4d::Zero(), F = Eigen::Matrix4d::Zero();
  E(0, 0) = m * U;
  E(1, 1) = mp.Ixx;
  E(1, 2) = -mp.Ixz;
  E(2, 1) = -mp.Ixz;
  E(2, 2) = mp.Izz;
  E(3, 3) = 1;
  F.row(0) << Yb, Yp, Yr - m * U, m * g * std::cos(th0);
  F.row(1) << Lb, Lp, Lr, 0;
  F.row(2) << Nb, Np, Nr, 0;
  F.row(3) << 0, 1, std::tan(th0), 0;
  return {E, F};
}

Eigen::Matrix4d lateral_matrix(const ReferenceGeometry& geo, const MassProperties& mp, const ReferenceFlight& f,
                               const LateralDerivatives& d) {
  const PlantEquations p = lateral_equations(geo, mp, f, d);
  return solve_plant(p.E, p.F);
}

DynamicStabilityResult dynamic_stability(const DynamicStabilityInput& in) {
  if (!in.longitudinal && !in.lateral)
    throw AnalysisError("dynamic stability: neither longitudinal nor lateral derivatives were given");
  check_flight(in.flight);
  require_positive(in.geometry.S, "reference area S");
  require_positive(in.mass.mass, "mass");
  DynamicStabilityResult r;
  const double U = in.flight.V;
  r.dynamic_pressure = 0.5 * in.flight.rho * U * U;
  r.weight_coefficient = in.mass.mass * in.flight.g / (r.dynamic_pressure * in.geometry.S);

  if (in.longitudinal) {
    const auto& d = *in.longitudinal;
    AxisDynamics ax;
    ax.states = {"u [m/s]", "w [m/s]", "q [rad/s]", "theta [rad]"};
    ax.A = longitudinal_matrix(in.geometry, in.mass, in.flight, d);
    r.mu_longitudinal = 2 * in.mass.mass / (in.flight.rho * in.geometry.S * in.geometry.c);
    std::vector<std::string> absent;
    if (!d.CL_u) absent.push_back("CL_u");
    if (!d.CD_u) absent.push_back("CD_u");
    if (!d.Cm_u) absent.push_back("Cm_u");
    if (!absent.empty()) r.notes.push_back(fmt::format("speed derivatives {} absent: taken as 0", fmt::join(absent, ", ")));
    absent.clear();
    if (!d.CL_q) absent.push_back("CL_q");
    if (!d.CD_q) absent.push_back("CD_q");
    if (!absent.empty()) r.notes.push_back(fmt::format("pitch-rate derivatives {} absent: taken as 0", fmt::join(absent, ", ")));
    if (!d.CL_alphadot && !d.Cm_alphadot)
      r.notes.push_back("alpha-dot derivatives absent (quasi-static)");
    else if (!d.CL_alphadot || !d.Cm_alphadot)
      r.notes.push_back(fmt::format("{} absent: taken as 0", d.CL_alphadot ? "Cm_alphadot" : "CL_alphadot"));
    // The linearization is about a trimmed flight: lift should carry W cos(gamma).
    const double cl_trim = r.weight_coefficient * std::cos(in.flight.gamma);
    if (std::abs(d.CL - cl_trim) > 0.02 * std::abs(cl_trim))
      r.notes.push_back(fmt::format("CL = {:.4f} differs from W cos(gamma) / (q S) = {:.4f} by more than 2%: "
                                    "the reference flight is not trimmed in lift (thrust inclination?)",
                                    d.CL, cl_trim));
    const Eigen4 e = eigen_solution(ax.A);
    ax.roots = e.values;
    // Mode shapes in the variables of Table 8: u/U0, alpha = w/U0, q, theta; relative to theta.
    const std::vector<std::string> names{"u/U0", "alpha", "q [rad/s]", "theta"};
    const std::vector<double> scale{1 / U, 1 / U, 1, 1};
    for (const NamedRoot& nr : longitudinal_modes(e.values))
      ax.modes.push_back(make_mode(e, {nr.index, nr.pair}, nr.name, names, scale, nr.reference));
    r.longitudinal = std::move(ax);
  }

  if (in.lateral) {
    AxisDynamics ax;
    ax.states = {"beta [rad]", "p [rad/s]", "r [rad/s]", "phi [rad]"};
    ax.A = lateral_matrix(in.geometry, in.mass, in.flight, *in.lateral);
    r.mu_lateral = 2 * in.mass.mass / (in.flight.rho * in.geometry.S * in.geometry.b);
    const Eigen4 e = eigen_solution(ax.A);
    ax.roots = e.values;
    const std::vector<std::string> names{"beta", "p [rad/s]", "r [rad/s]", "phi"};
    const std::vector<double> scale{1, 1, 1, 1};
    for (const NamedRoot& nr : lateral_modes(e.values))
      ax.modes.push_back(make_mode(e, {nr.index, nr.pair}, nr.name, names, scale, nr.reference));
    r.lateral = std::move(ax);
  }
  return r;
}

std::vector<std::string> reduced_frequency_warnings(const DynamicStabilityResult& r, double c, double V,
                                                    double limit) {
  std::vector<std::string> out;
  for (const auto* axis : {&r.longitudinal, &r.lateral}) {
    if (!*axis) continue;
    for (const auto& m : (*axis)->modes) {
      if (!m.oscillatory) continue;
      const double k = std::abs(m.root.imag()) * c / (2.0 * V);
      if (k > limit)
        out.push_back(fmt::format("{}: reduced frequency k = omega_d c/(2V) = {:.3f} exceeds {:.2f}, the range of the "
                                  "low-frequency rate aerodynamics (first order in frequency): its alpha-dot terms "
                                  "are approximate there",
                                  m.name, k, limit));
    }
  }
  return out;
}

}  // namespace flexstab::analysis
