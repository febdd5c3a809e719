// The flexible issue's acceptance 3 and 4 on its presets, run as the service runs them (the
// preset parsed, then the solver): flexible-fixed-a0 and -a5, the skin held as a body by
// stiff springs at M 0.8 and U = 7.96 in/s, released into the steady flow of its incidence.
//
// Reference: the paper's Fig. 19-20, qualitative (sec. VII.A): at 0 deg both surfaces are
// under suction, "in tension", and distend; at 5 deg the upper distends and the lower, under
// the higher pressure, contracts. And the energy balance: the skin's energy change is the
// work of the loads it received (ICEC with the load held over each step).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "api/case.h"
#include "api/flexible_case.h"
#include "api/flexible_results.h"
#include "api/presets.h"

namespace aeroel::api {
namespace {

struct FixedRun {
  DeflectionRecord deflection;
  double energy_change = 0.0, work = 0.0;
};

FixedRun run_preset(const char* name) {
  const FlexibleCase c = std::get<FlexibleCase>(parse_case(preset(name).value()).value().body);
  const structure::FlexibleAirfoil skin = make_skin(c);
  const grid::StructuredGrid g = grid::make_ogrid(c.airfoil(), c.grid);
  FixedRun run;
  const aeroelastic::FlexibleFlowResult r = aeroelastic::simulate_flexible_flow(
      g, c.gamma, skin, structure::rigid_body_state(skin, -c.alpha0_rad, {0, 0}), c.numerics,
      flexible_flow_settings(c), {},
      [&](const aeroelastic::FlexibleFlowSample& s, const structure::BeamState& state) {
        if (s.step > 0) run.deflection.add(structure::mean_normal_deflection(skin, state), c.skin.chord);
      });
  run.energy_change = r.samples.back().energy - r.samples.front().energy;
  run.work = r.samples.back().work;
  std::printf("%s: mean outward deflection of the upper / lower skin over the run %+.5f / "
              "%+.5f chords (at the end %+.5f / %+.5f, largest %.5f); energy change %.6e, work "
              "of the loads %.6e\n",
              name, run.deflection.upper_mean, run.deflection.lower_mean,
              run.deflection.upper_final, run.deflection.lower_final, run.deflection.max_abs,
              run.energy_change, run.work);
  return run;
}

TEST(FlexibleFixed, BothSurfacesDistendAtZeroIncidence) {
  const FixedRun r = run_preset("flexible-fixed-a0");
  EXPECT_GT(r.deflection.upper_mean, 0.0);  // acceptance 4: the signs
  EXPECT_GT(r.deflection.lower_mean, 0.0);
  EXPECT_GT(r.deflection.upper_final, 0.0);
  EXPECT_GT(r.deflection.lower_final, 0.0);
  EXPECT_LT(std::abs(r.energy_change - r.work), 0.01 * std::abs(r.work));  // acceptance 3: 1%
}

TEST(FlexibleFixed, UpperDistendsAndLowerContractsAtFiveDegrees) {
  const FixedRun r = run_preset("flexible-fixed-a5");
  EXPECT_GT(r.deflection.upper_mean, 0.0);
  EXPECT_LT(r.deflection.lower_mean, 0.0);
  EXPECT_GT(r.deflection.upper_final, 0.0);
  EXPECT_LT(r.deflection.lower_final, 0.0);
  EXPECT_LT(std::abs(r.energy_change - r.work), 0.01 * std::abs(r.work));
}

}  // namespace
}  // namespace aeroel::api
