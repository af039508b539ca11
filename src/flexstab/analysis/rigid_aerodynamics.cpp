#include "flexstab/analysis/rigid_aerodynamics.hpp"

#include <chrono>

#include <cmath>
#include <stdexcept>

#include "flexstab/aero/force_point_velocity.hpp"
#include "flexstab/aero/mach_derivative.hpp"
#include "flexstab/aero/rate_influence.hpp"
#include <fmt/format.h>

#include "flexstab/core/error.hpp"
#include "flexstab/core/progress.hpp"

namespace flexstab::analysis {

double DerivativeTable::get(const std::string& output, const std::string& input) const {
  for (int r = 0; r < 6; ++r)
    if (output == outputs[r])
      for (std::size_t c = 0; c < inputs.size(); ++c)
        if (inputs[c] == input) return value(r, static_cast<Eigen::Index>(c));
  throw std::out_of_range("no derivative d" + output + "/d" + input);
}

CoefficientModel::CoefficientModel(const geometry::PanelSet& ps, const aero::Reference& ref, double mach,
                                   double cdp)
    : ps_(ps), ref_(ref), mach_(mach), cdp_(cdp) {}

CoefficientModel::CoefficientModel(const geometry::PanelSet& ps, const aero::Reference& ref, double mach,
                                   double cdp, UnitSolutions unit)
    : CoefficientModel(ps, ref, mach, cdp) {
  set_unit_solutions(std::move(unit));
}

RigidAerodynamics::RigidAerodynamics(const geometry::PanelSet& ps, const aero::Reference& ref,
                                     double mach, double cdp, const aero::AicOptions& opt,
                                     const aero::AeroCorrections& corrections, aero::ForceModel forces)
    : CoefficientModel(ps, ref, mach, cdp), aic_(ps, mach, opt), solver_(aic_, ps, corrections) {
  double seconds[5] = {0, 0, 0, 0, 0};  // unit solves, rates, Mach tangent, force points, velocities
  auto t = std::chrono::steady_clock::now();
  const auto lap = [&t](double& into) {
    const auto now = std::chrono::steady_clock::now();
    into += std::chrono::duration<double>(now - t).count();
    t = now;
  };
  const Eigen::MatrixXd rhs = aero::unit_right_hand_sides(ps, ref).columns;
  core::progress(core::Stage::solves, opt.rates ? "unit, rate and Mach-tangent solutions" : "unit solutions");
  Eigen::MatrixXd u = solver_.solve(rhs);
  lap(seconds[0]);
  Eigen::MatrixXd rate;
  if (opt.rates) {
    // The rate pressures of the same right-hand sides with the same (corrected) system,
    // before the pressure increments (data, not solutions of the system).
    aero::RateInfluenceOptions ro;
    ro.comm = &aic_.communicator();
    // Kept: the elastic modes' rate pressures use it later (rate_pressures).
    rate_operator_ = std::make_unique<const aero::RateInfluence>(
        ps, mach, [this](const Eigen::MatrixXd& b) { return solver_.solve(b); }, ro);
    rate = rate_operator_->rate_pressures(rhs, u);
    rate_seconds_[0] = rate_operator_->timings().kernels;
    rate_seconds_[1] = rate_operator_->timings().solve;
  }
  lap(seconds[1]);
  // The unit solutions' Mach tangent (speed derivatives, below), of the solutions alone
  // (the pressure increments are data, constant in M).
  const double h = opt.rates ? aero::mach_step(mach) : 0.0;
  const Eigen::MatrixXd du =
      h > 0.0 ? Eigen::MatrixXd(-solver_.solve(aero::aic_mach_derivative_times(ps, mach, u, &aic_.communicator())))
              : Eigen::MatrixXd();
  lap(seconds[2]);
  if (corrections.pressure_increment.size()) {
    if (corrections.pressure_increment.size() != u.rows())
      throw InputError("corrections", 0, "pressure increments", std::to_string(u.rows()) + " values (one per panel)",
                       std::to_string(corrections.pressure_increment.size()));
    // With the wind's x component, cos(alpha) cos(beta), as camber acts.
    u.col(aero::UnitRhs::wind) += corrections.pressure_increment;
  }
  UnitSolutions unit;
  unit.forces = forces;
  if (aero::is_vortex(forces)) {
    core::progress(core::Stage::forces, "vortex force points and their induced velocities");
    elements_ = std::make_shared<const aero::VortexElements>(aero::vortex_elements(ps, mach, &aic_.communicator()));
    unit.elements = elements_;
    lap(seconds[3]);
    unit.velocity = induced_velocity(u);
    lap(seconds[4]);
  }
  // Speed derivatives: the airplane at M +- h with the exact tangent of the unit solutions,
  // dU/dM = -A^-1 (dA/dM) U (aero/mach_derivative.hpp), one more solve; the force points'
  // velocities and the vortex elements (whose mean-normalwash terms depend on beta) at
  // M +- h. Central in M, so O(h^2).
  if (h > 0.0) {
    speed_step_ = h;
    mach_tangent_ = du;
    if (aero::is_vortex(forces))
      for (int side = 0; side < 2; ++side)
        speed_elements_[side] = std::make_shared<const aero::VortexElements>(
            aero::vortex_elements(ps, side == 0 ? mach + h : mach - h, &aic_.communicator()));
    lap(seconds[3]);
  }
  unit.dcp = std::move(u);
  unit.rate = std::move(rate);
  set_unit_solutions(std::move(unit));
  // After the unit solutions: speed_model() takes their force model.
  if (h > 0.0) set_speed_models(speed_model(+1, unit_dcp() + h * du), speed_model(-1, unit_dcp() - h * du));
  lap(seconds[4]);
  build_seconds_ = {{"aic_assembly", aic_.timings().assembly},
                    {"aic_factorization", aic_.timings().factorization},
                    {"unit_solves", seconds[0]},
                    {"rate_aerodynamics", seconds[1]},
                    {"mach_tangent", seconds[2]},
                    {"force_points", seconds[3]},
                    {"induced_velocity", seconds[4]}};
}

RigidAerodynamics::~RigidAerodynamics() = default;

Eigen::MatrixXd RigidAerodynamics::mach_tangent(const Eigen::MatrixXd& dcp) const {
  return -solver_.solve(aero::aic_mach_derivative_times(panels(), mach(), dcp, &aic_.communicator()));
}

std::shared_ptr<const CoefficientModel> RigidAerodynamics::speed_model(int side, Eigen::MatrixXd dcp, bool offset) const {
  if (speed_step_ <= 0.0) throw std::logic_error("speed_model: the model was built without speed models");
  const double m = side > 0 ? mach() + speed_step_ : mach() - speed_step_;
  UnitSolutions v;
  v.forces = force_model();
  v.dcp = std::move(dcp);
  v.offset = offset;
  if (aero::is_vortex(v.forces)) {
    v.elements = speed_elements_[side > 0 ? 0 : 1];
    v.velocity = aero::force_point_velocity(panels(), *v.elements, m, v.dcp, &aic_.communicator());
  }
  return std::make_shared<const CoefficientModel>(panels(), reference(), m, cdp(), std::move(v));
}

Eigen::MatrixXd RigidAerodynamics::rate_pressures(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& steady) const {
  if (!rate_operator_) throw std::logic_error("rate_pressures: the model was built without the rate aerodynamics");
  return rate_operator_->rate_pressures(rhs, steady);
}

void CoefficientModel::set_speed_models(std::shared_ptr<const CoefficientModel> plus,
                                        std::shared_ptr<const CoefficientModel> minus) {
  if (!plus != !minus) throw std::logic_error("set_speed_models: both models or neither");
  speed_plus_ = std::move(plus), speed_minus_ = std::move(minus);
}

Eigen::MatrixXd RigidAerodynamics::induced_velocity(const Eigen::MatrixXd& dcp) const {
  if (!elements_) throw std::logic_error("induced_velocity: the model has linear forces (no force points)");
  return aero::force_point_velocity(panels(), *elements_, mach(), dcp, &aic_.communicator());
}

Eigen::VectorXd moved_combination(const Eigen::VectorXd& c, const Eigen::Vector3d& d) {
  Eigen::VectorXd out = c;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = Eigen::Vector3d::Unit(k).cross(d);
    for (int j = 0; j < 3; ++j) out(aero::UnitRhs::wind + j) -= v(j) * c(aero::UnitRhs::rotation + k);
  }
  return out;
}

CoefficientModel CoefficientModel::moved(const Eigen::Vector3d& point) const {
  aero::Reference ref = ref_;
  ref.point = point;
  // rhs of rotation k about P': (e_k x (P - P')) . e = rhs_k + (e_k x d) . e with
  // d = P_old - P', and (v . e) = -sum_j v_j rhs_wind_j (aero/boundary_conditions.hpp).
  // The induced velocities of the unit solutions recombine the same way.
  UnitSolutions u = unit_;
  const Eigen::Vector3d d = ref_.point - point;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = Eigen::Vector3d::Unit(k).cross(d);
    for (int j = 0; j < 3; ++j) {
      u.dcp.col(aero::UnitRhs::rotation + k) -= v(j) * unit_.dcp.col(aero::UnitRhs::wind + j);
      if (u.velocity.size())
        u.velocity.col(aero::UnitRhs::rotation + k) -= v(j) * unit_.velocity.col(aero::UnitRhs::wind + j);
      // The rate operator is linear in (rhs, solution), which move together.
      if (u.rate.size()) u.rate.col(aero::UnitRhs::rotation + k) -= v(j) * unit_.rate.col(aero::UnitRhs::wind + j);
    }
  }
  CoefficientModel m(ps_, ref, mach_, cdp_, std::move(u));
  m.set_increments(increments_);
  if (speed_plus_)
    m.set_speed_models(std::make_shared<const CoefficientModel>(speed_plus_->moved(point)),
                       std::make_shared<const CoefficientModel>(speed_minus_->moved(point)));
  return m;
}

void CoefficientModel::set_increments(const CoefficientIncrements& inc) {
  increments_ = inc;
  inc0_.setZero();
  const Eigen::Index nstate = 5 + static_cast<Eigen::Index>(control_count());
  incd_ = Eigen::MatrixXd::Zero(7, nstate);
  std::vector<std::string> inputs = {"alpha", "beta", "p", "q", "r"};
  for (const auto& c : ps_.control_names) inputs.push_back(c);
  const char* outs[7] = {"CL", "CD", "CDi", "CY", "Cl", "Cm", "Cn"};
  for (const auto& [name, v] : inc.values) {
    bool ok = false;
    for (int o = 0; o < 7 && !ok; ++o) {
      if (o == 2) continue;  // CDi is computed, never incremented
      if (name == outs[o]) inc0_(o) += v, ok = true;
      for (std::size_t k = 0; k < inputs.size() && !ok; ++k)
        if (name == std::string(outs[o]) + "_" + inputs[k]) incd_(o, static_cast<Eigen::Index>(k)) += v, ok = true;
    }
    if (!ok) throw std::invalid_argument(name);
  }
}

void CoefficientModel::set_unit_solutions(UnitSolutions unit) {
  unit_ = std::move(unit);
  const Eigen::MatrixXd& u = unit_.dcp;
  if (!u.allFinite())
    throw AnalysisError("lifting-pressure solution has non-finite values at Mach " + std::to_string(mach_));
  profile_ = profile_drag_strips(ps_, ref_, u);
  const aero::ForceMaps maps = aero::build_force_maps(ps_, ref_);
  rf_.resize(0, 0), rm_.resize(0, 0);
  if (unit_.rate.size()) {
    if (unit_.rate.rows() != u.rows() || unit_.rate.cols() != u.cols())
      throw std::logic_error("rate pressures do not match the unit solutions");
    if (!unit_.rate.allFinite())
      throw AnalysisError("rate lifting pressures have non-finite values at Mach " + std::to_string(mach_));
    rf_ = maps.force * unit_.rate;
    rm_ = maps.moment * unit_.rate;
  }
  const Eigen::MatrixXd g = maps.circulation * u;
  h_ = g.transpose() * maps.trefftz * g;
  if (unit_.forces == aero::ForceModel::linear) {
    gf_ = maps.force * u;
    gm_ = maps.moment * u;
    ge_ = maps.nearfield * u;
    return;
  }
  if (!unit_.elements || unit_.velocity.cols() != u.cols())
    throw std::logic_error("vortex forces need the induced velocity of every unit solution");
  if (!unit_.velocity.allFinite())
    throw AnalysisError("induced velocity at the force points has non-finite values at Mach " + std::to_string(mach_));
  q_ = aero::vortex_force_forms(ps_, *unit_.elements, ref_, mach_, u, unit_.velocity);
}

// State layout: alpha beta phat qhat rhat delta_0 ... delta_{m-1}.
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1> CoefficientModel::combination(const T* s) const {
  using std::cos;
  using std::sin;
  const T alpha = s[0], beta = s[1];
  const std::size_t m = control_count();
  const Eigen::Index base = 6 + 3 * static_cast<Eigen::Index>(m) + (unit_.offset ? 1 : 0);
  Eigen::Matrix<T, Eigen::Dynamic, 1> c(base + unit_.extra);
  // Unit wind in geometry axes (x aft, y right, z up): the air moves aft, up for alpha > 0,
  // to the left for beta > 0.
  const T w[3] = {cos(alpha) * cos(beta), -sin(beta), sin(alpha) * cos(beta)};
  // Stability-axis rates to body rates, then to geometry axes (x and z reversed).
  const T ps = T(2.0 / ref_.bref) * s[2], qb = T(2.0 / ref_.cref) * s[3], rs = T(2.0 / ref_.bref) * s[4];
  const T pb = ps * cos(alpha) - rs * sin(alpha);
  const T rb = ps * sin(alpha) + rs * cos(alpha);
  const T om[3] = {-pb, qb, -rb};
  for (int k = 0; k < 3; ++k) {
    c(k) = w[k];
    c(3 + k) = om[k];
  }
  for (std::size_t q = 0; q < m; ++q)
    for (int k = 0; k < 3; ++k) c(6 + 3 * static_cast<Eigen::Index>(q) + k) = s[5 + q] * w[k];
  if (unit_.offset) c(base - 1) = T(1.0);  // the linearized elastic airplane's reference part
  for (Eigen::Index j = 0; j < unit_.extra; ++j) c(base + j) = s[5 + m + static_cast<std::size_t>(j)];
  return c;
}

namespace {
/// c^T H c without temporaries (evaluated many times per trim and per derivative table).
template <class T>
T quadratic(const Eigen::MatrixXd& H, const Eigen::Matrix<T, Eigen::Dynamic, 1>& c) {
  T sum(0.0);
  for (Eigen::Index j = 0; j < H.cols(); ++j) {
    T col(0.0);
    for (Eigen::Index i = 0; i < H.rows(); ++i) col += H(i, j) * c(i);
    sum += col * c(j);
  }
  return sum;
}
/// M c for a real 3 x k matrix.
template <class T>
Eigen::Matrix<T, 3, 1> apply3(const Eigen::MatrixXd& M, const Eigen::Matrix<T, Eigen::Dynamic, 1>& c) {
  Eigen::Matrix<T, 3, 1> r(T(0.0), T(0.0), T(0.0));
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (int i = 0; i < 3; ++i) r(i) += M(i, j) * c(j);
  return r;
}
}  // namespace

template <class T>
void CoefficientModel::evaluate(const T* s, T* out) const {
  using std::cos;
  using std::sin;
  const auto c = combination(s);
  const T alpha = s[0], beta = s[1];
  Eigen::Matrix<T, 3, 1> cf, cm;
  T cdi;
  if (unit_.forces == aero::ForceModel::linear) {
    cf = apply3(gf_, c);
    cm = apply3(gm_, c);
    const Eigen::Matrix<T, 3, 1> ce = apply3(ge_, c);
    const T w[3] = {cos(alpha) * cos(beta), -sin(beta), sin(alpha) * cos(beta)};
    cdi = mach_ < 1.0 ? quadratic(h_, c) : T(w[0] * ce(0) + w[1] * ce(1) + w[2] * ce(2));
  } else {
    for (int i = 0; i < 3; ++i) {
      cf(i) = quadratic(q_.force[i], c);
      cm(i) = quadratic(q_.moment[i], c);
    }
    // Drag along the x stability axis (as AVL), cos(alpha) aft and sin(alpha) up.
    cdi = cf(0) * cos(alpha) + cf(2) * sin(alpha);
  }
  // Profile drag (CDCL) of the strips, added to the forces and moments as AVL adds its
  // viscous strip forces (aero.f SFFORC); CDv is its part of CD, along the same axis.
  Eigen::Matrix<T, 3, 1> fv, mv;
  profile_drag_forces(profile_, c, fv, mv);
  const T cdv = fv(0) * cos(alpha) + fv(2) * sin(alpha);
  cf += fv;
  cm += mv;
  const T cl = -cf(0) * sin(alpha) + cf(2) * cos(alpha);
  const T clb = -cm(0) / T(ref_.bref), cmb = cm(1) / T(ref_.cref), cnb = -cm(2) / T(ref_.bref);
  out[0] = cl;
  out[1] = T(cdp_) + cdi + cdv;
  out[2] = cdi;
  out[3] = cf(1);
  out[4] = clb * cos(alpha) + cnb * sin(alpha);
  out[5] = cmb;
  out[6] = cnb * cos(alpha) - clb * sin(alpha);
  out[7] = cdv;
  if (!increments_.empty())
    for (int o = 0; o < 7; ++o) {
      out[o] += T(inc0_(o));
      for (Eigen::Index k = 0; k < incd_.cols(); ++k) out[o] += T(incd_(o, k)) * s[k];
    }
}

namespace {
std::vector<double> state_of(const FlightCondition& fc, std::size_t m) {
  if (!fc.delta.empty() && fc.delta.size() != m)
    throw std::invalid_argument("flight condition has the wrong number of control deflections");
  std::vector<double> s = {fc.alpha, fc.beta, fc.phat, fc.qhat, fc.rhat};
  for (std::size_t q = 0; q < m; ++q) s.push_back(fc.delta.empty() ? 0.0 : fc.delta[q]);
  return s;
}
Coefficients pack(const double* o) { return {o[0], o[1], o[2], o[3], o[4], o[5], o[6], o[7]}; }
}  // namespace

Coefficients CoefficientModel::coefficients(const FlightCondition& fc) const {
  const auto s = state_of(fc, control_count());
  double o[8];
  evaluate(s.data(), o);
  return pack(o);
}

Eigen::VectorXd CoefficientModel::combination(const FlightCondition& fc) const {
  const auto s = state_of(fc, control_count());
  return combination(s.data());
}

Eigen::VectorXd CoefficientModel::speed_pressures(const FlightCondition& fc) const {
  if (!speed_plus_) return {};
  const double f = mach_ / (speed_plus_->mach() - speed_minus_->mach());
  return f * (speed_plus_->pressures(fc) - speed_minus_->pressures(fc));
}

Eigen::MatrixXd CoefficientModel::combination_jacobian(const FlightCondition& fc) const {
  const auto s = state_of(fc, control_count());
  constexpr double h = 1e-30;
  using C = std::complex<double>;
  Eigen::MatrixXd J;
  for (std::size_t v = 0; v < s.size(); ++v) {
    std::vector<C> sc(s.begin(), s.end());
    sc[v] += C(0.0, h);
    const Eigen::VectorXcd c = combination(sc.data());
    if (v == 0) J.resize(c.size(), static_cast<Eigen::Index>(s.size()));
    J.col(static_cast<Eigen::Index>(v)) = c.imag() / h;
  }
  return J;
}

Eigen::VectorXd CoefficientModel::pressures(const FlightCondition& fc) const {
  return unit_.dcp * combination(fc);
}

StabilityResult CoefficientModel::analyse(const FlightCondition& fc) const {
  StabilityResult r;
  r.condition = fc;
  r.coefficients = coefficients(fc);
  FlightCondition zero;
  r.at_zero = coefficients(zero);
  const auto s = state_of(fc, control_count());
  r.derivatives.inputs = {"alpha", "beta", "p", "q", "r"};
  for (const auto& name : ps_.control_names) r.derivatives.inputs.push_back(name);
  r.derivatives.value.resize(6, static_cast<Eigen::Index>(s.size()));
  // Complex step: f'(x) = Im f(x + i h) / h exactly to rounding (Squire & Trapp 1998).
  constexpr double h = 1e-30;
  using C = std::complex<double>;
  for (std::size_t v = 0; v < s.size(); ++v) {
    std::vector<C> sc(s.begin(), s.end());
    sc[v] += C(0.0, h);
    C o[8];
    evaluate(sc.data(), o);
    const int map[6] = {0, 1, 3, 4, 5, 6};  // CL CD CY Cl Cm Cn
    for (int k = 0; k < 6; ++k) r.derivatives.value(k, static_cast<Eigen::Index>(v)) = o[map[k]].imag() / h;
  }
  if (mach_ < 1.0) {
    const Eigen::VectorXd c = combination(fc);
    r.CDi_trefftz = (c.transpose() * h_ * c)(0, 0);
    // The vortex forces' near-field drag converges to the Trefftz-plane drag (docs/theory.md,
    // "Forces"); far from it, the leading- and side-edge suction is under-resolved (pointed
    // tips converge slowly), and so are the side forces and yawing moments that come from it.
    const double cdi = r.coefficients.CDi, cdff = *r.CDi_trefftz;
    if (aero::is_vortex(unit_.forces) && cdff > 1e-5 && std::abs(cdi - cdff) > 0.05 * cdff)
      r.warnings.push_back(fmt::format(
          "near-field induced drag CDi {:.6f} differs from the Trefftz-plane CDff {:.6f} by {:.1f}% (more than 5%): "
          "the edge suction is under-resolved at this paneling (pointed tips converge slowly); refine, or run "
          "with --error-estimate",
          cdi, cdff, 100.0 * (cdi - cdff) / cdff));
  }
  if (rf_.size()) r.rate_derivatives = rate_derivatives(fc);
  if (speed_plus_) {
    // M dC/dM by the central difference of the two neighbouring airplanes (see the
    // constructor); increments are the same in both and cancel.
    const Coefficients p = speed_plus_->coefficients(fc), m = speed_minus_->coefficients(fc);
    const double f = mach_ / (speed_plus_->mach() - speed_minus_->mach());
    DerivativeTable t;
    t.inputs = {"u"};
    t.value.resize(6, 1);
    t.value << f * (p.CL - m.CL), f * (p.CD - m.CD), f * (p.CY - m.CY), f * (p.Cl - m.Cl), f * (p.Cm - m.Cm),
        f * (p.Cn - m.Cn);
    r.speed_derivatives = t;
  }
  const double cla = r.derivatives.get("CL", "alpha"), cma = r.derivatives.get("Cm", "alpha");
  const double scale = r.derivatives.value.cwiseAbs().maxCoeff();
  if (std::abs(cla) > 1e-12 * std::max(scale, 1.0)) r.x_np = ref_.point.x() - ref_.cref * cma / cla;
  return r;
}

Eigen::MatrixXd CoefficientModel::column_derivatives(const FlightCondition& fc, const Eigen::MatrixXd& dcp,
                                                     const Eigen::MatrixXd& velocity) const {
  if (dcp.rows() != unit_.dcp.rows()) throw std::logic_error("column_derivatives: columns do not match the panels");
  const bool vortex = unit_.forces != aero::ForceModel::linear;
  if (vortex && velocity.cols() != dcp.cols())
    throw std::logic_error("column_derivatives: vortex forces need the columns' induced velocity");
  UnitSolutions u = unit_;
  u.rate.resize(0, 0);
  u.extra = dcp.cols();
  u.dcp.conservativeResize(Eigen::NoChange, unit_.dcp.cols() + dcp.cols());
  u.dcp.rightCols(dcp.cols()) = dcp;
  if (vortex) {
    u.velocity.conservativeResize(Eigen::NoChange, unit_.velocity.cols() + dcp.cols());
    u.velocity.rightCols(dcp.cols()) = velocity;
  }
  const CoefficientModel m(ps_, ref_, mach_, cdp_, std::move(u));
  const auto s = state_of(fc, control_count());
  Eigen::MatrixXd out(6, dcp.cols());
  constexpr double h = 1e-30;
  using C = std::complex<double>;
  for (Eigen::Index j = 0; j < dcp.cols(); ++j) {
    std::vector<C> sc(s.begin(), s.end());
    sc.resize(s.size() + static_cast<std::size_t>(dcp.cols()), C(0.0));
    sc[s.size() + static_cast<std::size_t>(j)] = C(0.0, h);
    C o[8];
    m.evaluate(sc.data(), o);
    const int map[6] = {0, 1, 3, 4, 5, 6};  // CL CD CY Cl Cm Cn
    for (int k = 0; k < 6; ++k) out(k, j) = o[map[k]].imag() / h;
  }
  return out;
}

namespace {
/// Pressure-integration force and moment coefficients (geometry axes, per Sref, moments
/// about the reference point) to CL CD CY Cl Cm Cn in stability axes at alpha (as evaluate()).
Eigen::Matrix<double, 6, 1> stability_axes(const Eigen::Vector3d& cf, const Eigen::Vector3d& cm, double alpha,
                                           const aero::Reference& ref) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double clb = -cm(0) / ref.bref, cmb = cm(1) / ref.cref, cnb = -cm(2) / ref.bref;
  Eigen::Matrix<double, 6, 1> v;
  v << -cf(0) * sa + cf(2) * ca, cf(0) * ca + cf(2) * sa, cf(1), clb * ca + cnb * sa, cmb, cnb * ca - clb * sa;
  return v;
}
}  // namespace

Eigen::MatrixXd CoefficientModel::pressure_column_derivatives(const FlightCondition& fc, const Eigen::MatrixXd& dcp) const {
  if (dcp.rows() != unit_.dcp.rows()) throw std::logic_error("pressure_column_derivatives: columns do not match the panels");
  const aero::ForceMaps maps = aero::build_force_maps(ps_, ref_);
  const Eigen::MatrixXd f = maps.force * dcp, mo = maps.moment * dcp;
  Eigen::MatrixXd out(6, dcp.cols());
  for (Eigen::Index j = 0; j < dcp.cols(); ++j) out.col(j) = stability_axes(f.col(j), mo.col(j), fc.alpha, ref_);
  return out;
}

DerivativeTable CoefficientModel::rate_derivatives(const FlightCondition& fc) const {
  if (!rf_.size()) throw std::logic_error("rate_derivatives: the model has no rate aerodynamics");
  const auto s = state_of(fc, control_count());
  DerivativeTable t;
  t.inputs = {"alpha_dot", "beta_dot", "p_dot", "q_dot", "r_dot"};
  for (const auto& name : ps_.control_names) t.inputs.push_back(name + "_dot");
  t.value.resize(6, static_cast<Eigen::Index>(s.size()));
  // d(dCp)/d(s-hat-dot) = rate * (dc/ds) * (2 / l_s): s-hat-dot = (ds/dt) l_s / (2V) and the
  // rate pressures are per unit (dc/dt) L / V (UnitSolutions::rate). dc/ds by complex step.
  constexpr double h = 1e-30;
  using C = std::complex<double>;
  for (std::size_t v = 0; v < s.size(); ++v) {
    std::vector<C> sc(s.begin(), s.end());
    sc[v] += C(0.0, h);
    const Eigen::VectorXcd c = combination(sc.data());
    const double len = (v == 1 || v == 2 || v == 4) ? ref_.bref : ref_.cref;
    const Eigen::VectorXd dc = c.imag() / h * (2.0 / len);
    // Stability axes at alpha, as evaluate(): drag along the x stability axis.
    t.value.col(static_cast<Eigen::Index>(v)) = stability_axes(rf_ * dc, rm_ * dc, fc.alpha, ref_);
  }
  return t;
}

}  // namespace flexstab::analysis
