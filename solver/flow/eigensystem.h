// Eigenvectors of the flux Jacobians for the diagonal algorithm, eq. (17)-(20) in a fixed
// frame (Pulliam & Chaussee, J. Comput. Phys. 39, 1981), with notes sec. 3's corrections:
// beta = 1/(sqrt(2) rho a), alpha = rho/(sqrt(2) a), phi^2 = (gamma-1)(u^2+v^2)/2 and the
// (phi - psi) entry of eq. (19), psi = 0 here. For direction kappa (xi or eta) with unit
// metric (kx, ky) = grad(kappa)/|grad(kappa)| and theta~ = kx u + ky v, the columns of T
// belong to the eigenvalues (K, K, K + a |grad kappa|, K - a |grad kappa|), K = kappa_x u +
// kappa_y v. Applied as matrix-vector products, never formed.
#pragma once

namespace aeroel::flow {

struct Eigenbasis {
  double rho, u, v, a, gamma;
  double kx, ky;  // unit metric direction

  // y = T x, eq. (19).
  inline void apply_T(const double* x, double* y) const {
    const double g1 = gamma - 1.0;
    const double alpha = rho / (1.4142135623730951 * a);
    const double phi2 = 0.5 * g1 * (u * u + v * v);
    const double theta = kx * u + ky * v;
    const double h = (phi2 + a * a) / g1;
    const double x3 = alpha * x[2], x4 = alpha * x[3];
    y[0] = x[0] + x3 + x4;
    y[1] = u * x[0] + ky * rho * x[1] + (u + kx * a) * x3 + (u - kx * a) * x4;
    y[2] = v * x[0] - kx * rho * x[1] + (v + ky * a) * x3 + (v - ky * a) * x4;
    y[3] = phi2 / g1 * x[0] + rho * (ky * u - kx * v) * x[1] + (h + a * theta) * x3 +
           (h - a * theta) * x4;
  }

  // y = T^-1 x, eq. (20).
  inline void apply_T_inv(const double* x, double* y) const {
    const double g1 = gamma - 1.0;
    const double beta = 1.0 / (1.4142135623730951 * rho * a);
    const double phi2 = 0.5 * g1 * (u * u + v * v);
    const double theta = kx * u + ky * v;
    const double inv_a2 = 1.0 / (a * a);
    // (gamma-1)(e - u rho_u - v rho_v + phi2/(gamma-1) rho) combination shared by rows 1, 3, 4.
    const double s = phi2 * x[0] - g1 * (u * x[1] + v * x[2] - x[3]);
    y[0] = x[0] - s * inv_a2;
    y[1] = (-(ky * u - kx * v) * x[0] + ky * x[1] - kx * x[2]) / rho;
    const double w = a * (kx * x[1] + ky * x[2] - theta * x[0]);
    y[2] = beta * (s + w);
    y[3] = beta * (s - w);
  }
};

}  // namespace aeroel::flow
