// Theodorsen's function against its tables and the linear flutter speed of the preset
// section (notes sec. 5) against the published value.
#include "solver/aeroelastic/theodorsen.h"

#include <cstdio>

#include <gtest/gtest.h>

namespace aeroel::aeroelastic {
namespace {

TEST(Theodorsen, FunctionMatchesTables) {
  // C(k) = F + iG, tabulated (Bisplinghoff, Ashley & Halfman, Table 5-1) to 4 decimals.
  const struct { double k, F, G; } table[] = {{0.1, 0.8319, -0.1723}, {0.5, 0.5979, -0.1507}, {1.0, 0.5394, -0.1003}};
  for (const auto& row : table) {
    const std::complex<double> c = theodorsen_function(row.k);
    EXPECT_NEAR(c.real(), row.F, 1e-4) << row.k;
    EXPECT_NEAR(c.imag(), row.G, 1e-4) << row.k;
  }
}

TEST(Theodorsen, PresetSectionFlutterSpeed) {
  // Lee, Price & Wong (Prog. Aerosp. Sci. 35, 1999) give U* = 6.2851 for mu = 100,
  // omega_h/omega_alpha = 0.2, x_alpha = 0.25, r_alpha^2 = 0.25, a_h = -0.5, from R. T.
  // Jones's two-term approximation of Wagner's function; the exact C(k) used here differs
  // from it by under 1%, the bound.
  const FlutterPoint f = theodorsen_flutter({});
  std::printf("Theodorsen flutter: U* = %.4f, omega/omega_alpha = %.4f, k = %.4f (Lee, Price & "
              "Wong: 6.2851)\n", f.u_star, f.frequency_ratio, f.reduced_frequency);
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.u_star, 6.2851, 0.01 * 6.2851);
}

}  // namespace
}  // namespace aeroel::aeroelastic
