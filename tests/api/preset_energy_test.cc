// Verification (conservation law): the energy balance |E(t) - E(0) - W_ext(t)| / max E on
// the three structural presets of notes sec. 7, with ICEC (bound 1e-6 at every step, from
// the issue) and with the nonlinear trapezoidal rule (reported, and required to be worse:
// the paper's point in sec. V). On flying-beam the drift of the angular momentum after the
// loads stop (t = 2.5) is measured: ICEC conserves energy by construction, not angular
// momentum.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "api/case.h"
#include "api/presets.h"
#include "api/structure_results.h"

namespace aeroel::api {
namespace {

struct Outcome {
  Json summary;
  bool failed = false;
  std::string error;
};

Outcome run_preset(const std::string& name, const std::string& integrator) {
  Json doc = preset(name).value();
  doc["integrator"] = integrator;
  const Case c = parse_case(doc).value();
  const StructureCase& sc = std::get<StructureCase>(c.body);
  StructureResults results(sc);
  Outcome out;
  try {
    structure::simulate(sc.model, sc.initial, sc.options,
                        [&](const structure::BeamSample& s) { results.add(s); });
    out.summary = results.summary(0.0);
  } catch (const SolverError& e) {
    out.failed = true;
    out.error = e.what();
    out.summary = results.failed_summary(0.0, e);
  }
  return out;
}

class PresetEnergy : public ::testing::TestWithParam<const char*> {};

TEST_P(PresetEnergy, IcecConservesEnergyTrapezoidalDoesNot) {
  const std::string name = GetParam();
  const Outcome icec = run_preset(name, "icec");
  ASSERT_FALSE(icec.failed) << icec.error;
  const double icec_error = icec.summary["energy"]["max_rel_error"].get<double>();
  const Outcome trap = run_preset(name, "trapezoidal");
  const double trap_error = trap.summary["energy"]["max_rel_error"].get<double>();
  std::printf("%s: max |E - E0 - W|/max E: icec %.3e, trapezoidal %.3e%s\n", name.c_str(),
              icec_error, trap_error,
              trap.failed ? (" (trapezoidal stopped: " + trap.error + ")").c_str() : "");
  EXPECT_LT(icec_error, 1e-6);  // issue bound, at every output step (output_every = 1)
  // The trapezoidal rule conserves energy only for linear systems: on these large-rotation
  // problems it must lose (or gain) orders of magnitude more than ICEC, or fail outright.
  EXPECT_TRUE(trap.failed || trap_error > 1e3 * icec_error) << trap_error;
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetEnergy,
                         ::testing::Values("cantilever-gravity", "free-chain", "flying-beam"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& ch : s) ch = ch == '-' ? '_' : ch;
                           return s;
                         });

TEST(PresetEnergy, FlyingBeamAngularMomentumDrift) {
  const Outcome icec = run_preset("flying-beam", "icec");
  ASSERT_FALSE(icec.failed) << icec.error;
  const Json& L = icec.summary["angular_momentum"];
  ASSERT_TRUE(L.is_object());
  const double drift = L["max_rel_drift"].get<double>();
  std::printf("flying-beam, icec: angular momentum %.6g after t = %g, max relative drift "
              "%.3e over 2.5 <= t <= 15\n",
              L["reference_kg_m2_per_s"].get<double>(), L["after_t_s"].get<double>(), drift);
  // Not a conservation law of the scheme: the energy-conserving midpoint force (48) is not
  // moment-free about a fixed point, so L drifts, by 6.3e-4 of its value on this case at
  // dt = 0.1. The bound guards that figure (a change of scheme or data would move it).
  EXPECT_GT(drift, 0.0);
  EXPECT_LT(drift, 2e-3);
}

}  // namespace
}  // namespace aeroel::api
