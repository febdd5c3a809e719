// Linear flutter of the typical section in incompressible flow: Theodorsen's unsteady
// aerodynamics and the V-g (k) method (Bisplinghoff, Ashley & Halfman, Aeroelasticity, 1955,
// sec. 9-6; Theodorsen, NACA Report 496, 1935). The low-speed limit the Euler-based flutter
// search is checked against.
//
// Section data as in eq. (22): mu, x_alpha (semichords, centre of mass aft of the elastic
// axis), r_alpha_sq, omega_ratio = omega_h / omega_alpha, and the elastic axis a_h in
// semichords aft of mid-chord (a_h = 2 x_ea/c - 1: -0.5 for the quarter chord). Harmonic
// motion at reduced frequency k = omega b / U gives, with h positive down and alpha nose up,
//   [mu (1 - R^2 Z) + L_h] h/b + [mu x_alpha + L_a - (1/2 + a) L_h] alpha = 0
//   [mu x_alpha + M_h - (1/2 + a) L_h] h/b
//     + [mu r^2 (1 - Z) + M_a - (1/2 + a)(L_a + M_h) + (1/2 + a)^2 L_h] alpha = 0,
// Z = (omega_alpha/omega)^2 (1 + i g), R = omega_ratio, and Theodorsen's coefficients
//   L_h = 1 - 2 i C/k, L_a = 1/2 - i (1 + 2C)/k - 2C/k^2, M_h = 1/2, M_a = 3/8 - i/k,
// C(k) = H1(k) / (H1(k) + i H0(k)) with the Hankel functions H_n = J_n - i Y_n. Each k gives
// two roots Z; a root with g = Im Z / Re Z = 0 is a neutral oscillation: flutter at
// U* = U/(b omega_alpha) = 1/(k sqrt(Re Z)) and omega/omega_alpha = 1/sqrt(Re Z).
#pragma once

#include <complex>

namespace aeroel::aeroelastic {

struct TheodorsenSection {
  double mu = 100.0, x_alpha = 0.25, r_alpha_sq = 0.25, omega_ratio = 0.2, a_h = -0.5;
};

std::complex<double> theodorsen_function(double k);

struct FlutterPoint {
  bool found = false;
  double u_star = 0.0;          // U / (b omega_alpha)
  double frequency_ratio = 0.0;  // omega / omega_alpha at flutter
  double reduced_frequency = 0.0;
};

// The lowest-speed neutral crossing of g over k in [k_min, k_max] (scanned on a fine
// logarithmic grid, then refined by bisection in k).
FlutterPoint theodorsen_flutter(const TheodorsenSection& s, double k_min = 0.01, double k_max = 2.0);

}  // namespace aeroel::aeroelastic
