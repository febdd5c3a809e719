// Verification of large-deflection statics: a cantilever under a vertical dead tip load P
// against the inextensible elastica integrated in the test (elastica.h).
#include "solver/structure/static_solver.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/solver/structure/elastica.h"

namespace aeroel::structure {
namespace {

using testing::Elastica;
using testing::TipDisplacement;
using testing::finite_elements;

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
