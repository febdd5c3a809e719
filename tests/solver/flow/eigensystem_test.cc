// Unit test of eq. (19)-(20): T^-1 T = I and T^-1 A T = Lambda for the fixed-frame flux
// Jacobian A = dE/dQ along a random direction, to round-off (notes sec. 3 asks for it).
#include "solver/flow/eigensystem.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "solver/flow/gas.h"

namespace aeroel::flow {
namespace {

// Flux along (kx, ky) (unnormalized metrics) of a conserved state.
Eigen::Vector4d flux(const Eigen::Vector4d& q, double kx, double ky, double gamma) {
  const double rho = q[0], u = q[1] / rho, v = q[2] / rho;
  const double p = pressure({q[0], q[1], q[2], q[3]}, gamma);
  const double K = kx * u + ky * v;
  return Eigen::Vector4d(rho * K, q[1] * K + kx * p, q[2] * K + ky * p, K * (q[3] + p));
}

TEST(Eigensystem, DiagonalizesFluxJacobian) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double gamma = 1.4, rho = 0.5 + u01(rng), u = u01(rng) - 0.5, v = u01(rng) - 0.5;
    const double p = 0.3 + u01(rng);
    const double kx = 2.0 * u01(rng) - 1.0, ky = 2.0 * u01(rng) - 1.0;
    const Conserved c = conserved(rho, u, v, p, gamma);
    const Eigen::Vector4d q(c[0], c[1], c[2], c[3]);
    Eigen::Matrix4d A;  // central differences: flux is smooth, error ~1e-10
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector4d dq = Eigen::Vector4d::Zero();
      dq[i] = 1e-6;
      A.col(i) = (flux(q + dq, kx, ky, gamma) - flux(q - dq, kx, ky, gamma)) / 2e-6;
    }
    const double norm = std::hypot(kx, ky);
    const Eigenbasis basis{rho, u, v, std::sqrt(gamma * p / rho), gamma, kx / norm, ky / norm};
    Eigen::Matrix4d T, T_inv;
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero(), y;
      e[i] = 1.0;
      basis.apply_T(e.data(), y.data());
      T.col(i) = y;
      basis.apply_T_inv(e.data(), y.data());
      T_inv.col(i) = y;
    }
    EXPECT_LT((T_inv * T - Eigen::Matrix4d::Identity()).norm(), 1e-13);
    const double K = kx * u + ky * v, c_norm = basis.a * norm;
    const Eigen::Vector4d lambda(K, K, K + c_norm, K - c_norm);
    const Eigen::Matrix4d L = T_inv * A * T;
    EXPECT_LT((L - Eigen::Matrix4d(lambda.asDiagonal())).norm(), 1e-8) << L;
  }
}

}  // namespace
}  // namespace aeroel::flow
