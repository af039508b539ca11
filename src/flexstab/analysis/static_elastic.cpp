#include "flexstab/analysis/static_elastic.hpp"

#include <cmath>
#include <fmt/format.h>

#include "flexstab/core/error.hpp"

namespace flexstab::analysis {

AeroelasticOperators::AeroelasticOperators(const RigidAerodynamics& r, const structure::AeroStructureCoupling& c,
                                           double length_scale)
    : rigid(r) {
  const Eigen::MatrixXd B = c.incidence(r.panels());
  const Eigen::MatrixXd L = c.load(r.panels(), length_scale);
  W = r.solve(B);
  if (!W.allFinite()) throw AnalysisError("elastic-incidence solution has non-finite values");
  Q = L * W;
  P = L * r.unit_dcp();
  if (r.force_model() == aero::ForceModel::vortex) VW = r.induced_velocity(W);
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
                             std::optional<double> divergence)
    : CoefficientModel(ops.rigid.panels(), ops.rigid.reference(), ops.rigid.mach(), ops.rigid.cdp()),
      q_(q),
      q_divergence_(divergence ? *divergence : divergence_pressure(ops, G)) {
  if (!(q >= 0.0)) throw AnalysisError(fmt::format("dynamic pressure {} Pa: expected >= 0", q));
  if (q >= q_divergence_)
    throw AnalysisError(fmt::format("dynamic pressure {:.6g} Pa is at or beyond the divergence dynamic "
                                    "pressure q_D = {:.6g} Pa (Mach {}): no static-elastic equilibrium",
                                    q, q_divergence_, ops.rigid.mach()));
  const Eigen::Index n = G.rows();
  const Eigen::MatrixXd K = Eigen::MatrixXd::Identity(n, n) - q * G * ops.Q;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
  unit_deflection_ = lu.solve(q * G * ops.P);
  if (!unit_deflection_.allFinite()) throw AnalysisError("static-elastic solution has non-finite values");
  UnitSolutions u = ops.rigid.unit_solutions();
  u.dcp += ops.W * unit_deflection_;
  if (u.forces == aero::ForceModel::vortex) u.velocity += ops.VW * unit_deflection_;
  set_unit_solutions(std::move(u));
  set_increments(ops.rigid.increments());
}

}  // namespace flexstab::analysis
