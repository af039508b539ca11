// Multi-surface airplanes: with strip matching (geometry/strip_matching.hpp) the stability
// and control derivatives do not depend on how the strips of different surfaces happen to
// line up. Reference: the strips lined up by hand (every trailing line of one surface on a
// strip edge of the other), Richardson-extrapolated from two levels at first order
// (constant-pressure panels converge at first order, docs/theory.md): 2 x fine - coarse.
// Every derivative of cosine spacing on every surface, and of strip counts that do not
// line up, extrapolated the same way, must agree with it to 2% (0.002 for those near
// zero), and each paneling's own error must shrink from the coarse to the fine level.
// Without matching the same panelings miss by a large factor (asserted: the test can fail).
//
// Levels: chordwise x1 and x2, spanwise x2 and x4 of the airplanes' base paneling (the
// spanwise error of the coarse strips is what is under test, so spanwise starts finer).
// Rigid airplane, M 0.3, alpha 2 deg, the default force model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/flight_input.hpp"
#include "tests/support/airplanes.hpp"

using namespace flexstab;
using support::Spanwise;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Table {
  std::vector<std::string> inputs;
  Eigen::MatrixXd value;  ///< 6 x inputs
  std::size_t panels = 0;
  std::vector<std::string> notes, warnings;
};

Table derivatives(const config::AvlGeometry& g, bool matching = true) {
  geometry::PanelingOptions opt;
  opt.strip_matching = matching;
  opt.cp_chord_fraction = config::default_cp_fraction(0.3);
  const auto ps = geometry::build_panels(g, opt);
  const analysis::RigidAerodynamics aero(ps, config::reference_of(g), 0.3, g.cdp);
  analysis::FlightCondition fc;
  fc.alpha = 2.0 * kDeg;
  fc.delta.assign(ps.control_names.size(), 0.0);
  const auto r = aero.analyse(fc);
  return {r.derivatives.inputs, r.derivatives.value, ps.size(), ps.paneling_notes, ps.paneling_warnings};
}

double tolerance(double ref) { return std::max(0.02 * std::abs(ref), 0.002); }

std::string name(const Table& t, Eigen::Index o, Eigen::Index i) {
  return std::string(analysis::DerivativeTable::outputs[o]) + "_" + t.inputs[i];
}

/// |value - ref| / tolerance(ref), worst over the table, and where.
std::pair<double, std::string> worst(const Table& t, const Eigen::MatrixXd& v, const Eigen::MatrixXd& ref) {
  std::pair<double, std::string> w{0.0, ""};
  for (Eigen::Index o = 0; o < ref.rows(); ++o)
    for (Eigen::Index i = 0; i < ref.cols(); ++i) {
      const double r = std::abs(v(o, i) - ref(o, i)) / tolerance(ref(o, i));
      if (r > w.first) w = {r, name(t, o, i)};
    }
  return w;
}

void print(const char* title, const Table& t, const Eigen::MatrixXd& ref,
           const std::vector<std::pair<std::string, Eigen::MatrixXd>>& cols) {
  std::printf("%s: error against the reference, %% of it\n%-16s %10s", title, "derivative", "reference");
  for (const auto& c : cols) std::printf(" %12s", c.first.c_str());
  std::printf("\n");
  for (Eigen::Index o = 0; o < ref.rows(); ++o)
    for (Eigen::Index i = 0; i < ref.cols(); ++i) {
      if (std::abs(ref(o, i)) < 1e-9) continue;  // zero by symmetry
      std::printf("%-16s %10.5f", name(t, o, i).c_str(), ref(o, i));
      for (const auto& c : cols) std::printf(" %11.2f%%", 100.0 * (c.second(o, i) - ref(o, i)) / std::abs(ref(o, i)));
      std::printf("\n");
    }
}

using Maker = config::AvlGeometry (*)(Spanwise, int chord_level, int span_level);

config::AvlGeometry canard(Spanwise s, int c, int l) { return support::canard_wing(s, c, 18, l); }
config::AvlGeometry canard16(Spanwise s, int c, int l) { return support::canard_wing(s, c, 16, l); }
config::AvlGeometry ttail(Spanwise s, int c, int l) { return support::wing_ttail_fin(s, c, 18, 7, l); }

struct Study {
  Table coarse_aligned, fine_aligned;
  Eigen::MatrixXd ref;
};

const Study& reference(Maker make) {
  static std::map<Maker, Study> done;  // the tests below share the reference studies
  if (const auto it = done.find(make); it != done.end()) return it->second;
  Study& s = done[make];
  s.coarse_aligned = derivatives(make(Spanwise::aligned, 1, 2));
  s.fine_aligned = derivatives(make(Spanwise::aligned, 2, 4));
  EXPECT_TRUE(s.coarse_aligned.notes.empty() && s.fine_aligned.notes.empty());  // nothing to match
  s.ref = 2.0 * s.fine_aligned.value - s.coarse_aligned.value;
  return s;
}

/// One paneling against the reference: extrapolated within tolerance, errors shrinking.
void check_paneling(const char* title, Maker make, Spanwise paneling, const Study& st) {
  const Table coarse = derivatives(make(paneling, 1, 2)), fine = derivatives(make(paneling, 2, 4));
  EXPECT_FALSE(fine.notes.empty()) << title << ": matching had nothing to do";
  EXPECT_TRUE(fine.warnings.empty()) << title << ": " << fine.warnings[0];
  const Eigen::MatrixXd extrapolated = 2.0 * fine.value - coarse.value;
  const auto [ratio, where] = worst(fine, extrapolated, st.ref);
  ::testing::Test::RecordProperty(std::string(title) + "_extrapolated_worst_of_tolerance", std::to_string(ratio) + " " + where);
  EXPECT_LT(ratio, 1.0) << title << ": extrapolated " << where << " off the reference by " << ratio << " x the tolerance";
  // Errors shrink: wherever the coarse paneling is off by more than the tolerance, the fine
  // one is closer; and the worst error at least halves less a margin (first order: halves).
  for (Eigen::Index o = 0; o < st.ref.rows(); ++o)
    for (Eigen::Index i = 0; i < st.ref.cols(); ++i) {
      const double ec = std::abs(coarse.value(o, i) - st.ref(o, i)), ef = std::abs(fine.value(o, i) - st.ref(o, i));
      if (ec > tolerance(st.ref(o, i))) EXPECT_LT(ef, ec) << title << " " << name(fine, o, i);
    }
  const auto wc = worst(coarse, coarse.value, st.ref), wf = worst(fine, fine.value, st.ref);
  EXPECT_LT(wf.first, 0.7 * wc.first) << title;
  std::printf("%s: worst error / tolerance: coarse %.2f (%s), fine %.2f (%s), extrapolated %.3f (%s)\n", title,
              wc.first, wc.second.c_str(), wf.first, wf.second.c_str(), ratio, where.c_str());
  std::vector<std::pair<std::string, Eigen::MatrixXd>> cols{{"aligned c", st.coarse_aligned.value},
                                                             {"aligned f", st.fine_aligned.value},
                                                             {"coarse", coarse.value},
                                                             {"fine", fine.value},
                                                             {"extrapol.", extrapolated}};
  // The same panelings without matching, for the table only (FLEXSTAB_TABLES=1: four more
  // solves per paneling; the assertions on unmatched panelings are in the test below).
  if (std::getenv("FLEXSTAB_TABLES")) {
    cols.push_back({"off coarse", derivatives(make(paneling, 1, 2), false).value});
    cols.push_back({"off fine", derivatives(make(paneling, 2, 4), false).value});
  }
  print(title, fine, st.ref, cols);
  std::printf("panels: aligned %zu / %zu, matched %zu / %zu\n", st.coarse_aligned.panels, st.fine_aligned.panels,
              coarse.panels, fine.panels);
  for (const auto& n : fine.notes) std::printf("  note (fine): %s\n", n.c_str());
}

}  // namespace

TEST(MultiSurface, CanardWingDerivativesDoNotDependOnHowTheStripsLineUp) {
  const Study& st = reference(canard);
  check_paneling("canard-wing cosine", canard, Spanwise::cosine, st);
  check_paneling("canard-wing 5 vs 18", canard, Spanwise::mismatched, st);
  check_paneling("canard-wing 5 vs 16", canard16, Spanwise::mismatched, st);
}

TEST(MultiSurface, WingTTailFinDerivativesDoNotDependOnHowTheStripsLineUp) {
  const Study& st = reference(ttail);
  check_paneling("T-tail cosine", ttail, Spanwise::cosine, st);
  check_paneling("T-tail mismatched", ttail, Spanwise::mismatched, st);
}

// The demonstration that the comparison can fail: the brief's paneling (5 canard strips per
// half against 18 or 16 wing strips; wing, fin and tail strips that do not line up) without
// matching misses the reference by a large factor in the control and rate derivatives,
// and with matching lands within the ordinary first-order error of that coarse paneling.
TEST(MultiSurface, WithoutMatchingTheMismatchedStripsMissByALargeFactor) {
  const Study& cw = reference(canard);
  const Eigen::Index elevator = 5;  // inputs alpha beta p q r, then elevator, aileron
  ASSERT_EQ(cw.coarse_aligned.inputs[elevator], "elevator");
  for (int wing_nspan : {18, 16}) {
    const auto g = support::canard_wing(Spanwise::mismatched, 1, wing_nspan, 1);
    const Table off = derivatives(g, false), on = derivatives(g);
    const double r = cw.ref(0, elevator);
    const double e_off = std::abs(off.value(0, elevator) - r) / std::abs(r);
    const double e_on = std::abs(on.value(0, elevator) - r) / std::abs(r);
    ::testing::Test::RecordProperty("CL_elevator_error_unmatched_5_vs_" + std::to_string(wing_nspan), std::to_string(e_off));
    ::testing::Test::RecordProperty("CL_elevator_error_matched_5_vs_" + std::to_string(wing_nspan), std::to_string(e_on));
    EXPECT_GT(e_off, 0.20) << "5 vs " << wing_nspan << ": unmatched CL_elevator " << off.value(0, elevator);
    EXPECT_LT(e_on, 0.05) << "5 vs " << wing_nspan << ": matched CL_elevator " << on.value(0, elevator);
    EXPECT_FALSE(off.warnings.empty());  // and the unmatched paneling says so
    print(("canard-wing 5 vs " + std::to_string(wing_nspan) + " (chord x1, span x1)").c_str(), on, cw.ref,
          {{"matched", on.value}, {"unmatched", off.value}});
  }
  const Study& tt = reference(ttail);
  const Eigen::Index p = 2;  // roll rate
  const auto g = support::wing_ttail_fin(Spanwise::mismatched, 1, 18, 7, 1);
  const Table off = derivatives(g, false), on = derivatives(g);
  const double r = tt.ref(5, p);  // Cn_p
  EXPECT_GT(std::abs(off.value(5, p) - r), 5 * tolerance(r)) << "unmatched Cn_p " << off.value(5, p) << " vs " << r;
  EXPECT_LT(std::abs(on.value(5, p) - r), tolerance(r)) << "matched Cn_p " << on.value(5, p) << " vs " << r;
  EXPECT_FALSE(off.warnings.empty());
  print("T-tail mismatched (chord x1, span x1)", on, tt.ref, {{"matched", on.value}, {"unmatched", off.value}});
}

// The known bad case: a fin behind a vertical plate in y = 0, both in that plane, with the
// plate's tip line on or next to a fin control point (plate from z = 0 to h in 3 strips, fin
// from 0 to 1 in 2: control points at 0.25 and 0.75; h from 0.74 to 0.76). Unmatched, the
// fin's side force is absurd next to the line (CY_beta -32 instead of -0.95 at h = 0.749, of
// the wrong sign at 0.76) and every such paneling is warned about; matched, the fin's strips
// are split at the plate's lines, the derivatives follow h smoothly, and at h = 0.75 the
// airplane equals the one with the fin's 4 strips written to line up.
TEST(MultiSurface, FinBehindACoplanarPlate) {
  auto plate_fin = [](double h, int fin_nspan) {
    auto g = support::header(2, 1, 2);
    auto plate = [](const std::string& n, double x, double top, int nspan) {
      config::AvlSurface s;
      s.name = n;
      s.nchord = 4;
      s.nspan = nspan;
      s.sections = {support::section(x, 0, 0, 1.0), support::section(x, 0, top, 1.0)};
      return s;
    };
    g.surfaces = {plate("plate", -2.0, h, 3), plate("fin", 0.0, 1.0, fin_nspan)};
    return g;
  };
  const Table ref = derivatives(plate_fin(0.75, 4));
  const Eigen::Index beta = 1;
  const double cyb = ref.value(2, beta);
  for (double h : {0.74, 0.749, 0.75, 0.751, 0.76}) {
    const auto g = plate_fin(h, 2);
    const Table on = derivatives(g), off = derivatives(g, false);
    std::printf("plate + fin, h = %.3f: CY_beta aligned %.5f, matched %.5f, unmatched %.5f; Cn_beta %.5f %.5f %.5f\n", h,
                cyb, on.value(2, beta), off.value(2, beta), ref.value(5, beta), on.value(5, beta), off.value(5, beta));
    ::testing::Test::RecordProperty("CY_beta_matched_unmatched_h" + std::to_string(h),
                                    std::to_string(on.value(2, beta)) + " " + std::to_string(off.value(2, beta)));
    EXPECT_NEAR(on.value(2, beta), cyb, 0.01 * std::abs(cyb)) << h;  // smooth in h: 0.1% per 0.01 of h
    EXPECT_GT(std::abs(off.value(2, beta) - cyb), 0.2 * std::abs(cyb)) << h;
    EXPECT_FALSE(off.warnings.empty()) << h;
    EXPECT_TRUE(on.warnings.empty()) << h << ": " << on.warnings[0];
    if (h == 0.75)
      for (Eigen::Index i = 0; i < ref.value.size(); ++i) EXPECT_NEAR(on.value(i), ref.value(i), 1e-12) << i;
    if (h == 0.749) EXPECT_GT(std::abs(off.value(2, beta)), 10 * std::abs(cyb));
  }
}

// An edge near a line is not good enough: the canard's tip line (y = 1.5) a fraction e/w of
// a strip from a wing section edge (the lined-up canard-wing with a wing section moved to
// y = 1.5 + 0.3 e/w). Unmatched, CL_elevator drifts by about 4 e/w (0.9%, 4.3%, 39% at e/w =
// 0.002, 0.01, 0.09); matched, the wing strip is split at the line however close the section
// edge is and CL_elevator stays at the lined-up value to 0.2% (the rest of the wing's strips
// move with the section) (docs/theory.md).
TEST(MultiSurface, LineNextToAFixedEdgeIsSplitOffIt) {
  auto near_edge = [](double e) {
    auto g = support::canard_wing(Spanwise::aligned, 1, 18, 1);
    auto& w = g.surfaces[1];
    w.sections.insert(w.sections.begin() + 1, support::section(0.0, 1.5 + 0.3 * e, 0.0, 1.0));
    w.sections[0].nspan = 5;
    w.sections[1].nspan = 5;
    w.sections[2].nspan = 7;
    return g;
  };
  const Eigen::Index elevator = 5;
  const double exact = derivatives(near_edge(0.0)).value(0, elevator);
  for (double e : {0.002, 0.01, 0.09}) {
    const double on = derivatives(near_edge(e)).value(0, elevator);
    const double off = derivatives(near_edge(e), false).value(0, elevator);
    std::printf("canard tip line %.3f of a strip from a wing section edge: CL_elevator %.5f matched, %.5f unmatched, "
                "%.5f on the edge\n", e, on, off, exact);
    EXPECT_NEAR(on, exact, 2e-3 * std::abs(exact)) << e;
    if (e >= 0.01) EXPECT_GT(std::abs(off - exact), 0.02 * std::abs(exact)) << e;
  }
}
