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

}  // namespace
}  // namespace aeroel::aeroelastic
