#include "solver/aeroelastic/theodorsen.h"

#include <array>
#include <cmath>
#include <vector>

namespace aeroel::aeroelastic {

namespace {

using cd = std::complex<double>;

// The two roots Z of the flutter determinant at reduced frequency k.
std::array<cd, 2> roots(const TheodorsenSection& s, double k) {
  const cd i(0.0, 1.0), C = theodorsen_function(k);
  const cd L_h = 1.0 - 2.0 * i * C / k;
  const cd L_a = 0.5 - i * (1.0 + 2.0 * C) / k - 2.0 * C / (k * k);
  const cd M_h = 0.5, M_a = 0.375 - i / k;
  const double e = 0.5 + s.a_h, mu = s.mu, R2 = s.omega_ratio * s.omega_ratio;
  const cd a1 = mu + L_h, b1 = -mu * R2;
  const cd a2 = mu * s.r_alpha_sq + M_a - e * (L_a + M_h) + e * e * L_h, b2 = -mu * s.r_alpha_sq;
  const cd p = (mu * s.x_alpha + L_a - e * L_h) * (mu * s.x_alpha + M_h - e * L_h);
  // (a1 + b1 Z)(a2 + b2 Z) - p = 0.
  const cd A = b1 * b2, B = a1 * b2 + a2 * b1, Cc = a1 * a2 - p;
  const cd d = std::sqrt(B * B - 4.0 * A * Cc);
  return {(-B + d) / (2.0 * A), (-B - d) / (2.0 * A)};
}

double damping(const cd& z) { return z.imag() / z.real(); }

}  // namespace

std::complex<double> theodorsen_function(double k) {
  const cd i(0.0, 1.0);
  const cd h0 = std::cyl_bessel_j(0.0, k) - i * std::cyl_neumann(0.0, k);
  const cd h1 = std::cyl_bessel_j(1.0, k) - i * std::cyl_neumann(1.0, k);
  return h1 / (h1 + i * h0);
}

FlutterPoint theodorsen_flutter(const TheodorsenSection& s, double k_min, double k_max) {
  // Speed falls as k rises; scan k downward (speed upward) and take the first crossing of
  // either branch, tracking branches by the ordering of Re Z.
  const int n = 4000;
  FlutterPoint best;
  auto sorted = [&](double k) {
    std::array<cd, 2> z = roots(s, k);
    if (z[0].real() > z[1].real()) std::swap(z[0], z[1]);
    return z;
  };
  for (int branch = 0; branch < 2; ++branch) {
    double k_prev = k_max, g_prev = damping(sorted(k_max)[branch]);
    for (int m = 1; m <= n; ++m) {
      const double k = k_max * std::pow(k_min / k_max, double(m) / n);
      const double g = damping(sorted(k)[branch]);
      if (g_prev * g < 0.0) {
        double lo = k, hi = k_prev, glo = g;
        for (int it = 0; it < 80; ++it) {
          const double mid = 0.5 * (lo + hi), gm = damping(sorted(mid)[branch]);
          if ((gm < 0.0) == (glo < 0.0)) {
            lo = mid;
            glo = gm;
          } else {
            hi = mid;
          }
        }
        const double kf = 0.5 * (lo + hi);
        const cd z = sorted(kf)[branch];
        const double u_star = 1.0 / (kf * std::sqrt(z.real()));
        if (!best.found || u_star < best.u_star) {
          best = {true, u_star, 1.0 / std::sqrt(z.real()), kf};
        }
        break;
      }
      k_prev = k;
      g_prev = g;
    }
  }
  return best;
}

}  // namespace aeroel::aeroelastic
