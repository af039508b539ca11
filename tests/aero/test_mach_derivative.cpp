// The Mach derivative of the AIC (aero/mach_derivative.hpp) applied to columns, against the
// central difference of the dense AIC written here entry by entry (kernel normalwash from
// velocity_tile, the strip conditions through StripConditions::entry at each Mach number).
// The library goes through the symmetric and antisymmetric systems on a symmetric
// configuration (one kernel evaluation per pair for both, aero/aic_layout.hpp), so the
// geometry has everything that split handles: mirrored pairs, centreline panels (a fin),
// a NOWAKE surface and CLAF rows; at 1 and 2 ranks (row blocks dealt out and summed).
#include <gtest/gtest.h>

#include "flexstab/aero/aic_system.hpp"
#include "flexstab/aero/mach_derivative.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/communicator.hpp"
#include "kernels/panel_influence.hpp"
#include "tests/support/dense_aic.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

/// Wing with dihedral and CLAF, a NOWAKE tail, a centreline fin.
config::AvlGeometry wing_tail_fin() {
  auto g = support::header(30.0, 1.5, 12.0, 1.0);
  config::AvlSurface w;
  w.name = "wing";
  w.nchord = 4;
  w.cspace = 1.0;
  w.yduplicate = true;
  w.sections = {support::section(0, 0, 0, 2.0, 5, 1.0), support::section(0.8, 6, 0.4, 1.0)};
  w.sections[0].claf = 0.9;
  config::AvlSurface t;
  t.name = "tail";
  t.nchord = 3;
  t.yduplicate = true;
  t.nowake = true;
  t.sections = {support::section(5.0, 0, 0.5, 1.0, 3), support::section(5.5, 2.0, 0.7, 0.6)};
  config::AvlSurface f;
  f.name = "fin";
  f.nchord = 3;
  f.sections = {support::section(4.6, 0, 0.5, 1.4, 3), support::section(5.4, 0, 2.0, 0.7)};
  g.surfaces = {w, t, f};
  return g;
}

/// The whole aircraft's assembled AIC at Mach `mach`, one entry at a time.
Eigen::MatrixXd dense_aic(const geometry::PanelSet& ps, double mach) { return support::dense_kernel_aic(ps, mach, true); }

}  // namespace

TEST(MachDerivative, TimesColumnsEqualsTheCentralDifferenceOfTheDenseAic) {
  const auto g = wing_tail_fin();
  const auto world = parallel::Communicator::world();
  for (double mach : {0.5, 1.6}) {
    const auto ps = geometry::build_panels(g, {.cp_chord_fraction = config::default_cp_fraction(mach)});
    ASSERT_TRUE(ps.symmetric());
    std::size_t centre = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) centre += ps.mirror[i] == static_cast<int>(i);
    ASSERT_GT(centre, 0u);  // the fin: centreline panels
    const double h = aero::mach_step(mach);
    const Eigen::MatrixXd expect_a = (dense_aic(ps, mach + h) - dense_aic(ps, mach - h)) / (2.0 * h);
    // Columns without symmetry: a generic combination of pairs and centre panels.
    Eigen::MatrixXd x(static_cast<Eigen::Index>(ps.size()), 3);
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      for (Eigen::Index c = 0; c < 3; ++c) x(i, c) = std::sin(0.7 * static_cast<double>(i) + 1.3 * static_cast<double>(c) + 0.2);
    const Eigen::MatrixXd expect = expect_a * x;
    const Eigen::MatrixXd got = aero::aic_mach_derivative_times(ps, mach, x, &world);
    // The difference quotient amplifies the entries' rounding by 1 / h ~ 1e4.
    EXPECT_LT((got - expect).norm(), 1e-10 * expect.norm()) << "M " << mach;
    EXPECT_GT(expect_a.norm(), 0.05 * dense_aic(ps, mach).norm()) << "M " << mach;  // dA/dM is not ~0
  }
}

TEST(MachDerivative, IsZeroAtMachZero) {
  const auto ps = geometry::build_panels(wing_tail_fin());
  const Eigen::MatrixXd x = Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(ps.size()), 2);
  const auto world = parallel::Communicator::world();
  EXPECT_EQ(aero::aic_mach_derivative_times(ps, 0.0, x, &world).norm(), 0.0);
}
