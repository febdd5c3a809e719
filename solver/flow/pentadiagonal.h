// Scalar pentadiagonal solves for the diagonal ADI factors of eq. (16), four independent
// systems at a time (one per characteristic field), interleaved so that the inner loops run
// over the four fields: row i of system l reads
//   a[4i+l] x_{i-2} + b[4i+l] x_{i-1} + c[4i+l] x_i + d[4i+l] x_{i+1} + e[4i+l] x_{i+2}
//     = r[4i+l].
// Gaussian elimination without pivoting: the implicit operators are diagonally dominant
// enough in practice (ARC2D does the same).
#pragma once

#include <vector>

namespace aeroel::flow {

// Non-periodic: coefficients reaching outside 0..n-1 are ignored. Overwrites c, d, e and r;
// the solution is returned in r. n >= 1.
void solve_pentadiagonal4(int n, const double* a, const double* b, double* c, double* d,
                          double* e, double* r);

// Periodic in i (indices modulo n), n >= 6, by the Schur complement of the last two
// unknowns: one banded elimination with three right-hand sides and a 2x2 solve per field.
class PeriodicPentadiagonal4 {
 public:
  explicit PeriodicPentadiagonal4(int n);
  // Solution returned in r; a..e are left unchanged.
  void solve(const double* a, const double* b, const double* c, const double* d,
             const double* e, double* r);

 private:
  int n_;
  std::vector<double> c_, d_, e_, w1_, w2_;
};

}  // namespace aeroel::flow
