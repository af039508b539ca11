#include "flexstab/analysis/static_elastic.hpp"

#include <cmath>
#include <fmt/format.h>

#include "flexstab/core/error.hpp"

namespace flexstab::analysis {

AeroelasticOperators::AeroelasticOperators(const RigidAerodynamics& r, const structure::AeroStructureCoupling& c,
                                           double length_scale)
    : rigid(r) {
  const Eigen::MatrixXd B = c.incidence(r.panels());
  L = c.load(r.panels(), length_scale);
  W = r.solve(B);
  if (!W.allFinite()) throw AnalysisError("elastic-incidence solution has non-finite values");
  Q = L * W;
  P = L * r.unit_dcp();
  if (r.unit_solutions().rate.size()) Pr = L * r.unit_solutions().rate;
  if (r.speed_step() > 0.0) dW = r.mach_tangent(W);
  if (aero::is_vortex(r.force_model())) {
    VW = r.induced_velocity(W);
    const Eigen::Index n = static_cast<Eigen::Index>(r.panels().size());
    // Sparse: a beam spline moves each panel with the DOFs of one element.
    const double f = r.reference().sref * length_scale * length_scale;
    const Eigen::MatrixXd lt = f * c.translation.transpose();
    LT = lt.sparseView(0.0, 0.0);
    (void)n;
  }
}

double divergence_pressure(const AeroelasticOperators& ops, const Eigen::MatrixXd& G) {
  if (G.rows() != ops.Q.rows() || G.cols() != ops.Q.rows())
    throw std::invalid_argument("divergence_pressure: flexibility does not match the coupling");
  const Eigen::MatrixXd GQ = G * ops.Q;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(GQ, false);
  if (es.info() != Eigen::Success) throw AnalysisError("divergence eigenproblem did not converge");
  const double scale = es.eigenvalues().cwiseAbs().maxCoeff();
  double mu_max = 0.0;
  for (const auto& mu : es.eigenvalues())
    // A real positive eigenvalue; complex pairs are not static instabilities. 1/scale is
    // the dynamic pressure at which the strongest elastic effect is of order one; an
    // eigenvalue below 1e-6 of it (a q_D a million times that) is round-off of the
    // unloaded and rigid DOFs, not a divergence (a swept-back wing returns ~1e-9 there).
    if (mu.real() > 1e-6 * scale && std::abs(mu.imag()) <= 1e-8 * std::abs(mu)) mu_max = std::max(mu_max, mu.real());
  return mu_max > 0.0 ? 1.0 / mu_max : std::numeric_limits<double>::infinity();
}

StaticElastic::StaticElastic(const AeroelasticOperators& ops, const Eigen::MatrixXd& G, double q,
                             std::optional<double> divergence, const ElasticReference& reference)
    : CoefficientModel(ops.rigid.panels(), ops.rigid.reference(), ops.rigid.mach(), ops.rigid.cdp()),
      q_(q),
      q_divergence_(divergence ? *divergence : divergence_pressure(ops, G)) {
  if (!(q >= 0.0)) throw AnalysisError(fmt::format("dynamic pressure {} Pa: expected >= 0", q));
  if (q >= q_divergence_)
    throw AnalysisError(fmt::format("dynamic pressure {:.6g} Pa is at or beyond the divergence dynamic "
                                    "pressure q_D = {:.6g} Pa (Mach {}): no static-elastic equilibrium",
                                    q, q_divergence_, ops.rigid.mach()));
  const Eigen::Index n = G.rows();
  const UnitSolutions& rigid = ops.rigid.unit_solutions();
  if (rigid.forces == aero::ForceModel::linear) {
    const Eigen::MatrixXd K = Eigen::MatrixXd::Identity(n, n) - q * G * ops.Q;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
    unit_deflection_ = lu.solve(q * G * ops.P);
    if (!unit_deflection_.allFinite()) throw AnalysisError("static-elastic solution has non-finite values");
    UnitSolutions u = rigid;
    u.dcp += ops.W * unit_deflection_;
    // Rate pressures load the structure too: the quasi-static elastic response to them
    // (the static-elastic Table 4 columns).
    if (ops.Pr.size()) u.rate += ops.W * lu.solve(q * G * ops.Pr);
    if (ops.dW.size()) set_speed_tangent(ops, G, lu, u.dcp, unit_deflection_);
    set_unit_solutions(std::move(u));
    set_increments(ops.rigid.increments());
    return;
  }
  // Vortex forces: columns [rigid unit solutions | unit DOFs], state z = (c0, d).
  const Eigen::Index k = rigid.dcp.cols();
  Eigen::MatrixXd dcp(rigid.dcp.rows(), k + n), vel(rigid.velocity.rows(), k + n);
  dcp << rigid.dcp, ops.W;
  vel << rigid.velocity, ops.VW;
  const Eigen::Vector3d about = reference.rates_about.value_or(ops.rigid.reference().point);
  const Eigen::VectorXd c0 = moved_combination(ops.rigid.combination(reference.state), ops.rigid.reference().point - about);
  const auto& ps = ops.rigid.panels();
  const auto& ref = ops.rigid.reference();
  const auto& el = *rigid.elements;
  Eigen::VectorXd z(k + n);
  z.head(k) = c0;
  // Start from the linear-load-map solution, then Newton on d - q G F(c0, d) = 0.
  z.tail(n) = Eigen::PartialPivLU<Eigen::MatrixXd>(Eigen::MatrixXd::Identity(n, n) - q * G * ops.Q).solve(q * G * ops.P * c0);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::MatrixXd Jn;
  for (iterations_ = 1;; ++iterations_) {
    const aero::PanelForceJacobian pj = aero::vortex_panel_force_jacobian(ps, el, ref, ops.rigid.mach(), dcp, vel, z);
    const Eigen::VectorXd F = ops.LT * pj.force;
    Jn = ops.LT * pj.jacobian;
    lu.compute(Eigen::MatrixXd::Identity(n, n) - q * G * Jn.rightCols(n));
    const Eigen::VectorXd step = lu.solve(q * G * F - z.tail(n));
    z.tail(n) += step;
    if (!z.allFinite()) throw AnalysisError("static-elastic reference equilibrium has non-finite values");
    if (step.norm() <= 1e-12 * std::max(z.tail(n).norm(), 1e-300)) break;
    if (iterations_ >= 30)
      throw AnalysisError(fmt::format("static-elastic equilibrium with vortex forces did not converge in 30 Newton "
                                      "iterations at q = {:.6g} Pa (q_D = {:.6g} Pa)", q, q_divergence_));
  }
  // Linear about the reference: d = d0 + X (c - c0).
  const Eigen::MatrixXd X = lu.solve(q * G * Jn.leftCols(k));
  const Eigen::VectorXd d0 = z.tail(n) - X * c0;
  unit_deflection_.resize(n, k + 1);
  unit_deflection_ << X, d0;
  if (!unit_deflection_.allFinite()) throw AnalysisError("static-elastic solution has non-finite values");
  UnitSolutions u = rigid;
  u.offset = true;
  u.dcp.resize(dcp.rows(), k + 1);
  u.dcp << rigid.dcp + ops.W * X, ops.W * d0;
  u.velocity.resize(vel.rows(), k + 1);
  u.velocity << rigid.velocity + ops.VW * X, ops.VW * d0;
  // Rate pressures: their pressure loads (not vortex forces, as their forces are taken) on
  // the structure linearized at the reference; no rate part in the offset column.
  if (ops.Pr.size()) {
    u.rate.resize(dcp.rows(), k + 1);
    u.rate << rigid.rate + ops.W * lu.solve(q * G * ops.Pr), Eigen::VectorXd::Zero(dcp.rows());
  }
  if (ops.dW.size()) {
    // The speed tangent by the pressure-load map (see the header).
    const Eigen::PartialPivLU<Eigen::MatrixXd> lin(Eigen::MatrixXd::Identity(n, n) - q * G * ops.Q);
    set_speed_tangent(ops, G, lin, u.dcp, unit_deflection_);
  }
  set_unit_solutions(std::move(u));
  set_increments(ops.rigid.increments());
}

void StaticElastic::set_speed_tangent(const AeroelasticOperators& ops, const Eigen::MatrixXd& G,
                                      const Eigen::PartialPivLU<Eigen::MatrixXd>& K, const Eigen::MatrixXd& Ue,
                                      const Eigen::MatrixXd& X) {
  const RigidAerodynamics& rigid = ops.rigid;
  const double M = rigid.mach(), h = rigid.speed_step();
  // dU/dM of the rigid columns (the offset column, if any, has none: it is all elastic).
  Eigen::MatrixXd dU = Eigen::MatrixXd::Zero(Ue.rows(), Ue.cols());
  dU.leftCols(rigid.unit_mach_tangent().cols()) = rigid.unit_mach_tangent();
  const Eigen::MatrixXd direct = dU + ops.dW * X;
  const Eigen::MatrixXd dUe_dM = direct + ops.W * K.solve(q_ * G * (ops.L * direct));
  const Eigen::MatrixXd dUe_dq = ops.W * K.solve(G * (ops.L * Ue));
  const Eigen::MatrixXd T = M * dUe_dM + 2.0 * q_ * dUe_dq;
  if (!T.allFinite()) throw AnalysisError("static-elastic speed tangent has non-finite values");
  // An offset column (vortex forces' reference part) stays one in both.
  const bool offset = Ue.cols() > rigid.unit_mach_tangent().cols();
  set_speed_models(rigid.speed_model(+1, Ue + (h / M) * T, offset), rigid.speed_model(-1, Ue - (h / M) * T, offset));
}

}  // namespace flexstab::analysis
