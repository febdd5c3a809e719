// The cantilever elastica under a vertical dead tip load P, for the static solver's tests:
// the inextensible reference EI theta'' = P cos(theta), theta(0) = 0, theta'(L) = 0,
// integrated by shooting on theta'(0) with RK4, and the same problem in corotational beams.
#pragma once

#include <cmath>

#include "solver/structure/static_solver.h"
#include "tests/solver/structure/line_model.h"

namespace aeroel::structure::testing {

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

inline TipDisplacement finite_elements(double k, int elements, int load_steps) {
  const double L = 2.0, EI = 3.0;
  // EA L^2 / EI = 1e7: axial strain P/EA below 1e-6, the elastica is inextensible.
  const BeamSection section{1e7 * EI / (L * L), EI, 1.0, 0.0};
  BeamModel model = clamped_cantilever(L, elements, section);
  model.loads.push_back(NodalLoad{elements, 0.0, -k * EI / (L * L), 0.0, 0.0, 1e300});
  StaticOptions options;
  options.load_steps = load_steps;
  const StaticResult result = solve_static(model, options);
  const int tip = 3 * elements;
  return {-result.p[tip + 1] / L, -result.p[tip] / L};
}

}  // namespace aeroel::structure::testing
