// Verification: small-amplitude natural frequencies of a clamped-free beam against
// Euler-Bernoulli theory, omega_n = (beta_n L)^2 sqrt(EI / (rhoA L^4)), and the observed
// order of convergence under mesh refinement.
#include "solver/structure/modal.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/solver/structure/line_model.h"

namespace aeroel::structure {
namespace {

constexpr double kBeta1L = 1.87510407;  // roots of cos(bL) cosh(bL) = -1
constexpr double kBeta2L = 4.69409113;

// rhoI = 0: Euler-Bernoulli theory has no rotary inertia; the rotations are condensed.
const BeamSection kSection{1e6, 2.0, 3.0, 0.0};
constexpr double kLength = 1.5;

double exact(double beta_l) {
  return beta_l * beta_l * std::sqrt(kSection.EI / (kSection.rhoA * std::pow(kLength, 4)));
}

std::pair<double, double> relative_errors(int elements) {
  const BeamModel model = testing::clamped_cantilever(kLength, elements, kSection);
  const std::vector<double> omega = natural_frequencies(model, Eigen::VectorXd::Zero(model.dofs()));
  // Axial modes sit far above (EA/EI = 5e5), so the two lowest are the first bending modes.
  return {std::abs(omega[0] / exact(kBeta1L) - 1.0), std::abs(omega[1] / exact(kBeta2L) - 1.0)};
}

TEST(Modal, CantileverFrequenciesMatchEulerBernoulli) {
  const auto [e1, e2] = relative_errors(10);
  std::printf("10 elements: mode 1 error %.4f%%, mode 2 error %.4f%%\n", 100 * e1, 100 * e2);
  EXPECT_LT(e1, 0.01);  // issue bound: 1%
  EXPECT_LT(e2, 0.02);  // issue bound: 2%
}

TEST(Modal, FrequencyErrorFallsAtSecondOrder) {
  // Cubic Hermite stiffness with a lumped (diagonal) mass: the lumping error dominates and is
  // O(h^2), so each halving of h should divide the error by about 4 (order 2 +- 0.2).
  const auto [a1, a2] = relative_errors(10);
  const auto [b1, b2] = relative_errors(20);
  const auto [c1, c2] = relative_errors(40);
  const double orders[4] = {std::log2(a1 / b1), std::log2(b1 / c1), std::log2(a2 / b2),
                            std::log2(b2 / c2)};
  std::printf("observed orders: mode 1 %.3f %.3f, mode 2 %.3f %.3f\n", orders[0], orders[1],
              orders[2], orders[3]);
  for (double order : orders) EXPECT_NEAR(order, 2.0, 0.2);
}

}  // namespace
}  // namespace aeroel::structure
