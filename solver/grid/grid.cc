#include "solver/grid/grid.h"

namespace aeroel::grid {

Metrics compute_metrics(const StructuredGrid& g) {
  const int n = g.size();
  Metrics m;
  m.xi_x.resize(n);
  m.xi_y.resize(n);
  m.eta_x.resize(n);
  m.eta_y.resize(n);
  m.jac_inv.resize(n);
  for (int k = 0; k < g.nk; ++k) {
    for (int j = 0; j < g.nj; ++j) {
      const int jp = g.index((j + 1) % g.nj, k), jm = g.index((j + g.nj - 1) % g.nj, k);
      const double x_xi = 0.5 * (g.x[jp] - g.x[jm]);
      const double y_xi = 0.5 * (g.y[jp] - g.y[jm]);
      double x_eta, y_eta;
      if (k == 0) {
        const int a = g.index(j, 0), b = g.index(j, 1), c = g.index(j, 2);
        x_eta = 0.5 * (-3.0 * g.x[a] + 4.0 * g.x[b] - g.x[c]);
        y_eta = 0.5 * (-3.0 * g.y[a] + 4.0 * g.y[b] - g.y[c]);
      } else if (k == g.nk - 1) {
        const int a = g.index(j, k), b = g.index(j, k - 1), c = g.index(j, k - 2);
        x_eta = 0.5 * (3.0 * g.x[a] - 4.0 * g.x[b] + g.x[c]);
        y_eta = 0.5 * (3.0 * g.y[a] - 4.0 * g.y[b] + g.y[c]);
      } else {
        const int a = g.index(j, k + 1), b = g.index(j, k - 1);
        x_eta = 0.5 * (g.x[a] - g.x[b]);
        y_eta = 0.5 * (g.y[a] - g.y[b]);
      }
      const int i = g.index(j, k);
      m.xi_x[i] = y_eta;
      m.xi_y[i] = -x_eta;
      m.eta_x[i] = -y_xi;
      m.eta_y[i] = x_xi;
      m.jac_inv[i] = x_xi * y_eta - x_eta * y_xi;
    }
  }
  return m;
}

}  // namespace aeroel::grid
