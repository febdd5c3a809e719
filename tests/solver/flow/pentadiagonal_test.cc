// Unit tests of the four-wide pentadiagonal solves against dense solves of each system.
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

// Interleaves four random systems (lane l of row i at 4i + l).
struct Bands4 {
  std::vector<double> a, b, c, d, e, r;
  Bands lane(int l) const {
    const int n = static_cast<int>(c.size()) / 4;
    Bands s;
    for (int i = 0; i < n; ++i) {
      s.a.push_back(a[4 * i + l]);
      s.b.push_back(b[4 * i + l]);
      s.c.push_back(c[4 * i + l]);
      s.d.push_back(d[4 * i + l]);
      s.e.push_back(e[4 * i + l]);
      s.r.push_back(r[4 * i + l]);
    }
    return s;
  }
};

Bands4 random_bands4(int n, std::mt19937& rng) {
  Bands4 s;
  for (int l = 0; l < 4; ++l) {
    const Bands one = random_bands(n, rng);
    for (auto* v : {&s.a, &s.b, &s.c, &s.d, &s.e, &s.r}) v->resize(4 * n);
    for (int i = 0; i < n; ++i) {
      s.a[4 * i + l] = one.a[i];
      s.b[4 * i + l] = one.b[i];
      s.c[4 * i + l] = one.c[i];
      s.d[4 * i + l] = one.d[i];
      s.e[4 * i + l] = one.e[i];
      s.r[4 * i + l] = one.r[i];
    }
  }
  return s;
}

void expect_matches_dense(const Bands4& original, const std::vector<double>& x, bool periodic) {
  const int n = static_cast<int>(x.size()) / 4;
  for (int l = 0; l < 4; ++l) {
    const Bands s = original.lane(l);
    const Eigen::VectorXd rhs = Eigen::Map<const Eigen::VectorXd>(s.r.data(), n);
    const Eigen::VectorXd ref = dense(s, periodic).partialPivLu().solve(rhs);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(x[4 * i + l], ref[i], 1e-12) << "n " << n << " lane " << l;
  }
}

TEST(Pentadiagonal, MatchesDenseSolve) {
  std::mt19937 rng(7);
  for (int n : {1, 2, 3, 5, 17, 51}) {
    const Bands4 s = random_bands4(n, rng);
    Bands4 w = s;
    solve_pentadiagonal4(n, w.a.data(), w.b.data(), w.c.data(), w.d.data(), w.e.data(), w.r.data());
    expect_matches_dense(s, w.r, false);
  }
}

TEST(Pentadiagonal, PeriodicMatchesDenseSolve) {
  std::mt19937 rng(8);
  for (int n : {6, 7, 20, 148}) {
    const Bands4 s = random_bands4(n, rng);
    std::vector<double> x = s.r;
    PeriodicPentadiagonal4 solver(n);
    solver.solve(s.a.data(), s.b.data(), s.c.data(), s.d.data(), s.e.data(), x.data());
    expect_matches_dense(s, x, true);
  }
}

}  // namespace
}  // namespace aeroel::flow
