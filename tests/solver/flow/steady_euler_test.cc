// Verification and validation of the steady Euler solver on the default 148 x 51 O-grid,
// from a freestream start with the default settings (no per-case tuning).
//
// Reference values (validation): NACA 0012 inviscid, AGARD-AR-211 (1985) test cases 1 and
// 2 as computed by many Euler codes: M = 0.63, alpha = 2 deg: C_l ~ 0.33 (exact C_d = 0);
// M = 0.80, alpha = 1.25 deg: C_l ~ 0.35, C_d ~ 0.022, upper shock near x/c = 0.62, lower near
// 0.35. The bands below are the acceptance criteria.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/solver/flow/flow_cases.h"

namespace aeroel::flow {
namespace {

using testing::Solution;

TEST(SteadyEuler, Naca0012SubsonicConvergesAndMatchesReference) {
  const Solution s = testing::solve(grid::naca4("0012"), {}, 0.63, 2.0);
  const AeroCoefficients& c = s.result.coefficients;
  std::printf("NACA 0012, M = 0.63, alpha = 2: %d iterations, %.2f orders, C_l %.4f, C_d %.5f "
              "(numerical), C_m %.5f\n",
              s.result.iterations, s.result.residual_drop_orders, c.cl, c.cd, c.cm);
  EXPECT_TRUE(s.result.converged);
  EXPECT_GE(s.result.residual_drop_orders, 10.0);
  EXPECT_GE(c.cl, 0.31);
  EXPECT_LE(c.cl, 0.35);
  EXPECT_LT(std::abs(c.cd), 0.002);
}

TEST(SteadyEuler, Naca0012TransonicConvergesAndMatchesReference) {
  SteadySettings settings;
  settings.residual_drop_orders = 8.0;
  const double mach = 0.8;
  const Solution s = testing::solve(grid::naca4("0012"), {}, mach, 1.25, settings);
  const AeroCoefficients& c = s.result.coefficients;
  const double upper = testing::shock_position(s, mach, true);
  const double lower = testing::shock_position(s, mach, false);
  std::printf("NACA 0012, M = 0.80, alpha = 1.25: %d iterations, %.2f orders, C_l %.4f, "
              "C_d %.5f, C_m %.5f, shocks at x/c %.3f (upper), %.3f (lower)\n",
              s.result.iterations, s.result.residual_drop_orders, c.cl, c.cd, c.cm, upper, lower);
  EXPECT_TRUE(s.result.converged);
  EXPECT_GE(c.cl, 0.32);
  EXPECT_LE(c.cl, 0.37);
  EXPECT_GE(c.cd, 0.019);
  EXPECT_LE(c.cd, 0.026);
  EXPECT_GE(upper, 0.55);
  EXPECT_LE(upper, 0.68);
  EXPECT_GE(lower, 0.30);
  EXPECT_LE(lower, 0.40);
}

TEST(SteadyEuler, SymmetricAirfoilAtZeroIncidenceHasNoLift) {
  for (double mach : {0.5, 0.8}) {
    SteadySettings settings;
    settings.residual_drop_orders = 8.0;
    const Solution s = testing::solve(grid::naca4("0012"), {}, mach, 0.0, settings);
    std::printf("NACA 0012, M = %.1f, alpha = 0: C_l %.2e\n", mach, s.result.coefficients.cl);
    EXPECT_LT(std::abs(s.result.coefficients.cl), 1e-8);  // symmetric grid, round-off only
  }
}

TEST(SteadyEuler, CirculationCorrectionAllowsAFiveChordFarField) {
  double cl[2];
  const double radius[2] = {5.0, 30.0};
  for (int i = 0; i < 2; ++i) {
    grid::OGridSettings g;
    g.far_field_radius = radius[i];
    cl[i] = testing::solve(grid::naca4("0012"), g, 0.63, 2.0).result.coefficients.cl;
  }
  const double change = std::abs(cl[0] / cl[1] - 1.0);
  std::printf("C_l with a 5-chord far field %.5f, 30-chord %.5f: %.3f%%\n", cl[0], cl[1], 100 * change);
  EXPECT_LT(change, 0.005);  // issue bound: 0.5%
}

TEST(SteadyEuler, OtherAirfoilsConverge) {
  SteadySettings settings;
  settings.residual_drop_orders = 8.0;
  const Solution a = testing::solve(grid::naca4("2412"), {}, 0.7, 2.0, settings);
  const Solution b = testing::solve(testing::naca64a010(), {}, 0.8, 0.0, settings);
  std::printf("NACA 2412, M = 0.7, alpha = 2: %d iterations, C_l %.4f, C_m %.4f\n",
              a.result.iterations, a.result.coefficients.cl, a.result.coefficients.cm);
  std::printf("NACA 64A010, M = 0.8, alpha = 0: %d iterations, C_l %.2e\n", b.result.iterations,
              b.result.coefficients.cl);
  EXPECT_TRUE(a.result.converged);
  EXPECT_TRUE(b.result.converged);
  EXPECT_GT(a.result.coefficients.cl, 0.0);  // cambered: lift at positive incidence
  EXPECT_LT(a.result.coefficients.cm, 0.0);  // and a nose-down moment about c/4
}

}  // namespace
}  // namespace aeroel::flow
