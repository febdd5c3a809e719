// The flexible issue's acceptance 3, 4 and 5 on its presets, run as the service runs them (the
// preset parsed, then the solver): flexible-fixed-a0 and -a5, the skin held as a body by
// stiff springs at M 0.8 and U = 7.96 in/s, released into the steady flow of its incidence.
//
// Reference: the paper's Fig. 19-20, qualitative (sec. VII.A): at 0 deg both surfaces are
// under suction, "in tension", and distend; at 5 deg the upper distends and the lower, under
// the higher pressure, contracts. And the energy balance: the skin's energy change is the
// work of the loads it received (ICEC with the load held over each step).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

// Acceptance 7's reference: the static aeroelastic equilibrium of flexible-fixed-a0 on grids
// regenerated around the deformed skin (static_flexible.h), where every geometric effect of
// the deformation is in the grid. The original method's view of that settled shape (the
// fixed grid on the panel's frame, the whole deformation in eq. 50's metrics update) must give
// the flow the same loads: the skin's equilibrium under them within 1% of the reference. The
// bound: eq. (50) moves the same wall points as the regenerated grid and only spreads the
// 0.08%-chord deformation differently into the field, so the loads differ by a small fraction
// of the deformation's own effect on them; measured 0.01%. The integrated method's view
// (lines on their elements' frames, velocities of neighbouring lines differenced in their own
// bases, the paper's approximation) is printed, not asserted: 11% too small.
TEST(FlexibleFixed, OriginalMethodGivesTheRegeneratedGridsLoads) {
  const FlexibleCase c =
      std::get<FlexibleCase>(parse_case(preset("flexible-fixed-a0").value()).value().body);
  const structure::FlexibleAirfoil skin = make_skin(c);
  const aeroelastic::StaticFlexibleSettings settings = static_flexible_settings(c);
  const aeroelastic::StaticFlexibleResult reference = aeroelastic::static_flexible_equilibrium(
      skin, c.airfoil(), structure::rigid_body_state(skin, 0.0, {0, 0}), settings);
  ASSERT_TRUE(reference.converged);
  const structure::SurfaceDeflection ref = reference.passes.back().deflection;
  const double L = c.skin.chord;
  EXPECT_GT(ref.upper, 0.0);  // both distend, as the coupled run (acceptance 4)
  EXPECT_GT(ref.lower, 0.0);
  const grid::StructuredGrid g = grid::make_ogrid(c.airfoil(), c.grid);
  double error[2];
  for (const bool integrated : {true, false}) {
    const aeroelastic::CouplingView v =
        aeroelastic::coupling_view(skin, g, reference.state, settings, integrated);
    const structure::SurfaceDeflection d = structure::mean_normal_deflection(
        skin, aeroelastic::static_equilibrium(skin, reference.state, v.loads));
    error[integrated] = std::max(std::abs(d.upper / ref.upper - 1.0), std::abs(d.lower / ref.lower - 1.0));
    std::printf("%s view: upper %+.6f, lower %+.6f c against %+.6f, %+.6f c on regenerated "
                "grids (%zu passes): %.2f%%\n",
                integrated ? "integrated" : "original", d.upper / L, d.lower / L, ref.upper / L,
                ref.lower / L, reference.passes.size(), 100.0 * error[integrated]);
  }
  EXPECT_LT(error[false], 0.01);
}

// Acceptance 5: flexible-pp-u2.42 at its step, at half the step and with twice the skin
// elements. Here the response grows (sigma ~ 0.10 per c/a_inf) and every run stops at the
// alpha limit (15 deg) in its third pitch period, so the peak over the first five periods is
// the limit crossing; the peaks of the first two periods, which the limit does not set, are
// compared too. The bound is the 5% on each.
std::vector<double> period_peaks(const char* name, const std::string& key, Json value) {
  Json document = preset(name).value();
  document[Json::json_pointer(key)] = std::move(value);
  const FlexibleCase c = std::get<FlexibleCase>(parse_case(document).value().body);
  const structure::FlexibleAirfoil skin = make_skin(c);
  const grid::StructuredGrid g = grid::make_ogrid(c.airfoil(), c.grid);
  aeroelastic::FlexibleFlowSettings settings = flexible_flow_settings(c);
  const long per_period = document["time"].value("steps_per_period", 100);
  settings.steps = static_cast<int>(5 * per_period);
  const aeroelastic::FlexibleFlowResult r = aeroelastic::simulate_flexible_flow(
      g, c.gamma, skin, structure::rigid_body_state(skin, -c.alpha0_rad, {0, 0}), c.numerics,
      settings);
  std::vector<double> peaks(3, 0.0);  // periods 1, 2, and all five
  for (const aeroelastic::FlexibleFlowSample& s : r.samples) {
    const long period = s.step / per_period;
    if (period < 2) peaks[period] = std::max(peaks[period], std::abs(s.alpha_deg));
    peaks[2] = std::max(peaks[2], std::abs(s.alpha_deg));
  }
  std::printf("%s with %s = %s: peak |alpha| %.4f, %.4f deg in periods 1, 2; %.4f deg over the "
              "run (%d steps of %ld; stopped at the alpha limit: %d)\n",
              name, key.c_str(), document[Json::json_pointer(key)].dump().c_str(), peaks[0],
              peaks[1], peaks[2], r.samples.back().step, 5 * per_period,
              r.response.hit_alpha_limit ? 1 : 0);
  return peaks;
}

TEST(FlexiblePitchPlunge, HalfTheStepAndTwiceTheElementsMoveThePeakByLessThanFivePercent) {
  const std::vector<double> base = period_peaks("flexible-pp-u2.42", "/time/steps_per_period", 100);
  const std::vector<double> fine_time =
      period_peaks("flexible-pp-u2.42", "/time/steps_per_period", 200);
  const std::vector<double> fine_skin =
      period_peaks("flexible-pp-u2.42", "/structure/skin_elements", 128);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(fine_time[i] / base[i] - 1.0), 0.05) << "peak " << i;
    EXPECT_LT(std::abs(fine_skin[i] / base[i] - 1.0), 0.05) << "peak " << i;
  }
}

}  // namespace
}  // namespace aeroel::api
