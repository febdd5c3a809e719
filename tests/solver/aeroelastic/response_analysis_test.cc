// The envelope analysis of alpha(t) (analyze_response, section_flow.h) on signals whose
// answer is known: exp(sigma t) sin(omega t) about a mean, and a response that has decayed
// to the level of a fast ripple (the flexible skin's vibration), which is damped.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solver/aeroelastic/section_flow.h"

namespace aeroel::aeroelastic {
namespace {

ResponseAnalysis analyze(double sigma, double omega, double mean, double ripple = 0.0) {
  std::vector<double> t, alpha;
  for (int n = 0; n <= 4000; ++n) {
    t.push_back(0.05 * n);
    // A cosine, so that alpha(0) - mean is the release amplitude (2 deg).
    alpha.push_back(mean + 2.0 * std::exp(sigma * t.back()) * std::cos(omega * t.back()) +
                    ripple * std::sin(37.0 * t.back()));
  }
  return analyze_response(t, alpha);
}

TEST(ResponseAnalysis, ClassifiesKnownEnvelopes) {
  const ResponseAnalysis lco = analyze(0.0, 0.5, 1.0);
  EXPECT_EQ(lco.classification, "limit_cycle");
  EXPECT_NEAR(lco.lco_amplitude_deg, 2.0, 0.01);  // the peaks sample the crest to (omega dt)^2
  EXPECT_NEAR(lco.frequency, 0.5, 0.005);
  const ResponseAnalysis growing = analyze(0.01, 0.5, 0.0);
  EXPECT_EQ(growing.classification, "divergent");
  EXPECT_NEAR(growing.growth_rate, 0.01, 1e-4);
  const ResponseAnalysis decaying = analyze(-0.01, 0.5, 0.0);
  EXPECT_EQ(decaying.classification, "damped");
  EXPECT_NEAR(decaying.growth_rate, -0.01, 1e-4);
}

TEST(ResponseAnalysis, ADecayedResponseUnderARippleIsDamped) {
  // Decayed by e^-10 (to 9e-5 deg) by the second half, under a 1e-3 deg ripple whose peaks
  // keep a constant envelope: the fitted rate is ~0, yet nothing of the release is left.
  const ResponseAnalysis r = analyze(-0.1, 0.5, 0.0, 1e-3);
  EXPECT_EQ(r.classification, "damped");
  EXPECT_EQ(r.lco_amplitude_deg, 0.0);
}

TEST(ResponseAnalysis, AQuiverOfAHeldAirfoilIsNoLimitCycle) {
  // Released from rest at zero (a fixed flexible preset: the panel held by stiff springs),
  // alpha quivers by 1e-6 deg at a constant envelope: nothing to call a limit cycle. A
  // cycle of 1e-3 deg from the same start still is one.
  std::vector<double> t, quiver, small_cycle;
  for (int n = 0; n <= 4000; ++n) {
    t.push_back(0.05 * n);
    quiver.push_back(1e-6 * std::sin(0.5 * t.back()));
    small_cycle.push_back(1e-3 * std::sin(0.5 * t.back()));
  }
  EXPECT_EQ(analyze_response(t, quiver).classification, "damped");
  const ResponseAnalysis cycle = analyze_response(t, small_cycle);
  EXPECT_EQ(cycle.classification, "limit_cycle");
  EXPECT_NEAR(cycle.lco_amplitude_deg, 1e-3, 1e-5);
}

}  // namespace
}  // namespace aeroel::aeroelastic
