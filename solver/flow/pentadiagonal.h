// Scalar pentadiagonal solves for the diagonal ADI factors of eq. (16): each row i reads
//   a_i x_{i-2} + b_i x_{i-1} + c_i x_i + d_i x_{i+1} + e_i x_{i+2} = r_i.
// Gaussian elimination without pivoting: the implicit operators are diagonally dominant
// enough in practice (ARC2D does the same).
#pragma once

#include <vector>

namespace aeroel::flow {

// Non-periodic: coefficients reaching outside 0..n-1 are ignored. Overwrites c, d, e, r;
// the solution is returned in r. n >= 1.
void solve_pentadiagonal(int n, const double* a, const double* b, double* c, double* d,
                         double* e, double* r);

// Periodic in i (indices taken modulo n), n >= 6, by the Schur complement of the last two
// unknowns: one banded factorization with three right-hand sides and a 2x2 solve.
class PeriodicPentadiagonal {
 public:
  explicit PeriodicPentadiagonal(int n);
  // Solution returned in r; a..e are left unchanged.
  void solve(const double* a, const double* b, const double* c, const double* d,
             const double* e, double* r);

 private:
  int n_;
  std::vector<double> c_, d_, e_, y_, w1_, w2_;
};

}  // namespace aeroel::flow
