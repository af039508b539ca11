// ESIC NASTRAN bulk-data reader. Closed forms (Timoshenko & Gere, Mechanics of Materials;
// Blevins, Formulas for Natural Frequency and Mode Shape, 1979, table 8-1): cantilever tip
// deflection P L^3 / (3 E I), tip rotation under torque T L / (G J); Euler-Bernoulli
// cantilever frequencies omega = (beta L)^2 sqrt(E I / (m L^4)), beta L = 1.87510407,
// 4.69409113. Cubic Hermite elements reproduce the static forms exactly (tolerance 1e-10
// relative); the frequencies are met to 0.5% with 20 elements (the deck's section also
// carries a rotary inertia rho (I1 + I2) about element z: -(beta r)^2 / 2 ~ -1.6e-3 on the
// 2nd x-z mode, measured).
// Mass properties are summed by hand (parallel axes) to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/structure/beam_assembly.hpp"
#include "flexstab/structure/flexibility.hpp"
#include "flexstab/structure/half_model.hpp"
#include "flexstab/structure/mass_properties.hpp"
#include "flexstab/structure/nastran_bulk.hpp"
#include "flexstab/structure/normal_modes.hpp"
#include "tests/support/nastran_decks.hpp"

using namespace flexstab;
using namespace flexstab::structure;

namespace {

std::string data(const std::string& f) { return std::string(FLEXSTAB_SOURCE_DIR) + "/tests/data/structure/" + f; }

// The decks' section (tests/data/structure/cantilever_*.bdf).
constexpr double kL = 10.0, kE = 7e10, kNu = 0.3, kRho = 2700.0, kA = 0.01, kI1 = 2e-5, kI2 = 8e-5, kJ = 5e-5;
const double kG = kE / (2.0 * (1.0 + kNu));

// Static response at grid `loaded` to a force/moment there, clamped at grid `clamped`.
Eigen::Matrix<double, 6, 1> tip_response(const BulkModel& b, int clamped, int loaded, const Eigen::Matrix<double, 6, 1>& load) {
  const AssembledModel a = assemble(b.beam);
  const int nl = b.node_of(loaded);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(a.dof_count());
  for (int c = 0; c < 6; ++c) F(a.model_dof(nl, c)) = load(c);
  const Eigen::VectorXd u = fixed_free_flexibility(a, b.node_of(clamped)) * F;
  Eigen::Matrix<double, 6, 1> r;
  for (int c = 0; c < 6; ++c) r(c) = u(a.model_dof(nl, c));
  return r;
}

Eigen::Matrix<double, 6, 1> unit(int c, double v) {
  Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
  f(c) = v;
  return f;
}

// Cantilever frequencies whose shapes move mostly along `dir` (1 = y, 2 = z), ascending.
std::vector<double> bending_frequencies(const BulkModel& b, int dir) {
  const AssembledModel a = assemble(b.beam);
  const NormalModes m = cantilever_modes(a, b.node_of(1), 12);
  std::vector<double> out;
  for (int k = 0; k < m.omega.size(); ++k) {
    double sy = 0, sz = 0, sx = 0, st = 0;
    for (int n = 0; n < static_cast<int>(a.block_node.size()); ++n) {
      sx += std::pow(m.shapes(6 * n, k), 2), sy += std::pow(m.shapes(6 * n + 1, k), 2);
      sz += std::pow(m.shapes(6 * n + 2, k), 2), st += std::pow(m.shapes(6 * n + 3, k), 2);
    }
    const double mine = dir == 1 ? sy : sz;
    if (mine > 10 * (sx + st + (dir == 1 ? sz : sy))) out.push_back(m.omega(k));
  }
  return out;
}

// A free-field cantilever deck with orientation vector text `v` (e.g. "0.,1.,0." or a G0).
std::string cantilever_deck(const std::string& v, int n = 10, const std::string& extra = "") {
  std::ostringstream s;
  s.precision(17);
  for (int i = 0; i <= n; ++i) s << "GRID," << i + 1 << ",," << kL * i / n << ",0.,0.\n";
  s << "MAT1,1,7.0E10,,0.3,2700.\nPBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\n";
  for (int i = 0; i < n; ++i) s << "CBAR," << i + 1 << ",1," << i + 1 << "," << i + 2 << "," << v << "\n";
  s << "SPC1,1,123456,1\n" << extra;
  return s.str();
}

}  // namespace

TEST(NastranBulk, FreeAndSmallFieldCantileverTipDeflection) {
  for (const char* file : {"cantilever_free.bdf", "cantilever_small.bdf"}) {
    // Arrange: v = (0, 0, 1) -> element z = x cross v = -y, y = z: plane 1 (I1) is x-z.
    const BulkModel b = read_nastran_bulk(data(file));
    ASSERT_EQ(b.grids.size(), 21u) << file;
    const double P = 1000.0, T = 500.0;
    // Act
    const double wz = tip_response(b, 1, 21, unit(2, P))(2);
    const double wy = tip_response(b, 1, 21, unit(1, P))(1);
    const double tx = tip_response(b, 1, 21, unit(3, T))(3);
    // Assert: deflection along z resisted by E I1, along y by E I2, twist by G J.
    EXPECT_NEAR(wz, P * std::pow(kL, 3) / (3 * kE * kI1), 1e-10 * std::abs(wz)) << file;
    EXPECT_NEAR(wy, P * std::pow(kL, 3) / (3 * kE * kI2), 1e-10 * std::abs(wy)) << file;
    EXPECT_NEAR(tx, T * kL / (kG * kJ), 1e-10 * std::abs(tx)) << file;
    EXPECT_TRUE(b.warnings.empty()) << b.warnings.front();
    ASSERT_EQ(b.spcs.size(), 1u);
    EXPECT_EQ(b.spcs[0].components, "123456");
  }
}

TEST(NastranBulk, CantileverFrequenciesMatchEulerBernoulli) {
  for (const char* file : {"cantilever_free.bdf", "cantilever_small.bdf"}) {
    // Arrange
    const BulkModel b = read_nastran_bulk(data(file));
    const double m = kRho * kA;
    // Act
    const std::vector<double> wz = bending_frequencies(b, 2), wy = bending_frequencies(b, 1);
    // Assert
    ASSERT_GE(wz.size(), 2u);
    ASSERT_GE(wy.size(), 2u);
    const double bl[2] = {1.87510407, 4.69409113};
    for (int k = 0; k < 2; ++k) {
      const double ez = bl[k] * bl[k] * std::sqrt(kE * kI1 / (m * std::pow(kL, 4)));
      const double ey = bl[k] * bl[k] * std::sqrt(kE * kI2 / (m * std::pow(kL, 4)));
      EXPECT_NEAR(wz[k], ez, 5e-3 * ez) << file << " z mode " << k + 1 << " error " << wz[k] / ez - 1;
      EXPECT_NEAR(wy[k], ey, 5e-3 * ey) << file << " y mode " << k + 1 << " error " << wy[k] / ey - 1;
      std::printf("%s mode %d: z %.6e (exact %.6e, %.2e), y %.6e (exact %.6e, %.2e)\n", file, k + 1, wz[k], ez,
                  wz[k] / ez - 1, wy[k], ey, wy[k] / ey - 1);
    }
  }
}

TEST(NastranBulk, OrientationVectorAndG0PutI1InThePlaneOfV) {
  // Arrange: v = (0, 1, 0): element z = x cross y = z, y = y: I1 now resists deflection
  // along y. The same by G0, a grid at (0, 1, 0) (direction GA -> G0 is not constant along
  // the beam, but always in the x-y plane: the plane is the same).
  const double P = 1000.0;
  const BulkModel bv = parse_nastran_bulk(cantilever_deck("0.,1.,0."), "v deck");
  const BulkModel bg = parse_nastran_bulk(cantilever_deck("99", 10, "GRID,99,,0.,1.,0.\n"), "G0 deck");
  for (const BulkModel* b : {&bv, &bg}) {
    // Act
    const double wy = tip_response(*b, 1, 11, unit(1, P))(1);
    const double wz = tip_response(*b, 1, 11, unit(2, P))(2);
    // Assert
    EXPECT_NEAR(wy, P * std::pow(kL, 3) / (3 * kE * kI1), 1e-10 * wy);
    EXPECT_NEAR(wz, P * std::pow(kL, 3) / (3 * kE * kI2), 1e-10 * wz);
  }
}

TEST(NastranBulk, Conm2OffsetsCoordinateSystemsAndRigidSatelliteGiveHandMassProperties) {
  // Arrange: a massless beam (RHO = 0) x = 0..2; CONM2 1 at grid 2 with offset and a full
  // inertia (I21, I31, I32 entered as products: tensor off-diagonals -I21 ...); CONM2 2 at
  // grid 1 with CID 5 (local x = basic y, local y = -basic x); an engine grid 10 on no
  // element, tied to grid 3 by RBE2, with CONM2 3 given by its c.g. in basic (CID = -1).
  const std::string deck =
      "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,2.,0.,0.\nGRID,10,,1.5,2.,-1.\n"
      "MAT1,1,7.0E10,,0.3,0.\nPBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\n"
      "CBAR,1,1,1,2,0.,0.,1.\nCBAR,2,1,2,3,0.,0.,1.\n"
      "CONM2,11,2,,50.,0.1,0.2,-0.3\n,2.,0.3,3.,0.1,0.2,4.\n"
      "CORD2R,5,,0.,0.,0.,0.,0.,1.\n,0.,1.,0.\n"
      "CONM2,12,1,5,20.,0.5,0.,0.\n,1.,,2.,,,3.\n"
      "RBE2,20,3,123456,10\n"
      "CONM2,13,10,-1,100.,1.6,2.,-1.5\n";
  // Act
  const BulkModel b = parse_nastran_bulk(deck, "conm2 deck");
  const MassProperties p = mass_properties(assemble(b.beam));
  // Assert
  const double m1 = 50, m2 = 20, m3 = 100;
  const Vec3 c1(1.1, 0.2, -0.3), c2(0.0, 0.5, 0.0), c3(1.6, 2.0, -1.5);
  Mat3 J1, J2, J3 = Mat3::Zero();
  J1 << 2.0, -0.3, -0.1, -0.3, 3.0, -0.2, -0.1, -0.2, 4.0;
  J2 = Vec3(2.0, 1.0, 3.0).asDiagonal();  // I11 about local x = basic y, I22 about basic x
  const double M = m1 + m2 + m3;
  const Vec3 cg = (m1 * c1 + m2 * c2 + m3 * c3) / M;
  auto steiner = [&](double m, const Vec3& c) {
    const Vec3 r = c - cg;
    return Mat3(m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()));
  };
  const Mat3 J = J1 + J2 + J3 + steiner(m1, c1) + steiner(m2, c2) + steiner(m3, c3);
  EXPECT_NEAR(p.mass, M, 1e-12 * M);
  EXPECT_LT((p.cg - cg).norm(), 1e-12);
  EXPECT_LT((p.inertia - J).cwiseAbs().maxCoeff(), 1e-10 * J.cwiseAbs().maxCoeff());
  EXPECT_EQ(b.grids.at(10).node, -1);
  EXPECT_EQ(b.grids.at(10).attached_to, b.node_of(3));
}

TEST(NastranBulk, WtmassScalesAllMass) {
  // Arrange: the same cantilever with a tip CONM2, without and with PARAM,WTMASS,0.25.
  const std::string tip = "CONM2,100,11,,5.,,,\n,1.,,1.,,,1.\n";
  const BulkModel b1 = parse_nastran_bulk(cantilever_deck("0.,0.,1.", 10, tip), "wtmass 1");
  const BulkModel b4 = parse_nastran_bulk(cantilever_deck("0.,0.,1.", 10, tip + "PARAM,WTMASS,0.25\n"), "wtmass 0.25");
  // Act
  const AssembledModel a1 = assemble(b1.beam), a4 = assemble(b4.beam);
  const double w1 = cantilever_modes(a1, 0, 1).omega(0), w4 = cantilever_modes(a4, 0, 1).omega(0);
  // Assert: M -> M / 4, omega -> 2 omega; mass 0.25 (rho A L + 5).
  EXPECT_NEAR(mass_properties(a4).mass, 0.25 * (kRho * kA * kL + 5.0), 1e-12 * 300);
  EXPECT_NEAR(w4 / w1, 2.0, 1e-10);
  EXPECT_DOUBLE_EQ(b4.wtmass, 0.25);
}

// The same cantilever (CBAR, MAT1 with RHO, PBAR with NSM, a tip CONM2 with offset and
// inertia) written in SI, in inch-lbf-s with its masses in pounds and WTMASS = 1/386.0886,
// and in ft-slug. Constants (NIST SP 811, 2008, appendix B): 1 in = 0.0254 m exactly,
// 1 ft = 0.3048 m, 1 lbf = 0.45359237 kg x 9.80665 m/s^2 = 4.4482216152605 N; the deck mass
// unit lbf s^2/in (snail) = 4.4482216152605 / 0.0254 kg, the slug 4.4482216152605 / 0.3048 kg.
// The inch deck's "pounds" are m_SI / (snail WTMASS): with 386.0886 in/s^2 for g0
// (9.80665 / 0.0254 = 386.08858...) they are pounds to 4e-8. After to_si the frequencies
// and the fixed-free flexibility agree to 1e-10 (they differ by the rounding of the unit
// factors only).
TEST(NastranBulk, DeckInInchesOrFeetConvertsToTheSameStructure) {
  struct Units {
    const char* name;
    double L, F, m;  // SI per deck unit: length, force, mass (after WTMASS)
    double wtmass;
  };
  const double lbf = 0.45359237 * 9.80665;
  const Units systems[] = {{"SI", 1.0, 1.0, 1.0, 1.0},
                           {"in-lbf", 0.0254, lbf, lbf / 0.0254, 1.0 / 386.0886},
                           {"ft-slug", 0.3048, lbf, lbf / 0.3048, 1.0}};
  const double nsm = 3.0, tip_mass = 12.0, tip_I = 4.0;  // kg/m, kg, kg m^2
  std::vector<Eigen::VectorXd> omegas;
  std::vector<Eigen::MatrixXd> flex;
  double raw_inch_flex = 0.0;
  for (const auto& u : systems) {
    // Arrange: the SI values divided by the deck unit (masses also by WTMASS).
    const double mass = u.m * u.wtmass;
    std::ostringstream d;
    d.precision(17);
    const int n = 10;
    for (int i = 0; i <= n; ++i) d << "GRID," << i + 1 << ",," << kL * i / n / u.L << ",0.,0.\n";
    d << "MAT1,1," << kE / (u.F / (u.L * u.L)) << ",," << kNu << "," << kRho / (mass / std::pow(u.L, 3)) << "\n";
    d << "PBAR,1,1," << kA / std::pow(u.L, 2) << "," << kI1 / std::pow(u.L, 4) << "," << kI2 / std::pow(u.L, 4) << ","
      << kJ / std::pow(u.L, 4) << "," << nsm / (mass / u.L) << "\n";
    for (int i = 0; i < n; ++i) d << "CBAR," << i + 1 << ",1," << i + 1 << "," << i + 2 << ",0.,0.,1.\n";
    d << "CONM2,100,11,," << tip_mass / mass << ",," << 0.2 / u.L << "," << 0.1 / u.L << "\n,"
      << tip_I / (mass * u.L * u.L) << ",," << tip_I / (mass * u.L * u.L) << ",,," << tip_I / (mass * u.L * u.L) << "\n";
    if (u.wtmass != 1.0) d << "PARAM,WTMASS," << u.wtmass << "\n";
    // Act
    const BulkModel deck = parse_nastran_bulk(d.str(), u.name);
    const BulkModel b = to_si(deck, core::unit_system(u.name));
    if (std::string(u.name) == "in-lbf")
      raw_inch_flex = fixed_free_flexibility(assemble(deck.beam), deck.node_of(1)).cwiseAbs().maxCoeff();
    const AssembledModel a = assemble(b.beam);
    omegas.push_back(cantilever_modes(a, b.node_of(1), 8).omega);
    flex.push_back(fixed_free_flexibility(a, b.node_of(1)));
    EXPECT_NEAR(b.grids.at(11).position.x(), kL, 1e-13 * kL) << u.name;
  }
  // Assert
  for (std::size_t k = 1; k < omegas.size(); ++k) {
    EXPECT_LT((omegas[k] - omegas[0]).cwiseAbs().maxCoeff(), 1e-10 * omegas[0].maxCoeff()) << systems[k].name;
    EXPECT_LT((flex[k] - flex[0]).cwiseAbs().maxCoeff(), 1e-10 * flex[0].cwiseAbs().maxCoeff()) << systems[k].name;
  }
  // And the deck really was in other units: read as SI, the inch deck is another structure
  // (its frequencies are the same in any consistent system; its flexibility is not).
  EXPECT_GT(std::abs(raw_inch_flex / flex[0].cwiseAbs().maxCoeff() - 1.0), 0.1);
}

TEST(NastranBulk, Rbe2AndRbarJoinTwoBeamsRigidly) {
  // Arrange: beam 1 x = 0..4 (grids 1-9), rigid link 9 -> 10 over x = 4..5, beam 2 x = 5..9
  // (grids 10-18); tip load P along z at grid 18. Unit-load method: w = P / (3 E I1)
  // [L^3 - (L - L1)^3 + L2^3] with L = 9, L1 = L2 = 4 (the rigid segment does not bend).
  // QRG RBAR remark: CMA and CMB blank make every DOF not in CNA/CNB dependent, so the last
  // form (CNB blank) is the same link as the second.
  for (const std::string link : {"RBE2,100,9,123456,10\n", "RBAR,100,9,10,123456,,,123456\n", "RBAR,100,9,10,123456\n"}) {
    std::ostringstream s;
    for (int i = 0; i < 9; ++i) s << "GRID," << i + 1 << ",," << 0.5 * i << ",0.,0.\n";
    for (int i = 0; i < 9; ++i) s << "GRID," << i + 10 << ",," << 5.0 + 0.5 * i << ",0.,0.\n";
    s << "MAT1,1,7.0E10,,0.3,2700.\nPBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\n";
    for (int i = 0; i < 8; ++i) s << "CBAR," << i + 1 << ",1," << i + 1 << "," << i + 2 << ",0.,0.,1.\n";
    for (int i = 0; i < 8; ++i) s << "CBAR," << i + 11 << ",1," << i + 10 << "," << i + 11 << ",0.,0.,1.\n";
    s << link;
    const BulkModel b = parse_nastran_bulk(s.str(), "rigid link deck");
    const double P = 1000.0;
    // Act
    const double w = tip_response(b, 1, 18, unit(2, P))(2);
    // Assert
    const double exact = P / (3 * kE * kI1) * (729.0 - 125.0 + 64.0);
    EXPECT_NEAR(w, exact, 1e-10 * exact) << link;
  }
}

TEST(NastranBulk, JunctionGridSplitsAxesAndJoinsThem) {
  // Arrange: main beam along x (grids 1-5, x = 0..4) with a branch along y from grid 3
  // (x = 2) to grid 7 (y = 2): grid 3 joins three elements. Load P along z at grid 7:
  // w = P a^3 / (3 E I1) + P b^2 a / (G J) + P b^3 / (3 E I1), a = 2, b = 2 (main-beam
  // bending and torsion to the junction, then branch bending). v = (0, 0, 1) on both.
  const std::string deck =
      "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,2.,0.,0.\nGRID,4,,3.,0.,0.\nGRID,5,,4.,0.,0.\n"
      "GRID,6,,2.,1.,0.\nGRID,7,,2.,2.,0.\n"
      "MAT1,1,7.0E10,,0.3,2700.\nPBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\n"
      "CBAR,1,1,1,2,0.,0.,1.\nCBAR,2,1,2,3,0.,0.,1.\nCBAR,3,1,3,4,0.,0.,1.\nCBAR,4,1,4,5,0.,0.,1.\n"
      "CBAR,5,1,3,6,0.,0.,1.\nCBAR,6,1,6,7,0.,0.,1.\n";
  // Act
  const BulkModel b = parse_nastran_bulk(deck, "junction deck");
  const double P = 100.0, a = 2.0, l = 2.0;
  const double w = tip_response(b, 1, 7, unit(2, P))(2);
  // Assert
  const double exact = P * a * a * a / (3 * kE * kI1) + P * l * l * a / (kG * kJ) + P * l * l * l / (3 * kE * kI1);
  EXPECT_NEAR(w, exact, 1e-10 * exact);
  EXPECT_EQ(b.beam.axis_count(), 3);
}

TEST(NastranBulk, UnsupportedCardsAreListedInOneWarning) {
  // Arrange
  const std::string extra =
      "PSHELL,10,1,0.002\nCQUAD4,50,10,1,2,3,4\nCQUAD4,51,10,2,3,4,5\nEIGRL,1,,,6\nPARAM,COUPMASS,1\n";
  // Act
  const BulkModel b = parse_nastran_bulk(cantilever_deck("0.,0.,1.", 4, extra), "deck with shells");
  // Assert
  ASSERT_EQ(b.warnings.size(), 1u);
  const std::string& w = b.warnings[0];
  EXPECT_NE(w.find("PSHELL (1)"), std::string::npos) << w;
  EXPECT_NE(w.find("CQUAD4 (2)"), std::string::npos) << w;
  EXPECT_NE(w.find("EIGRL (1)"), std::string::npos) << w;
  EXPECT_NE(w.find("PARAM,COUPMASS (1)"), std::string::npos) << w;
}

TEST(NastranBulk, MissingPbarIsAnInputErrorNamingTheLine) {
  // Arrange: CBAR 3 (line 9 of the deck) names PBAR 99.
  std::string deck = cantilever_deck("0.,0.,1.", 4);
  const std::string bad = "CBAR,3,1,3,4,0.,0.,1.";
  const std::size_t at = deck.find(bad);
  ASSERT_NE(at, std::string::npos);
  deck.replace(at, bad.size(), "CBAR,3,99,3,4,0.,0.,1.");
  // Act / Assert
  try {
    parse_nastran_bulk(deck, "bad deck");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad deck");
    EXPECT_EQ(e.line(), 10);
    EXPECT_NE(std::string(e.what()).find("PBAR"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CBAR 3"), std::string::npos) << e.what();
  }
}

TEST(NastranBulk, RefusedFeaturesAreInputErrors) {
  // Offsets, pin flags, a CD frame, an unknown grid, a MAT1 without G or NU.
  const std::string base = "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nMAT1,1,7.0E10,,0.3,2700.\nPBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\n";
  EXPECT_THROW(parse_nastran_bulk(base + "CBAR,1,1,1,2,0.,0.,1.\n,,,0.,0.,0.1\n", "offset"), InputError);
  EXPECT_THROW(parse_nastran_bulk(base + "CBAR,1,1,1,2,0.,0.,1.\n,456\n", "pin"), InputError);
  EXPECT_THROW(parse_nastran_bulk(base + "CBAR,1,1,1,3,0.,0.,1.\n", "unknown grid"), InputError);
  EXPECT_THROW(parse_nastran_bulk("GRID,1,,0.,0.,0.,7\n" + base.substr(17) + "CBAR,1,1,1,2,0.,0.,1.\n", "cd"), InputError);
  EXPECT_THROW(parse_nastran_bulk("GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nMAT1,1,7.0E10\nPBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\n"
                                  "CBAR,1,1,1,2,0.,0.,1.\n",
                                  "no G"),
               InputError);
  EXPECT_THROW(parse_nastran_bulk(base + "CBAR,1,1,1,2,1.,0.,0.\n", "v along the bar"), InputError);
}

TEST(NastranBulk, PoissonsRatioOutsideItsStableRangeIsRefused) {
  // An isotropic material needs -1 < nu <= 0.5 (positive definite elasticity), given on the
  // card or implied by E = 2 (1 + nu) G (QRG MAT1 remarks). Issue 11: accepted before.
  const std::string grids = "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n";
  const std::string rest = "PBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\nCBAR,1,1,1,2,0.,0.,1.\n";
  for (const std::string mat : {"MAT1,1,7.0E10,,0.6,2700.\n", "MAT1,1,7.0E10,,-1.0,2700.\n",
                                "MAT1,1,7.0E10,1.0E10,,2700.\n"}) {
    try {
      parse_nastran_bulk(grids + mat + rest, "mat deck");
      FAIL() << "expected InputError for " << mat;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 3) << mat;
      EXPECT_NE(std::string(e.what()).find("Poisson's ratio"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(parse_nastran_bulk(grids + "MAT1,1,7.0E10,,0.5,2700.\n" + rest, "incompressible"));
  EXPECT_NO_THROW(parse_nastran_bulk(grids + "MAT1,1,7.0E10,2.6E10,,2700.\n" + rest, "nu 0.346 implied"));
}

TEST(NastranBulk, Spc1ThruAndSuportAreRecorded) {
  // Arrange: SPC1 over grids 1 THRU 3 of a deck with grids 1, 2, 4, 5 (3 absent: dropped,
  // QRG SPC1 THRU), a SUPORT on grid 5.
  const std::string deck =
      "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,4,,2.,0.,0.\nGRID,5,,3.,0.,0.\n"
      "MAT1,1,7.0E10,,0.3,2700.\nPBAR,1,1,0.01,2.0E-5,8.0E-5,5.0E-5\n"
      "CBAR,1,1,1,2,0.,0.,1.\nCBAR,2,1,2,4,0.,0.,1.\nCBAR,3,1,4,5,0.,0.,1.\n"
      "SPC1,7,345,1,THRU,3\nSUPORT,5,12\n";
  // Act
  const BulkModel b = parse_nastran_bulk(deck, "spc deck");
  // Assert
  ASSERT_EQ(b.spcs.size(), 2u);
  EXPECT_EQ(b.spcs[1].grid, 2);
  EXPECT_EQ(b.spcs[1].set_id, 7);
  EXPECT_EQ(b.spcs[1].components, "345");
  ASSERT_EQ(b.suports.size(), 1u);
  EXPECT_EQ(b.suports[0].grid, 5);
  EXPECT_EQ(b.suports[0].components, "12");
  EXPECT_EQ(b.beam.axis_count(), 1);
  EXPECT_THROW(parse_nastran_bulk(deck + "SPC1,8,1,9\n", "spc to nothing"), InputError);
}

TEST(NastranBulk, ACardWhoseNameIsMissingIsRefusedAtItsOwnLine) {
  // Arrange: grid 3's free-field line without its name (line 3): NASTRAN reads a line with
  // an empty first field as a continuation, so it would join GRID 2 and vanish, and the
  // error would come only at the CBAR that uses grid 3 (issue 11).
  std::string deck = cantilever_deck("0.,0.,1.", 4);
  const std::string line = "GRID,3,,";
  const std::size_t at = deck.find(line);
  ASSERT_NE(at, std::string::npos);
  deck.replace(at, line.size(), ",3,,");
  // Act / Assert: refused at line 3, naming the card it joined and the way out.
  try {
    parse_nastran_bulk(deck, "deck");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    const std::string m = e.what();
    EXPECT_NE(m.find("GRID 2 data value 9"), std::string::npos) << m;
    EXPECT_NE(m.find("is a card name missing?"), std::string::npos) << m;
    EXPECT_NE(m.find("found '3'"), std::string::npos) << m;
  }
  // A real continuation is still read: the CONM2 inertia line with an empty first field.
  const std::string tip = "CONM2,100,5,,2.0\n,1.5,,1.0,,,0.5\n";
  EXPECT_NO_THROW(parse_nastran_bulk(cantilever_deck("0.,0.,1.", 4, tip), "conm2"));
}

// A half model (the right side, its fuselage with half the section and the plane's mass
// halved, as half models have them) mirrored in y = 0 is the full airplane written out
// (tests/support/nastran_decks.hpp): the same free-free frequencies, symmetric and
// antisymmetric modes alike (1e-9), and the same fixed-free flexibility between the wing
// tips, the fuselage and their images (1e-9 of its largest entry).
TEST(NastranBulk, AHalfModelMirroredIsTheFullModel) {
  // Arrange
  const BulkModel half = parse_nastran_bulk(support::stick_airplane_deck(true), "half");
  const BulkModel full = parse_nastran_bulk(support::stick_airplane_deck(false), "full");
  // Act
  const MirroredModel m = mirror_half_model(half.beam, 1e-6);
  const AssembledModel a = assemble(m.full), b = assemble(full.beam);
  // Assert
  const Eigen::VectorXd wa = free_free_modes(a, -1).elastic_omega(), wb = free_free_modes(b, -1).elastic_omega();
  ASSERT_EQ(wa.size(), wb.size());
  EXPECT_LT((wa - wb).cwiseAbs().maxCoeff(), 1e-9 * wb.maxCoeff());
  EXPECT_NEAR(mass_properties(a).mass, mass_properties(b).mass, 1e-12 * mass_properties(b).mass);
  // Flexibility, clamped at fuselage grid 1, between grids: (half grid, its side) pairs.
  const std::pair<int, bool> grids[] = {{15, false}, {15, true}, {13, false}, {13, true}, {5, false}};
  auto node_half = [&](int grid, bool image) {
    const int n = half.node_of(grid);
    return image ? m.image_of[static_cast<std::size_t>(n)] : n;
  };
  auto node_full = [&](int grid, bool image) { return full.node_of(image && grid > 10 ? grid + 10 : grid); };
  const Eigen::MatrixXd Ga = fixed_free_flexibility(a, node_half(1, false)), Gb = fixed_free_flexibility(b, full.node_of(1));
  double worst = 0.0, scale = 0.0;
  for (const auto& [gi, si] : grids)
    for (const auto& [gj, sj] : grids)
      for (int c = 0; c < 6; ++c)
        for (int d = 0; d < 6; ++d) {
          const double x = Ga(a.model_dof(node_half(gi, si), c), a.model_dof(node_half(gj, sj), d));
          const double y = Gb(b.model_dof(node_full(gi, si), c), b.model_dof(node_full(gj, sj), d));
          worst = std::max(worst, std::abs(x - y));
          scale = std::max(scale, std::abs(y));
        }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-9 * scale);
}

TEST(NastranBulk, AHalfModelWithANodeOnTheOtherSideIsRefused) {
  BeamModel b = parse_nastran_bulk(support::stick_airplane_deck(false), "full").beam;
  EXPECT_THROW(mirror_half_model(b, 1e-6), InputError);
}

// QRG BAROR: blank CBAR PID and orientation fields take the BAROR entry's (the deck's
// defaults); the cantilever written that way is the one with every field given. Without a
// BAROR the blank orientation is one clear error at the CBAR.
TEST(NastranBulk, BlankCbarFieldsTakeTheBarorDefaults) {
  // Arrange
  std::ostringstream blank;
  for (int i = 0; i <= 10; ++i) blank << "GRID," << i + 1 << ",," << kL * i / 10 << ",0.,0.\n";
  blank << "MAT1,1,7.0E10,,0.3,2700.\nPBAR,7,1,0.01,2.0E-5,8.0E-5,5.0E-5\n";
  for (int i = 0; i < 10; ++i) blank << "CBAR," << i + 1 << ",," << i + 1 << "," << i + 2 << "\n";
  const std::string with_baror = blank.str() + "BAROR,,7,,,0.,1.,0.\n";
  // Act
  const BulkModel a = parse_nastran_bulk(with_baror, "baror");
  std::string explicit_deck = cantilever_deck("0.,1.,0.");
  const BulkModel b = parse_nastran_bulk(explicit_deck, "explicit");
  // Assert
  const AssembledModel ka = assemble(a.beam), kb = assemble(b.beam);
  EXPECT_LT((ka.K - kb.K).cwiseAbs().maxCoeff(), 1e-12 * kb.K.cwiseAbs().maxCoeff());
  try {
    parse_nastran_bulk(blank.str(), "no baror");
    FAIL() << "a blank orientation without BAROR was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CBAR 1 X1/G0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("BAROR"), std::string::npos) << e.what();
  }
}

// A THRU range of more than a million ids (SPC1, RBE2, SET1, AELIST) is refused before it
// is expanded: "1 THRU 2147483647" would otherwise allocate for ever (or overflow the loop).
TEST(NastranBulk, AnAbsurdThruRangeIsRefusedBeforeItIsExpanded) {
  for (const std::string card : {"SPC1,1,123456,1,THRU,2000000000\n", "RBE2,100,1,123456,2,THRU,2147483647\n",
                                 "SET1,7,1,THRU,2147483647\n", "AELIST,7,1001,THRU,2000000000\n"}) {
    try {
      parse_nastran_bulk(cantilever_deck("0.,0.,1.", 4, card), "thru");
      FAIL() << card;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a THRU range of at most 1000000 ids"), std::string::npos) << e.what();
    }
  }
}
