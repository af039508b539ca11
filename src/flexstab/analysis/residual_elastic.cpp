#include "flexstab/analysis/residual_elastic.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <set>

#include "flexstab/analysis/flight_analysis.hpp"
#include "flexstab/core/error.hpp"

namespace flexstab::analysis {

namespace {

/// What every truncation level shares: the chosen modes and their pressure columns before
/// the residual flexibility's response (panels x modes each).
struct Shared {
  const ResidualElasticInput& in;
  Eigen::MatrixXd phi;     ///< dofs x chosen
  Eigen::VectorXd omega;   ///< rad/s
  Eigen::VectorXd zeta;
  Eigen::MatrixXd load;    ///< L: dofs x panels, nodal loads per unit q dCp
  Eigen::MatrixXd eta;     ///< W Phi: per unit eta
  Eigen::MatrixXd rate_steady;  ///< steady pressures of the points' normal velocity, per unit eta'
  Eigen::MatrixXd rate_rate;    ///< rate pressures of the slopes' rate, per unit eta' (empty: no rates)
  Eigen::MatrixXd acceleration; ///< rate pressures of the normal velocity's rate, per unit eta''
  bool rates = false;
  /// The reference flight: the static-elastic free-free airplane at the condition (every
  /// mode static), its coefficients, pressures and deflection (model DOFs).
  Coefficients reference;
  Eigen::VectorXd p0, d0;
  /// M (dU/dM c0 + dW/dM d0): the Mach part of the pressures' speed change at fixed
  /// deformation (empty without speed models).
  Eigen::VectorXd mach_pressures;
};

Shared prepare(const ResidualElasticInput& in) {
  Shared sh{in, {}, {}, {}, {}, {}, {}, {}, {}, false, {}, {}, {}, {}};
  const auto& modes = *in.modes;
  const int ne = modes.elastic_count();
  const auto& opt = in.options;
  if (opt.zeta.size() != opt.modes.size())
    throw AnalysisError(fmt::format("residual-elastic dynamics: {} damping ratios for {} retained modes", opt.zeta.size(),
                                    opt.modes.size()));
  std::set<int> seen;
  const Eigen::Index n = static_cast<Eigen::Index>(opt.modes.size());
  sh.phi.resize(modes.shapes.rows(), n);
  sh.omega.resize(n);
  sh.zeta.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int k = opt.modes[static_cast<std::size_t>(j)];
    if (k < 1 || k > ne)
      throw AnalysisError(fmt::format("residual-elastic dynamics: elastic mode {} does not exist ({} free-free elastic "
                                      "modes computed, numbered 1 to {})",
                                      k, ne, ne));
    if (!seen.insert(k).second) throw AnalysisError(fmt::format("residual-elastic dynamics: elastic mode {} retained twice", k));
    const double z = opt.zeta[static_cast<std::size_t>(j)];
    if (!std::isfinite(z) || z < 0.0)
      throw AnalysisError(fmt::format("residual-elastic dynamics: damping ratio {} of elastic mode {} is not >= 0", z, k));
    sh.phi.col(j) = modes.shapes.col(modes.rigid_count + k - 1);
    sh.omega(j) = modes.omega(modes.rigid_count + k - 1);
    sh.zeta(j) = z;
  }
  const auto& rigid = *in.rigid;
  const auto& ps = rigid.panels();
  const double V = in.flight.V;
  sh.load = in.coupling->load(ps, in.length_scale);
  // Slopes: incidence B per DOF, steady pressures W = A^-1 B (already solved).
  sh.eta = in.ops->W * sh.phi;
  // Normal velocity of the control points: rhs = (Bt eta') / V (AeroStructureCoupling::
  // translation_incidence), one solve per retained mode.
  const Eigen::MatrixXd bt = in.coupling->translation_incidence(ps) * sh.phi;
  const Eigen::MatrixXd wt = rigid.solve(bt);
  sh.rate_steady = wt / V;
  sh.rates = rigid.has_rates();
  if (sh.rates) {
    // Rate pressures per unit (ds/dt) L / V (UnitSolutions::rate): the slopes' rate is eta',
    // the normal velocity's rate eta'' / V.
    const Eigen::MatrixXd b = in.coupling->incidence(ps) * sh.phi;
    const double f = in.length_scale / V;
    sh.rate_rate = f * rigid.rate_pressures(b, sh.eta);
    sh.acceleration = (f / V) * rigid.rate_pressures(bt, wt);
  }
  // The reference flight is the static-elastic free-free airplane's (at rest every mode is
  // static: d0 = G_ff F0): its C_L and C_D carry the weight in Etkin & Reid's equations, and
  // its pressures and deflection are what the speed perturbation scales.
  const double q = 0.5 * in.flight.rho * V * V;
  const StaticElastic se(*in.ops, *in.free_free, q, std::nullopt, ElasticReference{in.condition, in.moment_reference});
  const CoefficientModel se_moved = se.moved(in.moment_reference);
  sh.reference = se_moved.coefficients(in.condition);
  sh.p0 = se_moved.pressures(in.condition);
  const Eigen::VectorXd c0 = moved_combination(se.combination(in.condition), rigid.reference().point - in.moment_reference);
  sh.d0 = se.unit_deflection() * c0;
  if (rigid.speed_step() > 0.0) {
    const Eigen::VectorXd cr = c0.head(rigid.unit_mach_tangent().cols());
    sh.mach_pressures = rigid.mach() * (rigid.unit_mach_tangent() * cr + in.ops->dW * sh.d0);
  }
  return sh;
}

constexpr double kImagTol = 1e-9;

struct Built {
  std::vector<ResidualElasticSystem> systems;
  GeneralizedAerodynamics aerodynamics;
  StabilityResult residual_airplane;
};

/// Kinetic energy shares of one eigenvector (states laid out as in build()).
struct Energy {
  double lon = 0, lat = 0;
  std::vector<double> modes;
};

Energy kinetic_energy(const Eigen::VectorXcd& v, const std::vector<int>& layout, const ResidualElasticInput& in,
                      std::size_t nmodes) {
  // layout: for each state, 0..7 a rigid state (u w q theta beta p r phi), 8 + j eta_j,
  // 8 + nmodes + j eta_j'.
  Energy e;
  e.modes.assign(nmodes, 0.0);
  const auto& m = in.mass;
  const double U = in.flight.V;
  std::complex<double> p(0), r(0);
  for (std::size_t s = 0; s < layout.size(); ++s) {
    const int id = layout[s];
    const double a2 = std::norm(v(static_cast<Eigen::Index>(s)));
    if (id == 0 || id == 1) e.lon += m.mass * a2;
    else if (id == 2) e.lon += m.Iyy * a2;
    else if (id == 4) e.lat += m.mass * U * U * a2;
    else if (id == 5) p = v(static_cast<Eigen::Index>(s));
    else if (id == 6) r = v(static_cast<Eigen::Index>(s));
    else if (id >= 8 + static_cast<int>(nmodes)) e.modes[static_cast<std::size_t>(id - 8 - static_cast<int>(nmodes))] += a2;
  }
  e.lat += m.Ixx * std::norm(p) + m.Izz * std::norm(r) - 2.0 * m.Ixz * (p * std::conj(r)).real();
  return e;
}

std::string mode_label(int number) { return fmt::format("elastic mode {}", number); }

/// Names, characteristics and energies of one system's roots.
void name_roots(ResidualElasticSystem& sys, const std::vector<int>& layout, const ResidualElasticInput& in,
                const std::vector<int>& numbers) {
  const std::size_t nm = numbers.size();
  const Eigen::Index N = sys.A.rows();
  // Groups: each real root, and each pair once (positive imaginary member).
  struct G {
    Eigen::Index i;
    bool pair;
    Energy e;
    double total;
  };
  std::vector<G> groups;
  for (Eigen::Index i = 0; i < N; ++i) {
    const auto l = sys.roots[static_cast<std::size_t>(i)];
    const bool cplx = is_oscillatory(l);
    if (cplx && l.imag() < 0) continue;
    G g{i, cplx, kinetic_energy(sys.eigenvectors.col(i), layout, in, nm), 0.0};
    g.total = g.e.lon + g.e.lat;
    for (double x : g.e.modes) g.total += x;
    groups.push_back(g);
  }
  // State names and scales of the shapes (Table 8's variables; eta_k as computed).
  std::vector<std::string> names;
  std::vector<double> scale;
  std::vector<Eigen::Index> shown;
  const double U = in.flight.V;
  const char* rigid_names[8] = {"u/U0", "alpha", "q [rad/s]", "theta", "beta", "p [rad/s]", "r [rad/s]", "phi"};
  const double rigid_scale[8] = {1 / U, 1 / U, 1, 1, 1, 1, 1, 1};
  Eigen::Index local_of[8];
  std::fill(std::begin(local_of), std::end(local_of), -1);
  std::vector<Eigen::Index> eta_index(nm, -1);
  for (std::size_t s = 0; s < layout.size(); ++s) {
    const int id = layout[s];
    if (id < 8) {
      names.push_back(rigid_names[id]);
      scale.push_back(rigid_scale[id]);
      shown.push_back(static_cast<Eigen::Index>(s));
      local_of[id] = static_cast<Eigen::Index>(names.size() - 1);
    } else if (id < 8 + static_cast<int>(nm)) {
      names.push_back(fmt::format("eta_{}", numbers[static_cast<std::size_t>(id - 8)]));
      scale.push_back(1.0);
      shown.push_back(static_cast<Eigen::Index>(s));
      eta_index[static_cast<std::size_t>(id - 8)] = static_cast<Eigen::Index>(names.size() - 1);
    }
  }
  auto make = [&](const G& g, const std::string& name, Eigen::Index reference) {
    ResidualElasticRoot r;
    r.mode = characterise_root(sys.roots[static_cast<std::size_t>(g.i)], kImagTol);
    r.mode.name = name;
    std::vector<std::complex<double>> v;
    for (std::size_t k = 0; k < shown.size(); ++k) v.push_back(sys.eigenvectors(shown[k], g.i) * scale[k]);
    add_modal_coupling(r.mode, v, names, static_cast<std::size_t>(std::max<Eigen::Index>(reference, 0)));
    const double t = g.total > 0 ? g.total : 1.0;
    r.rigid_energy = g.total > 0 ? (g.e.lon + g.e.lat) / t : 1.0;
    for (double x : g.e.modes) r.elastic_energy.push_back(g.total > 0 ? x / t : 0.0);
    return r;
  };
  // Rigid-dominated roots of each axis, named by the classical separation when there are
  // four of them (a pair counted twice).
  std::vector<const G*> rigid_lon, rigid_lat, elastic;
  for (const G& g : groups) {
    const double rig = g.e.lon + g.e.lat;
    double best = 0;
    for (double x : g.e.modes) best = std::max(best, x);
    if (g.total <= 0 || rig >= best) (g.e.lon >= g.e.lat ? rigid_lon : rigid_lat).push_back(&g);
    else elastic.push_back(&g);
  }
  auto count = [](const std::vector<const G*>& v) {
    std::size_t c = 0;
    for (auto* g : v) c += g->pair ? 2 : 1;
    return c;
  };
  auto name_axis = [&](const std::vector<const G*>& set, bool lon) {
    if (set.empty()) return;
    if (count(set) == 4) {
      std::vector<std::complex<double>> vals;
      std::vector<const G*> order;
      for (auto* g : set) {
        const auto l = sys.roots[static_cast<std::size_t>(g->i)];
        vals.push_back(l), order.push_back(g);
        if (g->pair) vals.push_back(std::conj(l)), order.push_back(nullptr);
      }
      const auto named = lon ? longitudinal_modes(vals) : lateral_modes(vals);
      for (const NamedRoot& nr : named) {
        const G* g = order[nr.index];
        if (!g) continue;
        const int ref_id = lon ? static_cast<int>(nr.reference) : 4 + static_cast<int>(nr.reference);
        sys.named.push_back(make(*g, nr.name, local_of[ref_id]));
      }
      return;
    }
    for (auto* g : set)
      sys.named.push_back(make(*g, lon ? "rigid body (longitudinal)" : "rigid body (lateral-directional)",
                               local_of[lon ? 3 : 7]));
  };
  name_axis(rigid_lon, true);
  name_axis(rigid_lat, false);
  // Elastic-dominated roots: "elastic mode k" where mode k holds half the kinetic energy or
  // more, else "coupled" naming the two largest participants. In ascending frequency.
  std::sort(elastic.begin(), elastic.end(), [&](const G* a, const G* b) {
    return std::abs(sys.roots[static_cast<std::size_t>(a->i)]) < std::abs(sys.roots[static_cast<std::size_t>(b->i)]);
  });
  for (const G* g : elastic) {
    std::size_t k = 0;
    for (std::size_t j = 1; j < nm; ++j)
      if (g->e.modes[j] > g->e.modes[k]) k = j;
    const double share = g->e.modes[k] / g->total;
    std::string name = mode_label(numbers[k]);
    if (share < 0.5) {
      // Second participant: another mode or the rigid body.
      double second = g->e.lon + g->e.lat;
      std::string other = "rigid body";
      for (std::size_t j = 0; j < nm; ++j)
        if (j != k && g->e.modes[j] > second) second = g->e.modes[j], other = mode_label(numbers[j]);
      name = fmt::format("coupled ({} and {})", name, other);
    }
    sys.named.push_back(make(*g, name, eta_index[k]));
  }
}

/// One residual-elastic airplane: the first `retained` of the chosen modes as states.
Built build(const Shared& sh, int retained, bool residual) {
  const ResidualElasticInput& in = sh.in;
  const auto& ops = *in.ops;
  const auto& rigid = *in.rigid;
  const Eigen::Index n = retained;
  const Eigen::MatrixXd phi = sh.phi.leftCols(n);
  const double V = in.flight.V, rho = in.flight.rho, q = 0.5 * rho * V * V;
  const double S = in.geometry.S, c = in.geometry.c, b = in.geometry.b;
  // Residual flexibility of everything not retained (FLEXSTAB NM): G_ff - Phi Omega^-2 Phi^T.
  Eigen::MatrixXd Gr = Eigen::MatrixXd::Zero(in.free_free->rows(), in.free_free->cols());
  if (residual) {
    Gr = *in.free_free;
    for (Eigen::Index j = 0; j < n; ++j) Gr -= phi.col(j) * phi.col(j).transpose() / (sh.omega(j) * sh.omega(j));
  }
  const double qD = divergence_pressure(ops, Gr);
  const StaticElastic se(ops, Gr, q, qD, ElasticReference{in.condition, in.moment_reference});
  const CoefficientModel model = se.moved(in.moment_reference);
  Built out;
  out.residual_airplane = model.analyse(in.condition);
  StabilityResult& res = out.residual_airplane;
  const FlightCondition& fc = in.condition;
  // Stability axes turn with alpha, so C_L_alpha and C_D_alpha hold the reference force:
  // d/dalpha of (-C_X sin a + C_Z cos a) at fixed forces is minus the force's drag
  // component, of the drag component C_L. The residual airplane's reference lacks the
  // retained modes' static part; the whole airplane's (static-elastic free-free) is the one
  // that turns. The force's drag component is C_D - C_Dp with vortex forces; with linear
  // forces C_D holds the Trefftz-plane drag instead, so the pressure force of the missing
  // pressures (and the profile drag's change) is taken.
  {
    const double dCL = sh.reference.CL - res.coefficients.CL;
    double dDrag = sh.reference.CD - res.coefficients.CD;
    if (!aero::is_vortex(model.force_model()))
      dDrag = model.pressure_column_derivatives(fc, sh.p0 - model.pressures(fc))(1, 0) + sh.reference.CDv -
              res.coefficients.CDv;
    auto& v = res.derivatives.value;
    v(0, 0) -= dDrag;  // CL_alpha
    v(1, 0) += dCL;    // CD_alpha
  }

  // The residual flexibility's quasi-static response to a pressure column p (pressure loads).
  const Eigen::Index dofs = Gr.rows();
  const Eigen::PartialPivLU<Eigen::MatrixXd> K(Eigen::MatrixXd::Identity(dofs, dofs) - q * Gr * ops.Q);
  auto corrected = [&](const Eigen::MatrixXd& p) -> Eigen::MatrixXd {
    if (p.cols() == 0) return p;
    return p + ops.W * K.solve(q * Gr * (sh.load * p));
  };
  const Eigen::MatrixXd Xe = corrected(sh.eta.leftCols(n));
  const Eigen::MatrixXd Xvs = corrected(sh.rate_steady.leftCols(n));
  const Eigen::MatrixXd Xvr = sh.rates ? corrected(sh.rate_rate.leftCols(n)) : Eigen::MatrixXd::Zero(Xe.rows(), n);
  const Eigen::MatrixXd Xa = sh.rates ? corrected(sh.acceleration.leftCols(n)) : Eigen::MatrixXd::Zero(Xe.rows(), n);

  // The elastic states' coefficients on the airplane: the slopes and the normal velocity by
  // the force model (vortex forces: with their induced velocities), rate pressures by
  // pressure integration (as Table 4).
  GeneralizedAerodynamics& ga = out.aerodynamics;
  const bool vortex = aero::is_vortex(model.force_model());
  const Eigen::MatrixXd none;
  ga.coefficients_eta = n ? model.column_derivatives(fc, Xe, vortex ? rigid.induced_velocity(Xe) : none) : Eigen::MatrixXd(6, 0);
  ga.coefficients_rate = n ? Eigen::MatrixXd(model.column_derivatives(fc, Xvs, vortex ? rigid.induced_velocity(Xvs) : none) +
                                             model.pressure_column_derivatives(fc, Xvr))
                           : Eigen::MatrixXd(6, 0);
  ga.coefficients_acceleration = n ? model.pressure_column_derivatives(fc, Xa) : Eigen::MatrixXd(6, 0);
  // Generalized forces q Phi^T L dCp.
  const Eigen::MatrixXd LPhi = q * phi.transpose() * sh.load;
  ga.stiffness = LPhi * Xe;
  ga.damping = LPhi * (Xvs + Xvr);
  ga.inertia = LPhi * Xa;
  const Eigen::MatrixXd J = model.combination_jacobian(fc);
  ga.rigid_inputs = {"alpha", "beta", "p", "q", "r", "alpha_dot"};
  Eigen::MatrixXd rigid_p(Xe.rows(), 6);
  rigid_p.leftCols(5) = model.unit_dcp() * J.leftCols(5);
  // alpha-dot c/2V: rate pressures per unit (dc/dt) L / V times dc/dalpha 2 / cref.
  rigid_p.col(5) = model.has_rates() ? Eigen::VectorXd(model.unit_solutions().rate * J.col(0) * (2.0 / model.reference().cref))
                                     : Eigen::VectorXd::Zero(Xe.rows());
  ga.rigid = LPhi * rigid_p;
  // Speed: d/d(u/U0) of q Phi^T L p at fixed eta and rigid states, q -> q (1 + u/U0)^2 and
  // M -> M (1 + u/U0): 2 q Phi^T L p0 + q Phi^T L dp, with the pressures' change
  // dp = M dU/dM c0 + M dW/dM d0 + W G_r L (2 q p0 + q dp) (the residual part follows the
  // load), i.e. dp = corrected(M dU/dM c0 + M dW/dM d0 + 2 q W G_r L p0).
  if (sh.mach_pressures.size()) {
    const Eigen::VectorXd drive = sh.mach_pressures + 2.0 * q * (ops.W * (Gr * (sh.load * sh.p0)));
    const Eigen::VectorXd dp = corrected(drive);
    if (n > 0) ga.speed = LPhi * (2.0 * sh.p0 + dp);
    // The rigid rows' speed derivatives at fixed eta: the residual airplane's, about its own
    // reference (no retained mode's static part), plus the coefficients of the pressure
    // change it leaves out (dp against its own speed pressures). Exact with linear forces.
    if (n > 0 && out.residual_airplane.speed_derivatives) {
      const Eigen::MatrixXd x = dp - model.speed_pressures(fc);
      out.residual_airplane.speed_derivatives->value +=
          model.column_derivatives(fc, x, aero::is_vortex(model.force_model()) ? rigid.induced_velocity(x) : Eigen::MatrixXd());
    }
  }

  // E x' = F x, x = (u w q theta | beta p r phi | eta | eta'), SI.
  const Eigen::Index N = 8 + 2 * n;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(N, N), F = Eigen::MatrixXd::Zero(N, N);
  // Reference coefficients of the whole (static-elastic free-free) airplane; perturbation
  // derivatives of the residual airplane (at fixed eta).
  LongitudinalDerivatives lo_d = longitudinal_derivatives(res);
  lo_d.CL = sh.reference.CL, lo_d.CD = sh.reference.CD;
  const PlantEquations lon = longitudinal_equations(in.geometry, in.mass, in.flight, lo_d);
  const PlantEquations lat = lateral_equations(in.geometry, in.mass, in.flight, lateral_derivatives(res));
  E.block(0, 0, 4, 4) = lon.E, F.block(0, 0, 4, 4) = lon.F;
  E.block(4, 4, 4, 4) = lat.E, F.block(4, 4, 4, 4) = lat.F;
  // Forces and moments of the elastic states in stability axes (Etkin & Reid's X = -D,
  // Z = -L at the reference): rows u (X), w (Z), q (M), beta (Y), p (L), r (N).
  const std::pair<int, double> rows[6] = {{1, -q * S}, {0, -q * S}, {4, q * S}, {5, q * S * b}, {2, q * S * c}, {6, q * S * b}};
  // coefficient k = CL CD CY Cl Cm Cn -> (row, factor)
  for (int k = 0; k < 6; ++k) {
    const auto [row, f] = rows[k];
    for (Eigen::Index j = 0; j < n; ++j) {
      F(row, 8 + j) += f * ga.coefficients_eta(k, j);
      F(row, 8 + n + j) += f * ga.coefficients_rate(k, j);
      E(row, 8 + n + j) -= f * ga.coefficients_acceleration(k, j);
    }
  }
  // Modal equations: eta' = eta'; eta'' + 2 zeta omega eta' + omega^2 eta = generalized force.
  for (Eigen::Index j = 0; j < n; ++j) {
    E(8 + j, 8 + j) = 1, F(8 + j, 8 + n + j) = 1;
    const Eigen::Index r = 8 + n + j;
    for (Eigen::Index k = 0; k < n; ++k) {
      E(r, 8 + n + k) = (j == k ? 1.0 : 0.0) - ga.inertia(j, k);
      F(r, 8 + k) = ga.stiffness(j, k) - (j == k ? sh.omega(j) * sh.omega(j) : 0.0);
      F(r, 8 + n + k) = ga.damping(j, k) - (j == k ? 2.0 * sh.zeta(j) * sh.omega(j) : 0.0);
    }
    // Rigid states (stability axes): alpha = w / U, p-hat = p b / 2U, q-hat = q c / 2U,
    // r-hat = r b / 2U, alpha-dot-hat = w' c / 2U^2 (on the left, with the accelerations).
    F(r, 1) += ga.rigid(j, 0) / V;
    F(r, 4) += ga.rigid(j, 1);
    F(r, 5) += ga.rigid(j, 2) * b / (2 * V);
    F(r, 2) += ga.rigid(j, 3) * c / (2 * V);
    F(r, 6) += ga.rigid(j, 4) * b / (2 * V);
    E(r, 1) -= ga.rigid(j, 5) * c / (2 * V * V);
    if (ga.speed.size()) F(r, 0) += ga.speed(j) / V;  // per u = U0 (u/U0)
  }
  if (!E.allFinite() || !F.allFinite()) throw AnalysisError("residual-elastic dynamics: the equations are not finite");

  // Which modes go with which axis: a mode whose lateral forces and lateral-state loads are
  // below 1e-4 of its longitudinal ones is symmetric (and the reverse); a mode that is
  // neither couples the axes into one system. Not round-off alone: the eigensolver mixes a
  // symmetric and an antisymmetric mode of close frequencies by ~eps |K| / gap (2e-5 of the
  // coefficients measured on the test airplane), and a cross coupling e moves the roots by
  // O(e^2), so splitting below 1e-4 changes nothing visible.
  const double tol = 1e-4;
  std::vector<int> side(static_cast<std::size_t>(n), 0);  // +1 symmetric, -1 antisymmetric, 0 both
  bool coupled = false;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double w = sh.omega(j);
    Eigen::VectorXd cj(6);
    cj = ga.coefficients_eta.col(j).cwiseAbs() + w * ga.coefficients_rate.col(j).cwiseAbs() +
         w * w * ga.coefficients_acceleration.col(j).cwiseAbs();
    const double c_lon = std::max({cj(0), cj(1), cj(4)}), c_lat = std::max({cj(2), cj(3), cj(5)});
    const double g_lon = std::max({std::abs(ga.rigid(j, 0)), std::abs(ga.rigid(j, 3)), std::abs(ga.rigid(j, 5))});
    const double g_lat = std::max({std::abs(ga.rigid(j, 1)), std::abs(ga.rigid(j, 2)), std::abs(ga.rigid(j, 4))});
    if (c_lat <= tol * c_lon && g_lat <= tol * g_lon) side[static_cast<std::size_t>(j)] = +1;
    else if (c_lon <= tol * c_lat && g_lon <= tol * g_lat) side[static_cast<std::size_t>(j)] = -1;
    else if (c_lon + c_lat + g_lon + g_lat == 0.0) side[static_cast<std::size_t>(j)] = +1;  // no aerodynamics at all
    else coupled = true;
  }
  // Mode-mode aerodynamic coupling across the two sets also couples them.
  if (!coupled)
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index k = 0; k < n; ++k) {
        if (side[static_cast<std::size_t>(j)] == side[static_cast<std::size_t>(k)]) continue;
        const double cross = std::abs(ga.stiffness(j, k)) + sh.omega(k) * std::abs(ga.damping(j, k)) +
                             sh.omega(k) * sh.omega(k) * std::abs(ga.inertia(j, k));
        const double own = std::abs(ga.stiffness(j, j)) + sh.omega(j) * std::abs(ga.damping(j, j)) +
                           sh.omega(j) * sh.omega(j) * std::abs(ga.inertia(j, j));
        if (cross > tol * std::max(own, 1e-300)) coupled = true;
      }
  std::vector<std::pair<std::string, std::vector<int>>> sets;  // name, global state ids
  auto modal_ids = [&](int want) {
    std::vector<int> ids;
    for (Eigen::Index j = 0; j < n; ++j)
      if (want == 0 || side[static_cast<std::size_t>(j)] == want) ids.push_back(8 + static_cast<int>(j));
    const std::size_t m = ids.size();
    for (std::size_t k = 0; k < m; ++k) ids.push_back(ids[k] + static_cast<int>(n));
    return ids;
  };
  if (coupled) {
    std::vector<int> ids{0, 1, 2, 3, 4, 5, 6, 7};
    for (int id : modal_ids(0)) ids.push_back(id);
    sets.push_back({"coupled", ids});
  } else {
    std::vector<int> lo{0, 1, 2, 3}, la{4, 5, 6, 7};
    for (int id : modal_ids(+1)) lo.push_back(id);
    for (int id : modal_ids(-1)) la.push_back(id);
    sets.push_back({"longitudinal", lo});
    sets.push_back({"lateral-directional", la});
  }
  std::vector<int> numbers;
  for (Eigen::Index j = 0; j < n; ++j) numbers.push_back(in.options.modes[static_cast<std::size_t>(j)]);
  const char* rigid_states[8] = {"u [m/s]", "w [m/s]", "q [rad/s]", "theta [rad]", "beta [rad]", "p [rad/s]", "r [rad/s]", "phi [rad]"};
  for (const auto& [name, ids] : sets) {
    const Eigen::Index m = static_cast<Eigen::Index>(ids.size());
    Eigen::MatrixXd Es(m, m), Fs(m, m);
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index k = 0; k < m; ++k) Es(i, k) = E(ids[i], ids[k]), Fs(i, k) = F(ids[i], ids[k]);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(Es);
    if (!lu.isInvertible())
      throw AnalysisError("residual-elastic dynamics: the mass matrix of the " + name + " equations is singular");
    ResidualElasticSystem sys;
    sys.name = name;
    sys.A = lu.solve(Fs);
    if (!sys.A.allFinite()) throw AnalysisError("residual-elastic dynamics: the " + name + " plant matrix is not finite");
    for (int id : ids) {
      if (id < 8) sys.states.push_back(rigid_states[id]);
      else if (id < 8 + n) sys.states.push_back(fmt::format("eta_{} [sqrt(kg) m]", numbers[static_cast<std::size_t>(id - 8)]));
      else sys.states.push_back(fmt::format("eta_{}' [sqrt(kg) m/s]", numbers[static_cast<std::size_t>(id - 8 - n)]));
      if (id >= 8 && id < 8 + n) sys.modes.push_back(numbers[static_cast<std::size_t>(id - 8)]);
    }
    const Eigen::EigenSolver<Eigen::MatrixXd> es(sys.A, true);
    if (es.info() != Eigen::Success)
      throw AnalysisError("residual-elastic dynamics: the eigenvalue iteration of the " + name + " equations did not converge");
    sys.eigenvectors = es.eigenvectors();
    for (Eigen::Index i = 0; i < m; ++i) {
      const auto l = es.eigenvalues()(i);
      if (!std::isfinite(l.real()) || !std::isfinite(l.imag()))
        throw AnalysisError("residual-elastic dynamics: an eigenvalue is not finite");
      sys.roots.push_back(l);
    }
    std::vector<int> layout(ids.begin(), ids.end());
    // kinetic_energy / name_roots index modes by their place among the n retained.
    name_roots(sys, layout, in, numbers);
    out.systems.push_back(std::move(sys));
  }
  return out;
}

}  // namespace

ResidualElasticResult residual_elastic(const ResidualElasticInput& in) {
  if (!in.rigid || !in.ops || !in.coupling || !in.modes || !in.free_free)
    throw std::invalid_argument("residual_elastic: missing input");
  if (in.modes->rigid_count != 6)
    throw AnalysisError("residual-elastic dynamics: free-free modes (with the six rigid-body modes) are needed");
  const Shared sh = prepare(in);
  const int n = static_cast<int>(in.options.modes.size());
  Built full = build(sh, n, in.options.residual);
  ResidualElasticResult r;
  r.modes = in.options.modes;
  for (Eigen::Index j = 0; j < sh.omega.size(); ++j) r.frequency_hz.push_back(sh.omega(j) / (2 * std::numbers::pi));
  r.zeta = in.options.zeta;
  r.residual = in.options.residual;
  r.systems = std::move(full.systems);
  r.aerodynamics = std::move(full.aerodynamics);
  r.residual_airplane = std::move(full.residual_airplane);
  if (in.options.truncation_study)
    for (int k = 0; k <= n; ++k)
      for (bool res : {true, false}) {
        const Built b = (k == n && res == in.options.residual) ? Built{} : build(sh, k, res);
        TruncationRow row;
        row.retained = k;
        row.residual = res;
        const auto& systems = (k == n && res == in.options.residual) ? r.systems : b.systems;
        for (const auto& s : systems)
          for (const auto& m : s.named) row.roots.push_back({m.mode.name, m.mode.root});
        r.truncation.push_back(std::move(row));
      }
  // Validity of the low-frequency rate aerodynamics at each oscillatory root.
  const double c = in.geometry.c, V = in.flight.V;
  for (const auto& s : r.systems)
    for (const auto& m : s.named)
      if (m.mode.oscillatory) {
        const double k = std::abs(m.mode.root.imag()) * c / (2.0 * V);
        if (k > kLowFrequencyLimit)
          r.notes.push_back(fmt::format("warning: {}: reduced frequency k = omega_d c/(2V) = {:.3f} exceeds {:.2f}, the "
                                        "range of the low-frequency aerodynamics (first order in frequency): its "
                                        "unsteady terms are approximate there",
                                        m.mode.name, k, kLowFrequencyLimit));
      }
  if (!sh.rates)
    r.notes.push_back("the model has no rate aerodynamics: the elastic modes' aerodynamic damping is that of the points' "
                      "normal velocity alone (no rate-of-incidence pressures) and there is no aerodynamic inertia");
  if (!in.rigid->speed_step())
    r.notes.push_back("the model has no speed models: the speed perturbation does not load the modes, and the rigid "
                      "states have no speed derivatives");
  r.notes.push_back("the rigid states' derivatives are the residual airplane's (at fixed modal coordinates), about the "
                    "static-elastic free-free reference flight (its C_L, C_D, pressures and deflection)");
  if (aero::is_vortex(in.rigid->force_model()))
    r.notes.push_back("vortex forces: the elastic velocity is not in the onset flow of the forces on the airplane, and "
                      "the modes' residual response uses the pressure-load map");
  return r;
}

}  // namespace flexstab::analysis
