#include "solver/structure/modal.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace aeroel::structure {

std::vector<double> natural_frequencies(const BeamModel& model, const Eigen::VectorXd& p) {
  Eigen::VectorXd f;
  Eigen::MatrixXd K;
  internal_force(model, p, f, &K);
  const Eigen::VectorXd m = lumped_mass(model);
  const Eigen::VectorXd free = free_dofs(model);
  std::vector<int> massive, massless;
  for (int i = 0; i < model.dofs(); ++i) {
    if (free[i] == 0.0) continue;
    (m[i] > 0.0 ? massive : massless).push_back(i);
  }
  const int nm = static_cast<int>(massive.size()), nz = static_cast<int>(massless.size());
  Eigen::MatrixXd Kmm(nm, nm), Kmz(nm, nz), Kzz(nz, nz);
  for (int a = 0; a < nm; ++a) {
    for (int b = 0; b < nm; ++b) Kmm(a, b) = K(massive[a], massive[b]);
    for (int b = 0; b < nz; ++b) Kmz(a, b) = K(massive[a], massless[b]);
  }
  for (int a = 0; a < nz; ++a)
    for (int b = 0; b < nz; ++b) Kzz(a, b) = K(massless[a], massless[b]);
  Eigen::MatrixXd Kc = Kmm;
  if (nz > 0) Kc -= Kmz * Kzz.partialPivLu().solve(Kmz.transpose());
  Eigen::VectorXd inv_sqrt_m(nm);
  for (int a = 0; a < nm; ++a) inv_sqrt_m[a] = 1.0 / std::sqrt(m[massive[a]]);
  const Eigen::MatrixXd A = inv_sqrt_m.asDiagonal() * Kc * inv_sqrt_m.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (A + A.transpose()),
                                                    Eigen::EigenvaluesOnly);
  std::vector<double> omega;
  for (int a = 0; a < nm; ++a) omega.push_back(std::sqrt(std::max(0.0, eig.eigenvalues()[a])));
  std::sort(omega.begin(), omega.end());
  return omega;
}

}  // namespace aeroel::structure
