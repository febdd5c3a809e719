// Unit tests of the pentadiagonal solves against a dense solve of the same system.
#include "solver/flow/pentadiagonal.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace aeroel::flow {
namespace {

struct Bands {
  std::vector<double> a, b, c, d, e, r;
};

Bands random_bands(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Bands s{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
          std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    s.a[i] = 0.3 * u(rng);
    s.b[i] = u(rng);
    s.d[i] = u(rng);
    s.e[i] = 0.3 * u(rng);
    s.c[i] = 3.0 + u(rng);  // dominant diagonal, as in the ADI operators
    s.r[i] = u(rng);
  }
  return s;
}

Eigen::MatrixXd dense(const Bands& s, bool periodic) {
  const int n = static_cast<int>(s.c.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  const std::vector<double>* bands[5] = {&s.a, &s.b, &s.c, &s.d, &s.e};
  for (int i = 0; i < n; ++i) {
    for (int o = -2; o <= 2; ++o) {
      int col = i + o;
      if (periodic) col = (col + n) % n;
      if (col < 0 || col >= n) continue;
      A(i, col) += (*bands[o + 2])[i];
    }
  }
  return A;
}

TEST(Pentadiagonal, MatchesDenseSolve) {
  std::mt19937 rng(7);
  for (int n : {1, 2, 3, 5, 17, 51}) {
    Bands s = random_bands(n, rng);
    const Eigen::MatrixXd A = dense(s, false);
    const Eigen::VectorXd rhs = Eigen::Map<Eigen::VectorXd>(s.r.data(), n);
    const Eigen::VectorXd x = A.partialPivLu().solve(rhs);
    solve_pentadiagonal(n, s.a.data(), s.b.data(), s.c.data(), s.d.data(), s.e.data(), s.r.data());
    for (int i = 0; i < n; ++i) EXPECT_NEAR(s.r[i], x[i], 1e-12) << "n " << n << " i " << i;
  }
}

TEST(Pentadiagonal, PeriodicMatchesDenseSolve) {
  std::mt19937 rng(8);
  for (int n : {6, 7, 20, 148}) {
    Bands s = random_bands(n, rng);
    const Eigen::MatrixXd A = dense(s, true);
    const Eigen::VectorXd rhs = Eigen::Map<Eigen::VectorXd>(s.r.data(), n);
    const Eigen::VectorXd x = A.partialPivLu().solve(rhs);
    PeriodicPentadiagonal solver(n);
    solver.solve(s.a.data(), s.b.data(), s.c.data(), s.d.data(), s.e.data(), s.r.data());
    for (int i = 0; i < n; ++i) EXPECT_NEAR(s.r[i], x[i], 1e-12) << "n " << n << " i " << i;
  }
}

}  // namespace
}  // namespace aeroel::flow
