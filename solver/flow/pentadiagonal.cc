#include "solver/flow/pentadiagonal.h"

namespace aeroel::flow {

namespace {

// Elimination and back substitution of the banded rows 0..m-1 of four interleaved systems,
// for R right-hand sides (the Schur complement needs three). The diagonal is left holding
// its reciprocal.
template <int R>
void banded_solve4(int m, const double* a, const double* b, double* c, double* d, double* e,
                   double* const (&rhs)[R]) {
  for (int i = 0; i < m; ++i) {
    for (int l = 0; l < 4; ++l) {
      const int o = 4 * i + l;
      double bi = i >= 1 ? b[o] : 0.0;
      double ci = c[o], di = d[o];
      if (i >= 2) {
        const double f = a[o] * c[o - 8];  // c holds reciprocals of finished rows
        bi -= f * d[o - 8];
        ci -= f * e[o - 8];
        for (int r = 0; r < R; ++r) rhs[r][o] -= f * rhs[r][o - 8];
      }
      if (i >= 1) {
        const double f = bi * c[o - 4];
        ci -= f * d[o - 4];
        di -= f * e[o - 4];
        for (int r = 0; r < R; ++r) rhs[r][o] -= f * rhs[r][o - 4];
      }
      c[o] = 1.0 / ci;
      d[o] = di;
    }
  }
  for (int r = 0; r < R; ++r) {
    double* x = rhs[r];
    for (int i = m - 1; i >= 0; --i) {
      for (int l = 0; l < 4; ++l) {
        const int o = 4 * i + l;
        double v = x[o];
        if (i + 1 < m) v -= d[o] * x[o + 4];
        if (i + 2 < m) v -= e[o] * x[o + 8];
        x[o] = v * c[o];
      }
    }
  }
}

}  // namespace

void solve_pentadiagonal4(int n, const double* a, const double* b, double* c, double* d,
                          double* e, double* r) {
  double* const rhs[1] = {r};
  banded_solve4<1>(n, a, b, c, d, e, rhs);
}

PeriodicPentadiagonal4::PeriodicPentadiagonal4(int n)
    : n_(n), c_(4 * n), d_(4 * n), e_(4 * n), w1_(4 * n), w2_(4 * n) {}

void PeriodicPentadiagonal4::solve(const double* a, const double* b, const double* c,
                                   const double* d, const double* e, double* r) {
  const int n = n_, m = n - 2;
  for (int o = 0; o < 4 * m; ++o) {
    c_[o] = c[o];
    d_[o] = d[o];
    e_[o] = e[o];
    w1_[o] = 0.0;
    w2_[o] = 0.0;
  }
  for (int l = 0; l < 4; ++l) {
    // Couplings of rows 0..m-1 to x_{n-2} (w1) and x_{n-1} (w2).
    w1_[l] += a[l];
    w1_[4 * (m - 2) + l] += e[4 * (m - 2) + l];
    w1_[4 * (m - 1) + l] += d[4 * (m - 1) + l];
    w2_[l] += b[l];
    w2_[4 + l] += a[4 + l];
    w2_[4 * (m - 1) + l] += e[4 * (m - 1) + l];
  }
  double* const rhs[3] = {r, w1_.data(), w2_.data()};
  banded_solve4<3>(m, a, b, c_.data(), d_.data(), e_.data(), rhs);

  for (int l = 0; l < 4; ++l) {
    // Rows n-2 and n-1 couple back to the columns m-2, m-1, 0, 1.
    const int r0 = 4 * (n - 2) + l, r1 = 4 * (n - 1) + l;
    const int cm2 = 4 * (m - 2) + l, cm1 = 4 * (m - 1) + l, c0 = l, c1 = 4 + l;
    auto dot0 = [&](const double* v) { return a[r0] * v[cm2] + b[r0] * v[cm1] + e[r0] * v[c0]; };
    auto dot1 = [&](const double* v) { return a[r1] * v[cm1] + d[r1] * v[c0] + e[r1] * v[c1]; };
    const double s00 = c[r0] - dot0(w1_.data()), s01 = d[r0] - dot0(w2_.data());
    const double s10 = b[r1] - dot1(w1_.data()), s11 = c[r1] - dot1(w2_.data());
    const double g0 = r[r0] - dot0(r), g1 = r[r1] - dot1(r);
    const double inv_det = 1.0 / (s00 * s11 - s01 * s10);
    const double z0 = (g0 * s11 - s01 * g1) * inv_det;
    const double z1 = (s00 * g1 - s10 * g0) * inv_det;
    for (int i = 0; i < m; ++i) r[4 * i + l] -= w1_[4 * i + l] * z0 + w2_[4 * i + l] * z1;
    r[r0] = z0;
    r[r1] = z1;
  }
}

}  // namespace aeroel::flow
