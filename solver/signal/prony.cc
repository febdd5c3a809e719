#include "solver/signal/prony.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

namespace aeroel::signal {

std::vector<Mode> prony_modes(const std::vector<double>& x, double dt, int order) {
  const int n = static_cast<int>(x.size());
  const int rows = n - order;
  if (order < 1 || rows < order) return {};
  Eigen::MatrixXd A(rows, order);
  Eigen::VectorXd rhs(rows);
  for (int i = 0; i < rows; ++i) {
    rhs[i] = x[i + order];
    for (int k = 0; k < order; ++k) A(i, k) = x[i + order - 1 - k];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(rhs);
  // Companion matrix of z^P - c_1 z^(P-1) - ... - c_P.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(order, order);
  C.row(0) = c.transpose();
  for (int k = 1; k < order; ++k) C(k, k - 1) = 1.0;
  const Eigen::VectorXcd roots = Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
  std::vector<Mode> modes;
  for (const std::complex<double>& z : roots) {
    if (z.imag() <= 0.0) continue;
    modes.push_back(Mode{std::arg(z) / dt, std::log(std::abs(z)) / dt});
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.omega < b.omega; });
  return modes;
}

}  // namespace aeroel::signal
