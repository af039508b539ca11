// NM normal modes against closed forms (Blevins, Formulas for Natural Frequency and Mode
// Shape, 1979, tables 8-1 and 5-4):
// bending omega_n = (beta_n L)^2 sqrt(EI / (m L^4)); uniform torsion cantilever
// (2n - 1)(pi / 2L) sqrt(GJ / I_p), free-free (n pi / L) sqrt(GJ / I_p); Goland wing
// (Goland 1945, J. Appl. Mech. 12) coupled bending-torsion 7.66 Hz and 15.24 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "flexstab/core/error.hpp"
#include "flexstab/structure/beam_assembly.hpp"
#include "flexstab/structure/normal_modes.hpp"

using namespace flexstab;
using namespace flexstab::structure;

namespace {

constexpr double kPi = std::numbers::pi;

BeamProperties props(double EI1, double EI2, double GJ, double m, double Ia) {
  BeamProperties p;
  p.EI1 = EI1, p.EI2 = EI2, p.GJ = GJ, p.mass_per_length = m, p.pitch_inertia = Ia;
  return p;
}

BeamModel straight_beam(const Vec3& to, int n, const BeamProperties& p) {
  ElasticAxis a;
  a.name = "beam";
  for (int i = 0; i <= n; ++i) a.nodes.push_back(to * (double(i) / n));
  a.elements.assign(n, p);
  BeamModel m;
  m.add_axis(a);
  return m;
}

// Share of a mode's kinetic energy phi^T M phi carried by the given nodal components
// (all nodes are independent here, model DOF = 6 node + component).
double energy_share(const AssembledModel& a, const Eigen::VectorXd& phi, std::vector<int> comps) {
  const Eigen::VectorXd Mphi = a.M * phi;
  double part = 0.0;
  for (int i = 0; i < a.dof_count(); ++i)
    for (int c : comps)
      if (i % 6 == c) part += phi(i) * Mphi(i);
  return part / phi.dot(Mphi);
}

// Frequencies (rad/s) of the first `count` elastic modes dominated (> 99 %) by `comps`.
std::vector<double> family(const AssembledModel& a, const NormalModes& nm, std::vector<int> comps, int count) {
  std::vector<double> w;
  for (int k = nm.rigid_count; k < static_cast<int>(nm.omega.size()) && static_cast<int>(w.size()) < count; ++k)
    if (energy_share(a, nm.shapes.col(k), comps) > 0.99) w.push_back(nm.omega(k));
  return w;
}

// Beam along x, normal z: out-of-plane bending is w (comp 2) with slope th_y (comp 4); the
// in-plane stiffness is 100 x so the two planes do not share frequencies.
const double kEI = 2.0e6, kM = 12.0, kL = 8.0, kGJ = 1.0e6, kIp = 0.8;

}  // namespace

// Cubic bending elements with consistent mass converge as h^4. Measured (omega / exact - 1),
// modes 1-4: 20 elements +5.2e-8, +2.1e-6, +1.6e-5, +6.3e-5; 40 elements -6.5e-10, +1.3e-7,
// +1.0e-6, +4.0e-6 (ratio 15.8 for modes 2-4; mode 1 is at the 1e-9 precision of the
// tabulated beta L). Asserted: 40 elements within 1e-5, and the error ratio of modes 2-4
// above 12 (order > 3.6).
TEST(NormalModes, CantileverBendingConvergesAtFourthOrder) {
  const double bl[] = {1.87510407, 4.69409113, 7.85475744, 10.99554073};
  double err[2][4];
  for (int level : {0, 1}) {
    // Arrange
    const int n = 20 << level;
    const AssembledModel a = assemble(straight_beam(Vec3(kL, 0, 0), n, props(kEI, 100 * kEI, kGJ, kM, kIp)));
    // Act
    const NormalModes nm = cantilever_modes(a, 0);
    const auto w = family(a, nm, {2, 4}, 4);
    ASSERT_EQ(w.size(), 4u);
    for (int k = 0; k < 4; ++k)
      err[level][k] = w[k] / (bl[k] * bl[k] * std::sqrt(kEI / (kM * std::pow(kL, 4)))) - 1.0;
  }
  // Assert
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT(std::abs(err[1][k]), 1e-5) << "mode " << k;
    if (k > 0) EXPECT_GT(err[0][k] / err[1][k], 12.0) << "mode " << k << ": " << err[0][k] << " -> " << err[1][k];
  }
}

TEST(NormalModes, FreeFreeBendingAndRigidModes) {
  const double bl[] = {4.73004074, 7.85320462, 10.9956078, 14.1371655};
  for (int n : {20, 40}) {
    // Arrange
    const AssembledModel a = assemble(straight_beam(Vec3(kL, 0, 0), n, props(kEI, 100 * kEI, kGJ, kM, kIp)));
    // Act
    const NormalModes nm = free_free_modes(a);
    const auto w = family(a, nm, {2, 4}, 4);
    // Assert: the closed form within the h^4 error measured (20 elements: +2.2e-6, +1.6e-5,
    // +6.2e-5, +1.7e-4; 40: +1.4e-7, +1.0e-6, +4.0e-6, +1.1e-5), asserted 2.5e-4 and 2e-5;
    // six rigid modes at (numerically) zero, below 1e-6 of the first elastic frequency; all
    // modes mass-orthonormal (1e-10).
    ASSERT_EQ(w.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      const double exact = bl[k] * bl[k] * std::sqrt(kEI / (kM * std::pow(kL, 4)));
      EXPECT_NEAR(w[k] / exact, 1.0, n == 20 ? 2.5e-4 : 2e-5) << "mesh " << n << " mode " << k;
    }
    ASSERT_EQ(nm.rigid_count, 6);
    for (int k = 0; k < 6; ++k) EXPECT_LT(nm.omega(k), 1e-6 * nm.omega(6)) << "rigid " << k;
    const Eigen::MatrixXd I = nm.shapes.transpose() * a.M * nm.shapes;
    EXPECT_LT((I - Eigen::MatrixXd::Identity(I.rows(), I.cols())).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((a.K * nm.rigid_shapes()).norm(), 1e-6 * nm.omega(6) * nm.omega(6));
  }
}

// Linear torsion elements converge as h^2. Measured (omega / exact - 1), n = 1, 2, 3,
// cantilever / free-free: 60 elements +2.9e-5/+1.1e-4, +2.6e-4/+4.6e-4, +7.1e-4/+1.0e-3;
// 120 elements a quarter of that (ratio 3.8-4.0; 3.3 for the first free-free mode).
// Asserted: 60 elements within 1.5 x the measured error of each mode, and the ratio to 120
// elements above 3.5 (cantilever) and 3.0 (free-free).
TEST(NormalModes, TorsionCantileverAndFreeFreeConvergeAtSecondOrder) {
  const double c = std::sqrt(kGJ / kIp);
  double ec[2][3], ef[2][3];
  for (int level : {0, 1}) {
    // Arrange: stiff in bending so the twist modes come first.
    const AssembledModel a =
        assemble(straight_beam(Vec3(kL, 0, 0), 60 << level, props(1e3 * kEI, 1e3 * kEI, kGJ, kM, kIp)));
    // Act
    const auto wc = family(a, cantilever_modes(a, 0), {3}, 3);
    const auto wf = family(a, free_free_modes(a), {3}, 3);
    ASSERT_EQ(wc.size(), 3u);
    ASSERT_EQ(wf.size(), 3u);
    for (int n = 1; n <= 3; ++n) {
      ec[level][n - 1] = wc[n - 1] / ((2 * n - 1) * kPi / (2 * kL) * c) - 1.0;
      ef[level][n - 1] = wf[n - 1] / (n * kPi / kL * c) - 1.0;
    }
  }
  // Assert
  const double bound_c[] = {4.3e-5, 3.9e-4, 1.07e-3}, bound_f[] = {1.7e-4, 6.9e-4, 1.55e-3};
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::abs(ec[0][k]), bound_c[k]) << "cantilever n = " << k + 1;
    EXPECT_LT(std::abs(ef[0][k]), bound_f[k]) << "free-free n = " << k + 1;
    EXPECT_GT(ec[0][k] / ec[1][k], 3.5) << "cantilever n = " << k + 1;
    EXPECT_GT(ef[0][k] / ef[1][k], 3.0) << "free-free n = " << k + 1;
  }
}

TEST(NormalModes, GolandWingCoupledBendingTorsion) {
  // Arrange: Goland wing, semi-span 6.096 m along y, chord 1.8288 m, elastic axis at 33 %,
  // c.g. at 43 % chord (0.1 c aft of the axis), EI = 9.77e6, GJ = 0.99e6, m = 35.71 kg/m,
  // I_alpha = 8.64 kg m about the axis. Chordwise stiffness (not given) taken 100 x EI.
  const double c = 1.8288;
  BeamProperties p = props(9.77e6, 9.77e8, 0.99e6, 35.71, 8.64);
  p.cg_offset = Vec3(0.10 * c, 0, 0);
  const AssembledModel a = assemble(straight_beam(Vec3(0, 6.096, 0), 40, p));
  // Act: out-of-plane bending (w = comp 2, slope th_x = comp 3) and twist (th_y = comp 4).
  const NormalModes nm = cantilever_modes(a, 0, 12);
  const auto w = family(a, nm, {2, 3, 4}, 2);
  // Assert: Goland's exact solution of the coupled equations (M. Goland, "The flutter of a
  // uniform cantilever wing", J. Appl. Mech. 12, 1945, A197-A208), 7.66 and 15.24 Hz as
  // printed. Measured 7.6645 and 15.2539 Hz (+0.06%, +0.09%; 80 elements the same to 1e-4,
  // so this is the converged beam, and the rest is the 3-digit print). Asserted 0.2%.
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0] / (2 * kPi) / 7.66, 1.0, 0.002);
  EXPECT_NEAR(w[1] / (2 * kPi) / 15.24, 1.0, 0.002);
}

TEST(NormalModes, GolandWingWithLumpedDumbbellMasses) {
  // Arrange: as above with FLEXSTAB's lumped dumbbell (half of each element's section mass
  // at each node); the massless out-of-plane slopes are condensed out. Measured 7.6624 and
  // 15.2515 Hz on 40 elements (+0.03%, +0.08%; h^2 toward the consistent-mass values).
  // Asserted 0.2% of Goland.
  const double c = 1.8288;
  BeamProperties p = props(9.77e6, 9.77e8, 0.99e6, 35.71, 8.64);
  p.cg_offset = Vec3(0.10 * c, 0, 0);
  const AssembledModel a = assemble(straight_beam(Vec3(0, 6.096, 0), 40, p), MassFormulation::LumpedDumbbell);
  // Act
  const NormalModes nm = cantilever_modes(a, 0, 12);
  const auto w = family(a, nm, {2, 3, 4}, 2);
  // Assert
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0] / (2 * kPi) / 7.66, 1.0, 0.002);
  EXPECT_NEAR(w[1] / (2 * kPi) / 15.24, 1.0, 0.002);
  const Eigen::MatrixXd I = nm.shapes.transpose() * a.M * nm.shapes;
  EXPECT_LT((I - Eigen::MatrixXd::Identity(I.rows(), I.cols())).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(NormalModes, LumpedFreeFreeBeamConverges) {
  // Lumped mass converges as h^2: 1 % on 40 elements for the first four free-free modes.
  const double bl[] = {4.73004074, 7.85320462, 10.9956078, 14.1371655};
  const AssembledModel a = assemble(straight_beam(Vec3(kL, 0, 0), 40, props(kEI, 100 * kEI, kGJ, kM, kIp)),
                                    MassFormulation::LumpedDumbbell);
  const NormalModes nm = free_free_modes(a);
  const auto w = family(a, nm, {2, 4}, 4);
  ASSERT_EQ(w.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const double exact = bl[k] * bl[k] * std::sqrt(kEI / (kM * std::pow(kL, 4)));
    EXPECT_NEAR(w[k], exact, 0.01 * exact) << "mode " << k;
  }
  for (int k = 0; k < 6; ++k) EXPECT_LT(nm.omega(k), 1e-6 * nm.omega(6)) << "rigid " << k;
}

TEST(NormalModes, SingularMassIsReportedNotReturned) {
  // A fuselage-like line mass without pitch inertia has a massless twist: the eigenproblem
  // is not posed (M not positive definite) and must say so.
  const AssembledModel a = assemble(straight_beam(Vec3(kL, 0, 0), 4, props(kEI, kEI, kGJ, kM, 0.0)));
  EXPECT_THROW(free_free_modes(a), AnalysisError);
}
