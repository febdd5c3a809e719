#include "solver/flow/pentadiagonal.h"

namespace aeroel::flow {

namespace {

// Forward elimination and back substitution of the banded system on rows 0..m-1 for up to
// three right-hand sides at once (the Schur complement needs three).
template <int R>
void banded_solve(int m, const double* a, const double* b, double* c, double* d, double* e,
                  double* const (&rhs)[R]) {
  for (int i = 0; i < m; ++i) {
    double bi = i >= 1 ? b[i] : 0.0;
    if (i >= 2) {
      const double f = a[i] / c[i - 2];
      bi -= f * d[i - 2];
      c[i] -= f * e[i - 2];
      for (int r = 0; r < R; ++r) rhs[r][i] -= f * rhs[r][i - 2];
    }
    if (i >= 1) {
      const double f = bi / c[i - 1];
      c[i] -= f * d[i - 1];
      d[i] -= f * e[i - 1];
      for (int r = 0; r < R; ++r) rhs[r][i] -= f * rhs[r][i - 1];
    }
  }
  for (int r = 0; r < R; ++r) {
    double* x = rhs[r];
    x[m - 1] /= c[m - 1];
    if (m >= 2) x[m - 2] = (x[m - 2] - d[m - 2] * x[m - 1]) / c[m - 2];
    for (int i = m - 3; i >= 0; --i) x[i] = (x[i] - d[i] * x[i + 1] - e[i] * x[i + 2]) / c[i];
  }
}

}  // namespace

void solve_pentadiagonal(int n, const double* a, const double* b, double* c, double* d,
                         double* e, double* r) {
  if (n >= 1) d[n - 1] = 0.0;
  if (n >= 1) e[n - 1] = 0.0;
  if (n >= 2) e[n - 2] = 0.0;
  double* const rhs[1] = {r};
  banded_solve<1>(n, a, b, c, d, e, rhs);
}

PeriodicPentadiagonal::PeriodicPentadiagonal(int n)
    : n_(n), c_(n), d_(n), e_(n), y_(n), w1_(n), w2_(n) {}

void PeriodicPentadiagonal::solve(const double* a, const double* b, const double* c,
                                  const double* d, const double* e, double* r) {
  const int n = n_, m = n - 2;
  for (int i = 0; i < m; ++i) {
    c_[i] = c[i];
    d_[i] = i + 1 < m ? d[i] : 0.0;
    e_[i] = i + 2 < m ? e[i] : 0.0;
    y_[i] = r[i];
    w1_[i] = 0.0;
    w2_[i] = 0.0;
  }
  // Columns of the coupling to x_{n-2} (w1) and x_{n-1} (w2) in rows 0..m-1.
  w1_[0] += a[0];
  w1_[m - 2] += e[m - 2];
  w1_[m - 1] += d[m - 1];
  w2_[0] += b[0];
  w2_[1] += a[1];
  w2_[m - 1] += e[m - 1];
  double* const rhs[3] = {y_.data(), w1_.data(), w2_.data()};
  banded_solve<3>(m, a, b, c_.data(), d_.data(), e_.data(), rhs);

  // Rows n-2 and n-1 couple back to columns m-2, m-1, 0, 1.
  auto row_dot = [&](int row, const std::vector<double>& v) {
    return row == 0 ? a[n - 2] * v[m - 2] + b[n - 2] * v[m - 1] + e[n - 2] * v[0]
                    : a[n - 1] * v[m - 1] + d[n - 1] * v[0] + e[n - 1] * v[1];
  };
  const double s00 = c[n - 2] - row_dot(0, w1_), s01 = d[n - 2] - row_dot(0, w2_);
  const double s10 = b[n - 1] - row_dot(1, w1_), s11 = c[n - 1] - row_dot(1, w2_);
  const double g0 = r[n - 2] - row_dot(0, y_), g1 = r[n - 1] - row_dot(1, y_);
  const double det = s00 * s11 - s01 * s10;
  const double z0 = (g0 * s11 - s01 * g1) / det;
  const double z1 = (s00 * g1 - s10 * g0) / det;
  for (int i = 0; i < m; ++i) r[i] = y_[i] - w1_[i] * z0 - w2_[i] * z1;
  r[n - 2] = z0;
  r[n - 1] = z1;
}

}  // namespace aeroel::flow
