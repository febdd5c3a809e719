// A structured O-grid and its metrics (paper sec. II; Pulliam & Steger's ARC2D notation).
//
// Storage: point (j, k) at index j + nj * k; j runs around the airfoil, periodic
// (j = nj is j = 0, the trailing edge), clockwise so that (xi, eta) is right-handed with
// eta = k pointing away from the wall (k = 0) to the far field (k = nk - 1).
// Metrics use second-order central differences (one-sided second-order at the k
// boundaries) and are stored scaled by J^-1, the form in which they enter the fluxes of
// eq. (7):  xi_x/J = y_eta, xi_y/J = -x_eta, eta_x/J = -y_xi, eta_y/J = x_xi,
// J^-1 = x_xi y_eta - x_eta y_xi. Because the flux derivatives use the same central
// operators, delta_xi(y_eta) = delta_eta(y_xi) holds exactly and a uniform flow has a zero
// residual to round-off (freestream preservation).
#pragma once

#include <vector>

namespace aeroel::grid {

struct StructuredGrid {
  int nj = 0;
  int nk = 0;
  std::vector<double> x, y;  // chord units
  int index(int j, int k) const { return j + nj * k; }
  int size() const { return nj * nk; }
};

struct Metrics {
  // All scaled by J^-1 (see header comment), per grid point.
  std::vector<double> xi_x, xi_y, eta_x, eta_y;
  std::vector<double> jac_inv;  // J^-1, the cell area per unit (xi, eta)
};

Metrics compute_metrics(const StructuredGrid& grid);

}  // namespace aeroel::grid
