// Empirical corrections (aero/corrections.hpp), each against an independent computation:
// AIC corrections by Sherman-Morrison-Woodbury against a dense solve of the modified
// full-aircraft matrix built entry by entry from the kernels; incidence factors, incidence
// increments and pressure increments against what linear theory says they must do to the
// coefficients; coefficient increments added exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexstab/aero/corrections.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/error.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

config::AvlGeometry small_wing() { return support::rectangular_wing(4.0, 3, 5); }

Eigen::MatrixXd dense_aic(const geometry::PanelSet& ps, double mach) {
  const Eigen::Index n = static_cast<Eigen::Index>(ps.size());
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) A(i, j) = aero::aic_entry(ps, mach, static_cast<int>(i), static_cast<int>(j));
  return A;
}

}  // namespace

TEST(Corrections, AicEntriesReplacedOnTheFactoredSystemEqualADenseSolveOfTheModifiedMatrix) {
  for (double mach : {0.4, 1.8}) {
    for (auto sym : {aero::SymmetryMode::Automatic, aero::SymmetryMode::Full}) {
      // Arrange
      const auto g = small_wing();
      const auto ps = geometry::build_panels(g);
      aero::AicOptions opt;
      opt.symmetry = sym;
      const aero::AicSystem aic(ps, mach, opt);
      aero::AeroCorrections c;
      c.aic = {{3, 3, 2.5, true}, {4, 17, 0.7, false}, {20, 1, -0.3, true}};
      Eigen::MatrixXd A = dense_aic(ps, mach);
      A(3, 3) = 2.5, A(4, 17) += 0.7, A(20, 1) = -0.3;
      const Eigen::MatrixXd rhs = aero::unit_right_hand_sides(ps, config::reference_of(g)).columns;
      // Act
      const aero::CorrectedSolver solver(aic, ps, c);
      const Eigen::MatrixXd x = solver.solve(rhs);
      // Assert: the same solution as LU of the modified dense matrix (the kernels' AIC).
      const Eigen::MatrixXd expected = A.partialPivLu().solve(rhs);
      EXPECT_LT((x - expected).norm(), 1e-10 * expected.norm()) << "Mach " << mach;
    }
  }
}

TEST(Corrections, IncidenceFactorScalesEverySolutionOfItsSurface) {
  const auto g = small_wing();
  const auto ps = geometry::build_panels(g);
  const auto ref = config::reference_of(g);
  aero::AeroCorrections c;
  c.incidence_factor = {{"wing", 0.9}};
  const analysis::RigidAerodynamics plain(ps, ref, 0.5), factored(ps, ref, 0.5, 0.0, {}, c);
  const double a = plain.analyse({}).derivatives.get("CL", "alpha");
  EXPECT_NEAR(factored.analyse({}).derivatives.get("CL", "alpha"), 0.9 * a, 1e-12 * a);
}

TEST(Corrections, IncidenceIncrementActsAsAnAngleOfAttack) {
  // Tilting a flat wing's normals by d: the zero-alpha wind sees sin(d) of incidence,
  // CL0 = sin(d) CL_alpha, and the alpha solution cos(d) of its rigid value.
  const auto g = small_wing();
  const double d = 1.5 * std::numbers::pi / 180.0;
  const auto ps = geometry::build_panels(g);
  auto tilted = geometry::build_panels(g);
  aero::AeroCorrections c;
  c.incidence_deg = {{"wing", 1.5}};
  aero::apply_incidence(tilted, c);
  const auto ref = config::reference_of(g);
  // The closed forms hold for FLEXSTAB's linear forces (force along the panel normal);
  // the boundary condition itself, and so the pressures, are the same for either model.
  const auto lin = aero::ForceModel::linear;
  const analysis::RigidAerodynamics plain(ps, ref, 0.5, 0.0, {}, {}, lin), inc(tilted, ref, 0.5, 0.0, {}, {}, lin);
  const double a = plain.analyse({}).derivatives.get("CL", "alpha");
  EXPECT_NEAR(inc.coefficients({}).CL, std::sin(d) * a, 1e-12 * a);
  EXPECT_NEAR(inc.analyse({}).derivatives.get("CL", "alpha"), std::cos(d) * a, 1e-12 * a);
  // Pressures at alpha = 0 of the tilted wing are those of the plain wing at alpha = d.
  analysis::FlightCondition at_d;
  at_d.alpha = d;
  const Eigen::VectorXd p_inc = inc.pressures({}), p_plain = plain.pressures(at_d);
  EXPECT_LT((p_inc - p_plain).cwiseAbs().maxCoeff(), 1e-12 * p_plain.cwiseAbs().maxCoeff());
  EXPECT_THROW(aero::surface_panels(ps, "tail"), InputError);
}

TEST(Corrections, PressureIncrementAddsItsForce) {
  // A uniform dCp = 0.2 on every panel of a flat wing adds CL = 0.2 (panel area = Sref).
  const auto g = small_wing();
  const auto ps = geometry::build_panels(g);
  aero::AeroCorrections c;
  c.pressure_increment = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(ps.size()), 0.2);
  const auto ref = config::reference_of(g);
  const analysis::RigidAerodynamics plain(ps, ref, 0.5), inc(ps, ref, 0.5, 0.0, {}, c);
  EXPECT_NEAR(inc.coefficients({}).CL - plain.coefficients({}).CL, 0.2, 1e-12);
  c.pressure_increment.resize(3);
  EXPECT_THROW(analysis::RigidAerodynamics(ps, ref, 0.5, 0.0, {}, c), InputError);
}

TEST(Corrections, CoefficientIncrementsAreAddedToEveryResult) {
  const auto g = small_wing();
  const auto ps = geometry::build_panels(g);
  analysis::RigidAerodynamics a(ps, config::reference_of(g), 0.5);
  const analysis::FlightCondition fc{0.05, 0, 0, 0.01, 0, {}};
  const auto before = a.analyse(fc);
  a.set_increments({{{"Cm", 0.01}, {"Cm_alpha", -0.1}, {"CL_q", 0.5}}});
  const auto after = a.analyse(fc);
  EXPECT_NEAR(after.coefficients.Cm - before.coefficients.Cm, 0.01 - 0.1 * 0.05, 1e-14);
  EXPECT_NEAR(after.coefficients.CL - before.coefficients.CL, 0.5 * 0.01, 1e-14);
  EXPECT_NEAR(after.derivatives.get("Cm", "alpha") - before.derivatives.get("Cm", "alpha"), -0.1, 1e-12);
  EXPECT_THROW(a.set_increments({{{"Cq_alpha", 1.0}}}), std::invalid_argument);
}
