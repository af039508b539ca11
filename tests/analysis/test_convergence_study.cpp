// Convergence studies: order and Richardson extrapolation on sequences with known limits,
// and a Bonney (1947) rectangular wing whose extrapolated CL_alpha and x_ac land on the
// exact linear-theory values far closer than any single paneling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/scratch.hpp"
#include "flexstab/analysis/convergence_study.hpp"
#include "tests/support/solve.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

TEST(ConvergenceStudy, RecoversOrderAndLimitOfAPowerLaw) {
  // f(h) = 3 + 0.7 h^1.5 with h = 1, 1/2, 1/4, 1/8: order 1.5, limit 3.
  const auto s = analysis::run_convergence_study(4, 2.0, [](double refine) {
    const double h = 1.0 / refine;
    return std::make_pair(std::size_t(refine * refine), std::vector<std::pair<std::string, double>>{{"f", 3 + 0.7 * std::pow(h, 1.5)}});
  });
  ASSERT_TRUE(s.quantities[0].observed_order);
  EXPECT_NEAR(*s.quantities[0].observed_order, 1.5, 1e-12);
  EXPECT_NEAR(*s.quantities[0].extrapolated, 3.0, 1e-12);
}

TEST(ConvergenceStudy, NonMonotoneSequenceHasNoOrder) {
  EXPECT_FALSE(analysis::observed_order(1.0, 1.1, 1.05, 2.0));
  EXPECT_FALSE(analysis::observed_order(1.0, 1.0, 1.0, 2.0));
}

// P2: M = 2, A = 2: CL_alpha = 1.9761, x_ac = 0.4719 c (aero-validation.md).
TEST(ConvergenceStudy, RichardsonLandsOnBonneyForARectangularWing) {
  const auto s = analysis::run_convergence_study(3, 2.0, [](double refine) {
    const int k = static_cast<int>(std::lround(refine));
    const auto r = support::solve(support::rectangular_wing(2.0, 4 * k, 6 * k), 2.0);
    return std::make_pair(r.panels.size(), std::vector<std::pair<std::string, double>>{
                                               {"CL_alpha", r.result.derivatives.get("CL", "alpha")},
                                               {"x_np", *r.result.x_np}});
  });
  const auto& cla = s.quantities[0];
  EXPECT_GT(std::abs(cla.values.back() / 1.9761 - 1), 0.005);  // the finest level alone is off
  ASSERT_TRUE(cla.extrapolated);
  EXPECT_NEAR(*cla.extrapolated / 1.9761, 1.0, 0.002);
  ASSERT_TRUE(cla.observed_order);
  EXPECT_NEAR(*cla.observed_order, 1.0, 0.15);  // first-order constant-pressure panels
  EXPECT_NEAR(*s.quantities[1].extrapolated, 0.4719, 0.002);
}

TEST(ConvergeCommand, AStudyWhoseFinestLevelCannotFitIsRefusedBeforeTheFirstLevel) {
  if (!std::getenv("FLEXSTAB_EXE")) GTEST_SKIP() << "FLEXSTAB_EXE not set (run through ctest)";
  // 20 levels of ratio 2: the finest at refine 2^19, about 1.7e14 panels.
  const std::filesystem::path dir = flexstab::support::scratch_dir() / "flexstab-converge-huge";
  std::filesystem::create_directories(dir);
  const std::string cmd = std::string(std::getenv("FLEXSTAB_EXE")) + " converge " + FLEXSTAB_SOURCE_DIR +
                          "/examples/transport/transport.avl --levels 20 > " + (dir / "log.txt").string() + " 2>&1";
  const int rc = WEXITSTATUS(std::system(cmd.c_str()));
  std::ifstream in(dir / "log.txt");
  const std::string log((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(rc, 3) << log;
  EXPECT_NE(log.find("level 20 of 20 (refine 5.243e+05"), std::string::npos) << log;
  EXPECT_NE(log.find("use fewer --levels or a smaller --ratio"), std::string::npos) << log;
  EXPECT_EQ(log.find("level with"), std::string::npos) << log;  // no level ran
}
