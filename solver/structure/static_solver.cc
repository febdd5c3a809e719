#include "solver/structure/static_solver.h"

namespace aeroel::structure {

StaticResult solve_static(const BeamModel& model, const StaticOptions& options) {
  const Eigen::VectorXd free = free_dofs(model);
  const Eigen::VectorXd load = applied_loads(model, options.t_load) + gravity_loads(model);
  const double extent = model_extent(model);
  StaticResult result;
  result.p = Eigen::VectorXd::Zero(model.dofs());
  Eigen::VectorXd f_i;
  for (int inc = 1; inc <= options.load_steps; ++inc) {
    const double lambda = static_cast<double>(inc) / options.load_steps;
    result.increments.push_back(newton_solve(
        result.p, free, extent, options.newton, inc, lambda, "static Newton",
        [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& K, double& scale) {
          internal_force(model, p, f_i, &K);
          r = f_i - lambda * load;
          scale = std::max(f_i.cwiseProduct(free).lpNorm<Eigen::Infinity>(),
                           lambda * load.cwiseProduct(free).lpNorm<Eigen::Infinity>());
        }));
  }
  return result;
}

}  // namespace aeroel::structure
