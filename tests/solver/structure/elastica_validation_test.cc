// Validation against published data: the tabulated elastica of a cantilever under a
// vertical dead tip load (Mattiasson, "Numerical results from large deflection beam and
// frame problems analysed by means of elliptic integrals", IJNME 17, 1981, Table I).
//   PL^2/EI = 1: tip deflection 0.30172 L, shortening 0.05643 L
//   PL^2/EI = 5: tip deflection 0.71379 L, shortening 0.38763 L
// Pass criteria: our shooting integration reproduces the table to its last digit (1e-5),
// and 20 corotational elements reproduce it within 1% (the foundation issue's bound).
// The issue quotes 0.3017 L and 0.0566 L for PL^2/EI = 1; the second is 0.3% above the table.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/solver/structure/elastica.h"

namespace aeroel::structure {
namespace {

struct TableRow {
  double k, deflection, shortening;
};
constexpr TableRow kMattiasson[] = {{1.0, 0.30172, 0.05643}, {5.0, 0.71379, 0.38763}};

TEST(ElasticaValidation, ShootingReproducesTable) {
  for (const TableRow& row : kMattiasson) {
    const testing::TipDisplacement ref = testing::Elastica{row.k}.solve();
    std::printf("PL^2/EI = %g: shooting %.6f L, %.6f L\n", row.k, ref.deflection, ref.shortening);
    EXPECT_NEAR(ref.deflection, row.deflection, 1e-5);
    EXPECT_NEAR(ref.shortening, row.shortening, 1e-5);
  }
}

TEST(ElasticaValidation, TwentyElementsWithinOnePercentOfTable) {
  for (const TableRow& row : kMattiasson) {
    const testing::TipDisplacement fe = testing::finite_elements(row.k, 20, 10);
    const double e_defl = std::abs(fe.deflection / row.deflection - 1.0);
    const double e_short = std::abs(fe.shortening / row.shortening - 1.0);
    std::printf("PL^2/EI = %g: 20 elements %.5f L (%.3f%%), %.5f L (%.3f%%)\n", row.k,
                fe.deflection, 100 * e_defl, fe.shortening, 100 * e_short);
    EXPECT_LT(e_defl, 0.01);
    EXPECT_LT(e_short, 0.01);
  }
}

}  // namespace
}  // namespace aeroel::structure
