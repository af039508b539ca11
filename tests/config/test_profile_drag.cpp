// Tests of the section profile-drag law (config/profile_drag.hpp), AVL's cdcl.f, against
// values evaluated by hand from cdcl.f's four formulas for the polar
//   (CLneg, CDneg) = (-0.4, 0.020), (CLcdmin, CDmin) = (0.3, 0.008), (CLpos, CDpos) = (1.1, 0.025),
// CLINC = 0.2, CDINC = 0.05, CDX1 = 2 (0.020 - 0.008)/(-0.4 - 0.3) = -0.024/0.7,
// CDX2 = 2 (0.025 - 0.008)/(1.1 - 0.3) = 0.0425.
#include <gtest/gtest.h>

#include <complex>

#include "flexstab/config/profile_drag.hpp"

namespace {

using flexstab::config::profile_cd;
using flexstab::config::ProfilePolar;

ProfilePolar polar() {
  ProfilePolar p;
  p.v = {-0.4, 0.020, 0.3, 0.008, 1.1, 0.025};
  return p;
}

}  // namespace

TEST(ProfileDrag, ParabolasBetweenTheStallPointsThroughTheMinimum) {
  const auto p = polar();
  EXPECT_NEAR(profile_cd(p, 0.3), 0.008, 1e-16);
  // CL = 0: 0.008 + 0.012 (0.3)^2 / (0.7)^2 = 0.008 + 0.00108/0.49
  EXPECT_NEAR(profile_cd(p, 0.0), 0.008 + 0.00108 / 0.49, 1e-16);
  // CL = 0.7: 0.008 + 0.017 (0.4)^2 / (0.8)^2 = 0.008 + 0.017/4
  EXPECT_NEAR(profile_cd(p, 0.7), 0.01225, 1e-16);
  // The stall points themselves.
  EXPECT_NEAR(profile_cd(p, -0.4), 0.020, 1e-16);
  EXPECT_NEAR(profile_cd(p, 1.1), 0.025, 1e-16);
}

TEST(ProfileDrag, OutsideTheStallPointsTheDragRisesQuadratically) {
  const auto p = polar();
  // CL = 1.3: 0.025 + 0.05 (0.2/0.2)^2 - 0.0425 (1 - 1.0/0.8) = 0.075 + 0.010625
  EXPECT_NEAR(profile_cd(p, 1.3), 0.085625, 1e-15);
  // CL = -0.6: 0.020 + 0.05 (-0.2/0.2)^2 + CDX1 (1 - (-0.9)/(-0.7)) = 0.07 + (0.024/0.7)(0.2/0.7)
  EXPECT_NEAR(profile_cd(p, -0.6), 0.07 + 0.024 * 0.2 / 0.49, 1e-15);
  // Far out: the CDINC parabola dominates. CL = 2.1: 0.025 + 0.05 (1.0/0.2)^2 - 0.0425 (1 - 1.8/0.8)
  EXPECT_NEAR(profile_cd(p, 2.1), 0.025 + 1.25 + 0.0425 * 1.25, 1e-14);
}

TEST(ProfileDrag, EmptyOrDisorderedPolarGivesNoDrag) {
  EXPECT_EQ(profile_cd(ProfilePolar{}, 0.5), 0.0);  // CDmin = 0: no polar (AVL LVISCSTRP)
  ProfilePolar bad;
  bad.v = {0.5, 0.02, 0.3, 0.008, 1.1, 0.025};  // CLneg > CLcdmin: cdcl.f returns 0
  EXPECT_EQ(profile_cd(bad, 0.4), 0.0);
}

// Source: d/dCL of the hand formula in the parabolic piece, 2 (CDpos - CDmin)(CL - CLcdmin) /
// (CLpos - CLcdmin)^2 = 2 (0.017)(0.4)/0.64 at CL = 0.7; complex step is exact to rounding.
TEST(ProfileDrag, ComplexStepGivesTheSlope) {
  const auto p = polar();
  const std::complex<double> cd = profile_cd(p, std::complex<double>(0.7, 1e-30));
  EXPECT_NEAR(cd.real(), 0.01225, 1e-16);
  EXPECT_NEAR(cd.imag() / 1e-30, 2 * 0.017 * 0.4 / 0.64, 1e-15);
}

TEST(ProfileDrag, BlendInterpolatesEachValue) {
  const auto a = polar();
  const auto b = ProfilePolar::blend(a, ProfilePolar{}, 0.25);  // AVL: against a section without polar
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(b.v[k], 0.75 * a.v[k]);
}
