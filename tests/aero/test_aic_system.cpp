// The AIC's strip conditions (aero/aic_system.hpp, StripConditions): AVL's NOWAKE (zero net
// circulation of each strip instead of its trailing-edge tangency; AVL asetup.f, build_AIC)
// and CLAF (the strip's own 2-D influence scaled by 1/CLAF; docs/theory-claf.md). Each is
// checked against a dense system built here entry by entry (kernel entries from
// velocity_tile, the rows replaced by hand) and against what it must do physically: zero
// strip circulation and lift on a NOWAKE surface; 2-D lift slope CLAF x 2 pi, and
// Prandtl's lifting-line lift slope for an elliptic wing with section slope CLAF x 2 pi.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "flexstab/aero/aic_layout.hpp"
#include "flexstab/aero/aic_system.hpp"
#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "kernels/panel_influence.hpp"
#include "tests/support/dense_aic.hpp"
#include "tests/support/solve.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

constexpr double kPi = std::numbers::pi;

config::AvlGeometry avl(const std::string& text) {
  std::istringstream in(text);
  return config::parse_avl(in, "inline.avl");
}

// Kernel normalwash n_i . v_j(P_i) / V of the whole aircraft, one entry at a time.
Eigen::MatrixXd kernel_aic(const geometry::PanelSet& ps, double mach) { return support::dense_kernel_aic(ps, mach); }

// A wing and, behind it, a NOWAKE tail: both duplicated, three chordwise panels on the tail.
const std::string kWingTail =
    "WT\n0.0\n0 0 0.0\n6.0 1.0 6.0\n0.25 0.0 0.0\n"
    "SURFACE\nWing\n4 1.0 6 1.0\nYDUPLICATE\n0\nSECTION\n0 0 0 1 2.0\nSECTION\n0.2 3 0 0.7 0\n"
    "SURFACE\nTail\n3 0.0 3 0.0\nNOWAKE\nYDUPLICATE\n0\nSECTION\n3 0 0.3 0.6 -1.0\nSECTION\n3.2 1.2 0.3 0.4 -1.0\n";

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

}  // namespace

// Source: AVL asetup.f (build_AIC): the trailing-edge row of each NOWAKE strip is replaced by
// the strip's circulation (here sum_j c_j dCp_j / c_strip, c_j the panel's midspan chord),
// with right-hand side 0. Built by hand on the kernel matrix and solved densely; the
// factored system (full and split in halves) must agree to 1e-10.
TEST(AicNowake, SolutionEqualsADenseSystemWithTheCirculationRowsWrittenByHand) {
  for (double mach : {0.3, 1.6}) {
    const auto g = avl(kWingTail);
    const auto ps = geometry::build_panels(g, {.cp_chord_fraction = config::default_cp_fraction(mach)});
    Eigen::MatrixXd A = kernel_aic(ps, mach);
    Eigen::MatrixXd rhs = aero::unit_right_hand_sides(ps, config::reference_of(g)).columns;
    int replaced = 0;
    for (const auto& st : ps.strips) {
      if (!ps.surfaces[st.surface].nowake) continue;
      const int te = st.first_panel + st.panel_count - 1;
      A.row(te).setZero();
      for (int j = st.first_panel; j <= te; ++j) A(te, j) = 0.5 * (ps.ca[j] + ps.cb[j]) / st.chord;
      rhs.row(te).setZero();
      ++replaced;
    }
    EXPECT_EQ(replaced, 6);  // 3 strips per tail half
    const Eigen::MatrixXd expect = A.partialPivLu().solve(rhs);
    for (auto sym : {aero::SymmetryMode::Automatic, aero::SymmetryMode::Full}) {
      aero::AicOptions opt;
      opt.symmetry = sym;
      const aero::AicSystem aic(ps, mach, opt);
      EXPECT_EQ(aic.uses_symmetry(), sym == aero::SymmetryMode::Automatic);
      const Eigen::MatrixXd got = aic.solve(aero::unit_right_hand_sides(ps, config::reference_of(g)).columns);
      EXPECT_LT(rel(got, expect), 1e-10) << "M=" << mach;
    }
  }
}

// A NOWAKE surface's strips each carry zero net circulation, so (its panels being
// trapezoids of one strip width, lift = width x sum c_j dCp_j) zero lift, while the
// chordwise loading is not zero: it carries a pitching moment. Every right-hand side passed
// to solve (the elastic incidences, say) is treated the same way.
TEST(AicNowake, EachStripHasZeroCirculationAndTheSurfaceNoLiftButAMoment) {
  for (double mach : {0.3, 1.6}) {
    const auto g = avl(kWingTail);
    const auto ps = geometry::build_panels(g, {.cp_chord_fraction = config::default_cp_fraction(mach)});
    const aero::AicSystem aic(ps, mach);
    Eigen::MatrixXd rhs = aero::unit_right_hand_sides(ps, config::reference_of(g)).columns;
    rhs.conservativeResize(Eigen::NoChange, rhs.cols() + 1);
    rhs.col(rhs.cols() - 1) = Eigen::VectorXd::LinSpaced(rhs.rows(), -1.0, 2.0);  // an arbitrary incidence
    const Eigen::MatrixXd dcp = aic.solve(rhs);
    for (Eigen::Index k = 0; k < dcp.cols(); ++k) {
      double lift = 0, abs_lift = 0, moment = 0;
      for (const auto& st : ps.strips) {
        if (!ps.surfaces[st.surface].nowake) continue;
        double circ = 0, scale = 0;
        for (int j = st.first_panel; j < st.first_panel + st.panel_count; ++j) {
          const double c = 0.5 * (ps.ca[j] + ps.cb[j]);
          circ += c * dcp(j, k);
          scale += std::abs(c * dcp(j, k));
          lift += ps.area[j] * dcp(j, k);
          abs_lift += std::abs(ps.area[j] * dcp(j, k));
          if (ps.cpy[j] > 0) moment += ps.area[j] * dcp(j, k) * (ps.gx[j] - 3.0);  // one half: an
          // antisymmetric column's moments cancel between the halves
        }
        EXPECT_LE(std::abs(circ), 1e-12 * scale + 1e-300) << "M=" << mach << " column " << k;
      }
      if (abs_lift == 0.0) continue;  // columns that do not load the tail (e.g. wind x)
      EXPECT_LE(std::abs(lift), 1e-12 * abs_lift) << "M=" << mach << " column " << k;
      EXPECT_GT(std::abs(moment), 1e-3 * abs_lift) << "M=" << mach << " column " << k;
    }
    // The circulation rows of a right-hand side are not used.
    Eigen::MatrixXd other = rhs;
    for (const auto& st : ps.strips)
      if (ps.surfaces[st.surface].nowake) other.row(st.first_panel + st.panel_count - 1).setConstant(7.0);
    EXPECT_EQ((aic.solve(other) - dcp).norm(), 0.0);
  }
}

// Source: without NOWAKE or CLAF the AIC is the kernel's normalwash untouched: a wing alone
// equals the dense kernel solve (1e-10), and the strip conditions are empty.
TEST(AicNowake, WingAloneIsTheKernelSystem) {
  const auto g = support::rectangular_wing(6.0, 4, 5);
  const auto ps = geometry::build_panels(g);
  const aero::AicSystem aic(ps, 0.4);
  EXPECT_TRUE(aic.strip_conditions().empty());
  const Eigen::MatrixXd rhs = aero::unit_right_hand_sides(ps, config::reference_of(g)).columns;
  EXPECT_LT(rel(aic.solve(rhs), kernel_aic(ps, 0.4).partialPivLu().solve(rhs)), 1e-10);
}

// Source: docs/theory-claf.md: A_ij + (1/CLAF - 1) A2D_ij on the panels of one strip, A2D the
// 2-D normalwash of a uniform vortex sheet, beta/(4 pi) ln(|x_i - x2_j| / |x_i - x1_j|)
// (subsonic), -B/4 delta_ij (supersonic, Ackeret), written out here from those formulas.
TEST(AicClaf, SolutionEqualsADenseSystemWithTheTwoDimensionalPartScaledByHand) {
  const std::string text = "W\n0.0\n0 0 0.0\n6.0 1.0 6.0\n0.25 0.0 0.0\n"
                           "SURFACE\nWing\n4 1.0 6 1.0\nYDUPLICATE\n0\nSECTION\n0 0 0 1 2.0\nCLAF\n0.8\n"
                           "SECTION\n0.2 3 0 0.7 0\nCLAF\n1.1\n";
  for (double mach : {0.3, 1.6}) {
    const auto g = avl(text);
    const auto ps = geometry::build_panels(g, {.cp_chord_fraction = config::default_cp_fraction(mach)});
    Eigen::MatrixXd A = kernel_aic(ps, mach);
    for (const auto& st : ps.strips) {
      const double s = 1.0 / st.claf - 1.0;
      for (int i = st.first_panel; i < st.first_panel + st.panel_count; ++i)
        for (int j = st.first_panel; j < st.first_panel + st.panel_count; ++j) {
          const double x1 = 0.5 * (ps.xa[j] + ps.xb[j]), x2 = x1 + 0.5 * (ps.ca[j] + ps.cb[j]);
          const double a2d = mach < 1 ? std::sqrt(1 - mach * mach) / (4 * kPi) *
                                            std::log(std::abs(ps.cpx[i] - x2) / std::abs(ps.cpx[i] - x1))
                                      : (i == j ? -0.25 * std::sqrt(mach * mach - 1) : 0.0);
          A(i, j) += s * a2d;
        }
    }
    const Eigen::MatrixXd rhs = aero::unit_right_hand_sides(ps, config::reference_of(g)).columns;
    const Eigen::MatrixXd expect = A.partialPivLu().solve(rhs);
    for (auto sym : {aero::SymmetryMode::Automatic, aero::SymmetryMode::Full}) {
      aero::AicOptions opt;
      opt.symmetry = sym;
      const aero::AicSystem aic(ps, mach, opt);
      EXPECT_LT(rel(aic.solve(rhs), expect), 1e-10) << "M=" << mach;
    }
  }
}

// CLAF = 1 written in the file is the file without it, bit for bit.
TEST(AicClaf, ClafOneReproducesTheAicExactly) {
  const std::string head = "W\n0.0\n0 0 0.0\n6.0 1.0 6.0\n0.25 0.0 0.0\nSURFACE\nWing\n4 1.0 6 1.0\nYDUPLICATE\n0\n";
  const auto a = avl(head + "SECTION\n0 0 0 1 2.0\nSECTION\n0.2 3 0 0.7 0\n");
  const auto b = avl(head + "SECTION\n0 0 0 1 2.0\nCLAF\n1.0\nSECTION\n0.2 3 0 0.7 0\nCLAF\n1\n");
  for (double mach : {0.3, 1.6}) {
    const auto pa = geometry::build_panels(a), pb = geometry::build_panels(b);
    const aero::AicSystem sa(pa, mach), sb(pb, mach);
    EXPECT_TRUE(sb.strip_conditions().empty());
    const Eigen::MatrixXd r = aero::unit_right_hand_sides(pa, config::reference_of(a)).columns;
    EXPECT_EQ((sa.solve(r) - sb.solve(r)).norm(), 0.0);
  }
}

namespace {
double cl_alpha(const config::AvlGeometry& g, double mach) {
  return support::solve(g, mach).result.derivatives.get("CL", "alpha");
}
config::AvlGeometry with_claf(config::AvlGeometry g, double claf) {
  for (auto& s : g.surfaces)
    for (auto& sec : s.sections) sec.claf = claf;
  return g;
}
}  // namespace

// Source: in 2-D the AIC is A2D, so the scaled system A2D / CLAF gives CLAF times the
// lift: CL_alpha(CLAF) / CL_alpha(1) = CLAF. A rectangular wing of aspect ratio 1000 is 2-D
// but for its tips: Prandtl's lifting line puts the ratio at CLAF (1 + a/(pi A)) /
// (1 + CLAF a/(pi A)), within 4e-4 of CLAF here (subsonic); supersonic, the tip Mach cones
// cover 1/(B A) of the span. Tolerance 1e-3 (relative).
TEST(AicClaf, TwoDimensionalLiftSlopeScalesByClaf) {
  const auto base = support::rectangular_wing(1000.0, 8, 20);
  for (double mach : {0.0, 0.5, 2.0}) {
    const double ref = cl_alpha(base, mach);
    for (double claf : {0.8, 1.15}) {
      const double ratio = cl_alpha(with_claf(base, claf), mach) / ref;
      RecordProperty("ratio_M" + std::to_string(mach) + "_claf" + std::to_string(claf), std::to_string(ratio));
      EXPECT_NEAR(ratio / claf, 1.0, 1e-3) << "M=" << mach << " CLAF=" << claf;
    }
  }
  // And the absolute 2-D values: 2 pi / beta subsonic, 4 / B supersonic (Ackeret), to the
  // constant-pressure panels' discretization error (0.2% at 8 chordwise panels, 1/(B A) tips).
  EXPECT_NEAR(cl_alpha(with_claf(base, 0.8), 0.0) / (0.8 * 2 * kPi), 1.0, 3e-3);
  EXPECT_NEAR(cl_alpha(with_claf(base, 0.8), 2.0) / (0.8 * 4 / std::sqrt(3.0)), 1.0, 3e-3);
}

// Source: Prandtl's lifting-line theory for the elliptic wing with section lift slope a:
// CL_alpha = a A / (A + a / pi) = a A / (A + 2 a / (2 pi)) (Anderson, Fundamentals of
// Aerodynamics, 5th ed., eq. 5.69; Katz & Plotkin sec. 8.1), here with a = CLAF 2 pi.
// Lifting line overestimates the lift slope of a finite wing (the chordwise extent of the
// bound vorticity); Helmbold's lifting-surface correction of it, CL_alpha = a A /
// (a/pi + sqrt(A^2 + (a/pi)^2)) (Helmbold 1942; DATCOM 4.1.3.2), is within 1% of
// lifting-surface results at A = 8. Measured (8 x 24 panels per half, A = 8): the panels lie
// 3.4-4.3% below lifting line and 1.5-1.9% below Helmbold for CLAF 0.8..1.1, that is the
// constant-pressure panels' first-order discretization error, the same at every CLAF. So:
// 5% to lifting line, 2.5% to Helmbold, and 1% on the ratio to CLAF = 1 (where the
// discretization error cancels; measured 0.3-0.6%).
TEST(AicClaf, EllipticWingFollowsLiftingLineWithSectionSlopeClafTimesTwoPi) {
  const double A = 8.0;
  const auto base = support::elliptic_wing(A, 8, 24);
  auto lifting_line = [&](double claf) { const double a = claf * 2 * kPi; return a * A / (A + a / kPi); };
  auto helmbold = [&](double claf) {
    const double a = claf * 2 * kPi;
    return a * A / (a / kPi + std::sqrt(A * A + (a / kPi) * (a / kPi)));
  };
  const double ref = cl_alpha(base, 0.0);
  for (double claf : {0.8, 0.9, 1.0, 1.1}) {
    const double cla = cl_alpha(with_claf(base, claf), 0.0);
    RecordProperty("cla_over_lifting_line_claf" + std::to_string(claf), std::to_string(cla / lifting_line(claf)));
    RecordProperty("cla_over_helmbold_claf" + std::to_string(claf), std::to_string(cla / helmbold(claf)));
    EXPECT_NEAR(cla / lifting_line(claf), 1.0, 0.05) << "CLAF=" << claf;
    EXPECT_NEAR(cla / helmbold(claf), 1.0, 0.025) << "CLAF=" << claf;
    EXPECT_NEAR((cla / ref) / (lifting_line(claf) / lifting_line(1.0)), 1.0, 0.01) << "CLAF=" << claf;
  }
}

// Same geometry two ways: a NOWAKE, NOALBE, CLAF tail with YDUPLICATE, SCALE and TRANSLATE,
// and the same tail with both halves written out by hand (x -> 2 x + 1, chords x 2). Every
// coefficient and derivative agrees (1e-10 relative), subsonic and supersonic.
TEST(AicStripConditions, YduplicateScaleAndTranslateEqualTheHalvesWrittenByHand) {
  const std::string head = "WT\n0.0\n0 0 0.0\n6.0 1.0 6.0\n0.25 0.0 0.0\n"
                           "SURFACE\nWing\n4 1.0 6 1.0\nYDUPLICATE\n0\nSECTION\n0 0 0 1 2.0\nSECTION\n0.2 3 0 0.7 0\n";
  const std::string flags = "NOWAKE\nNOALBE\n";
  const auto a = avl(head + "SURFACE\nTail\n3 0.0 3 0.0\n" + flags + "YDUPLICATE\n0\nSCALE\n2 1 1\nTRANSLATE\n1 0 0\n"
                            "SECTION\n1 0 0.3 0.3 -1.0\nCLAF\n0.9\nSECTION\n1.1 1.2 0.3 0.2 -1.0\n");
  const auto b = avl(head + "SURFACE\nTail\n3 0.0 3 0.0\n" + flags + "SECTION\n3 0 0.3 0.6 -1.0\nCLAF\n0.9\n"
                            "SECTION\n3.2 1.2 0.3 0.4 -1.0\nSURFACE\nTail left\n3 0.0 3 0.0\n" + flags +
                            "SECTION\n3.2 -1.2 0.3 0.4 -1.0\nSECTION\n3 0 0.3 0.6 -1.0\nCLAF\n0.9\n");
  for (double mach : {0.3, 1.6}) {
    const auto sa = support::solve(a, mach, 0.05), sb = support::solve(b, mach, 0.05);
    EXPECT_TRUE(sa.aero->aic().uses_symmetry());
    EXPECT_TRUE(sb.aero->aic().uses_symmetry());
    const auto& ca = sa.result.coefficients;
    const auto& cb = sb.result.coefficients;
    for (auto [x, y] : {std::pair{ca.CL, cb.CL}, {ca.Cm, cb.Cm}, {ca.CD, cb.CD}})
      EXPECT_NEAR(x, y, 1e-10 * std::abs(y)) << "M=" << mach;
    const Eigen::MatrixXd& da = sa.result.derivatives.value;
    const Eigen::MatrixXd& db = sb.result.derivatives.value;
    EXPECT_LT((da - db).norm(), 1e-10 * db.norm()) << "M=" << mach;
  }
}

// The symmetric and antisymmetric systems share their pair part's kernel work
// (aero/aic_layout.hpp: S = P + Q, A = P - Q from one evaluation of P and Q): each system's
// entries equal, bit for bit, those of its own generator, on a geometry with mirrored pairs,
// centreline panels (a fin), NOWAKE and CLAF rows, tiles of any shape.
TEST(AicSymmetry, PairTilesEqualEachSystemsOwnGeneratorBitForBit) {
  auto g = avl(kWingTail + "SURFACE\nFin\n3 0.0 3 0.0\nSECTION\n3.1 0 0.3 0.7 0\nSECTION\n3.4 0 1.2 0.4 0\n");
  g.surfaces[0].sections[0].claf = 0.85;
  for (double mach : {0.4, 1.7}) {
    const auto ps = geometry::build_panels(g, {.cp_chord_fraction = config::default_cp_fraction(mach)});
    const aero::SplitLayouts split = aero::split_layouts(ps, true);
    ASSERT_TRUE(split.symmetric);
    ASSERT_FALSE(split.centre.empty());
    const aero::StripConditions cond(ps, mach);
    ASSERT_FALSE(cond.empty());
    const std::size_t h = split.half.size();
    auto gs = aero::normalwash_generator(split.sym, mach, 64, cond), ga = aero::normalwash_generator(split.anti, mach, 64, cond);
    std::vector<double> es(h * h), ea(h * h), ts(h * h), ta(h * h), scratch;
    gs(0, h, 0, h, es.data(), h);
    ga(0, h, 0, h, ea.data(), h);
    // Uneven tiles, written into the whole arrays at their offsets.
    const std::size_t cuts[] = {0, 5, 7, h};
    for (int bi = 0; bi < 3; ++bi)
      for (int bj = 0; bj < 3; ++bj) {
        const std::size_t i0 = cuts[bi], i1 = cuts[bi + 1], j0 = cuts[bj], j1 = cuts[bj + 1];
        aero::fill_pair_tiles(split, mach, cond, {i0, i1, j0, j1}, ts.data() + i0 + j0 * h, h, ta.data() + i0 + j0 * h,
                              h, scratch);
      }
    for (std::size_t e = 0; e < h * h; ++e) {
      ASSERT_EQ(ts[e], es[e]) << "symmetric entry " << e << " M " << mach;
      ASSERT_EQ(ta[e], ea[e]) << "antisymmetric entry " << e << " M " << mach;
    }
  }
}

// AicSystem assembles both systems in one pass (double and mixed) or each alone (mixed-lean,
// which keeps no double matrix): with a block size that leaves tiles straddling the pair part
// and the centre panels, the solutions equal the dense system's.
TEST(AicSymmetry, JointAndSeparateAssemblySolveTheDenseSystem) {
  const auto g = avl(kWingTail + "SURFACE\nFin\n3 0.0 3 0.0\nSECTION\n3.1 0 0.3 0.7 0\nSECTION\n3.4 0 1.2 0.4 0\n");
  const double mach = 0.4;
  const auto ps = geometry::build_panels(g, {.cp_chord_fraction = config::default_cp_fraction(mach)});
  const Eigen::MatrixXd a = support::dense_kernel_aic(ps, mach, true);
  const aero::StripConditions cond(ps, mach);
  Eigen::MatrixXd rhs = aero::unit_right_hand_sides(ps, config::reference_of(g)).columns;
  for (Eigen::Index i = 0; i < rhs.rows(); ++i)
    if (cond.circulation_row(static_cast<int>(i))) rhs.row(i).setZero();
  const Eigen::MatrixXd expect = a.partialPivLu().solve(rhs);
  for (auto precision : {Precision::Double, Precision::Mixed, Precision::MixedLean}) {
    aero::AicOptions opt;
    opt.block = 7;
    opt.precision = precision;
    const aero::AicSystem aic(ps, mach, opt);
    ASSERT_TRUE(aic.uses_symmetry());
    ASSERT_GT(aic.system_sizes()[1], aic.system_sizes()[0]);  // centre panels in the antisymmetric system
    EXPECT_LT(rel(aic.solve(rhs), expect), 1e-10) << precision_name(precision);
  }
}
