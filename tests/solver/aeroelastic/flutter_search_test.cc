// Euler-based flutter searches of the preset section (rigid-aeroelasticity issue, acceptance
// 4 and 5), default grid and numerics, 10 uncoupled pitch periods per run, released from
// alpha = 5 deg. Several minutes: each run is a coupled simulation.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/aeroelastic/flutter_search.h"
#include "solver/aeroelastic/theodorsen.h"
#include "solver/grid/ogrid.h"

namespace aeroel::aeroelastic {
namespace {

FlutterSearchResult search_at(double mach, double u_min, double u_max, double tolerance) {
  static const grid::StructuredGrid g = grid::make_ogrid(grid::naca4("0012"), {});
  structure::TypicalSection section;
  section.mach = mach;
  structure::SectionState initial;
  initial.q[1] = 5.0 * std::numbers::pi / 180.0;
  FlutterSearchSettings s;
  s.u_min = u_min;
  s.u_max = u_max;
  s.tolerance = tolerance;
  const FlutterSearchResult r = flutter_search(g, 1.4, section, initial, {}, {}, s);
  for (const FlutterRun& run : r.runs) {
    std::printf("  M = %.1f, U* = %.4f: %s, sigma %+.5f per unit t, frequency %.5f, %d steps\n", mach,
                run.u_star, run.response.classification.c_str(), run.response.growth_rate,
                run.response.frequency, run.steps);
  }
  std::printf("M = %.1f: flutter U* %.4f (bracket %.4f-%.4f), frequency %.5f rad per unit t, "
              "%zu runs%s%s\n", mach, r.flutter_u_star, r.bracket_low, r.bracket_high,
              r.flutter_frequency, r.runs.size(), r.found ? "" : ": not found, ", r.reason.c_str());
  return r;
}

TEST(FlutterSearch, LowSpeedLimitIsTheodorsen) {
  // M = 0.3 against the incompressible Theodorsen flutter speed (6.2566 for this section);
  // bound 10%. The bracket [5.5, 7.5] holds +-10% of it.
  const double theodorsen = theodorsen_flutter({}).u_star;
  const FlutterSearchResult r = search_at(0.3, 5.5, 7.5, 0.1);
  ASSERT_TRUE(r.found) << r.reason;
  std::printf("Euler at M = 0.3: U* %.4f; Theodorsen %.4f: %+.1f%%\n", r.flutter_u_star, theodorsen,
              100 * (r.flutter_u_star / theodorsen - 1.0));
  EXPECT_LT(std::abs(r.flutter_u_star / theodorsen - 1.0), 0.10);
}

TEST(FlutterSearch, PresetSectionAtMach05) {
  const FlutterSearchResult r = search_at(0.5, 4.0, 8.0, 0.05);
  ASSERT_TRUE(r.found) << r.reason;
  EXPECT_GT(r.flutter_u_star, 4.0);
  EXPECT_LT(r.flutter_u_star, 8.0);
  EXPECT_GT(r.flutter_frequency, 0.0);
}

}  // namespace
}  // namespace aeroel::aeroelastic
