#include "solver/structure/static_solver.h"

#include <cmath>
#include <cstdio>

#include <Eigen/LU>

namespace aeroel::structure {

StaticResult solve_static(const BeamModel& model, const StaticOptions& options) {
  const int n = model.dofs();
  const Eigen::VectorXd free = free_dofs(model);
  const Eigen::VectorXd load = applied_loads(model, options.t_load) + gravity_loads(model);
  StaticResult result;
  result.p = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd f_i(n), r(n);
  Eigen::MatrixXd K(n, n);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(n);
  for (int inc = 1; inc <= options.load_steps; ++inc) {
    const double lambda = static_cast<double>(inc) / options.load_steps;
    StepReport report;
    for (int it = 0;; ++it) {
      internal_force(model, result.p, f_i, &K);
      r = (f_i - lambda * load).cwiseProduct(free);
      const double scale = std::max(f_i.cwiseProduct(free).lpNorm<Eigen::Infinity>(),
                                    lambda * load.cwiseProduct(free).lpNorm<Eigen::Infinity>());
      const double r_norm = r.lpNorm<Eigen::Infinity>();
      report.residual = scale > 0.0 ? r_norm / scale : r_norm;
      if (!std::isfinite(report.residual)) {
        throw SolverError(inc, lambda, "non-finite residual in the static Newton iterations");
      }
      if (r_norm <= options.newton.tolerance * scale) break;
      if (it == options.newton.max_iterations) {
        char msg[200];
        std::snprintf(msg, sizeof msg,
                      "static Newton did not converge at load factor %.4g: relative residual "
                      "%.3e after %d iterations (tolerance %.1e)",
                      lambda, report.residual, it, options.newton.tolerance);
        throw SolverError(inc, lambda, msg);
      }
      for (int i = 0; i < n; ++i) {
        if (free[i] != 0.0) continue;
        K.row(i).setZero();
        K.col(i).setZero();
        K(i, i) = 1.0;
      }
      lu.compute(K);
      result.p -= lu.solve(r);
      report.iterations = it + 1;
    }
    result.increments.push_back(report);
  }
  return result;
}

}  // namespace aeroel::structure
