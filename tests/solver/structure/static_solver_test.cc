// Verification of large-deflection statics: a cantilever under a vertical dead tip load P
// against the inextensible elastica EI theta'' = P cos(theta), theta(0) = 0, theta'(L) = 0,
// integrated here by shooting on theta'(0) with RK4.
#include "solver/structure/static_solver.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/solver/structure/line_model.h"

namespace aeroel::structure {
namespace {

struct TipDisplacement {
  double deflection;  // downward, over L
  double shortening;  // over L
};

// Elastica with unit length and load parameter k = P L^2 / EI; s in [0, 1].
struct Elastica {
  double k;
  // Integrates from s = 0 with curvature kappa0 and returns (theta'(1), x(1), y(1)).
  Eigen::Vector3d shoot(double kappa0, int steps = 4000) const {
    Eigen::Vector4d z(0.0, kappa0, 0.0, 0.0);  // theta, theta', x, y
    auto rhs = [&](const Eigen::Vector4d& w) {
      return Eigen::Vector4d(w[1], k * std::cos(w[0]), std::cos(w[0]), std::sin(w[0]));
    };
    const double h = 1.0 / steps;
    for (int i = 0; i < steps; ++i) {
      const Eigen::Vector4d k1 = rhs(z), k2 = rhs(z + 0.5 * h * k1), k3 = rhs(z + 0.5 * h * k2),
                            k4 = rhs(z + h * k3);
      z += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return Eigen::Vector3d(z[1], z[2], z[3]);
  }
  TipDisplacement solve() const {
    // theta'(1) grows monotonically with kappa0 on [-k, 0]: bisect to round-off.
    double lo = -k, hi = 0.0;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      (shoot(mid)[0] < 0.0 ? lo : hi) = mid;
    }
    const Eigen::Vector3d end = shoot(0.5 * (lo + hi));
    return {-end[2], 1.0 - end[1]};
  }
};

TipDisplacement finite_elements(double k, int elements, int load_steps) {
  const double L = 2.0, EI = 3.0;
  // EA L^2 / EI = 1e7: axial strain P/EA below 1e-6, the elastica is inextensible.
  const BeamSection section{1e7 * EI / (L * L), EI, 1.0, 0.0};
  BeamModel model = testing::clamped_cantilever(L, elements, section);
  model.loads.push_back(NodalLoad{elements, 0.0, -k * EI / (L * L), 0.0, 0.0, 1e300});
  StaticOptions options;
  options.load_steps = load_steps;
  const StaticResult result = solve_static(model, options);
  const int tip = 3 * elements;
  return {-result.p[tip + 1] / L, -result.p[tip] / L};
}

TEST(StaticSolver, ElasticaReferenceMatchesPublishedValues) {
  // Tabulated elastica for PL^2/EI = 1 (Mattiasson, IJNME 17, 1981, Table I): tip deflection
  // 0.30172 L, shortening 0.05643 L. The issue quotes 0.3017 L and 0.0566 L; the second is
  // 0.3% above both the table and this integration. RK4 with 4000 steps and bisection to
  // round-off are exact to ~1e-12, so the bound is the table's last digit.
  const TipDisplacement ref = Elastica{1.0}.solve();
  std::printf("elastica PL^2/EI = 1: deflection %.6f L, shortening %.6f L\n", ref.deflection,
              ref.shortening);
  EXPECT_NEAR(ref.deflection, 0.30172, 1e-5);
  EXPECT_NEAR(ref.shortening, 0.05643, 1e-5);
  // Same table, PL^2/EI = 5: 0.71379 L and 0.38763 L.
  const TipDisplacement ref5 = Elastica{5.0}.solve();
  EXPECT_NEAR(ref5.deflection, 0.71379, 1e-5);
  EXPECT_NEAR(ref5.shortening, 0.38763, 1e-5);
}

class ElasticaTest : public ::testing::TestWithParam<double> {};

TEST_P(ElasticaTest, TwentyElementsWithinOnePercent) {
  const double k = GetParam();
  const TipDisplacement ref = Elastica{k}.solve();
  const TipDisplacement fe = finite_elements(k, 20, 10);
  const double e_defl = std::abs(fe.deflection / ref.deflection - 1.0);
  const double e_short = std::abs(fe.shortening / ref.shortening - 1.0);
  std::printf("PL^2/EI = %g: deflection %.5f L (ref %.5f, error %.3f%%), shortening %.5f L "
              "(ref %.5f, error %.3f%%)\n",
              k, fe.deflection, ref.deflection, 100 * e_defl, fe.shortening, ref.shortening,
              100 * e_short);
  EXPECT_LT(e_defl, 0.01);  // issue bound: 1%
  EXPECT_LT(e_short, 0.01);
}

INSTANTIATE_TEST_SUITE_P(TipLoads, ElasticaTest, ::testing::Values(1.0, 5.0));

}  // namespace
}  // namespace aeroel::structure
