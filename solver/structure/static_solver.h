// Large-deflection statics of a BeamModel: f_i(p) = lambda (f_e(t_load) + f_gravity), with
// the load factor lambda raised in equal increments to 1 and full Newton on the tangent
// K_T (eq. 35) at each increment.
#pragma once

#include "solver/structure/integrators.h"

namespace aeroel::structure {

struct StaticOptions {
  int load_steps = 10;
  double t_load = 0.0;  // time at which the nodal loads are taken
  NewtonOptions newton;
};

struct StaticResult {
  Eigen::VectorXd p;
  std::vector<StepReport> increments;
};

// Throws SolverError (step = load increment, "time" = load factor) if Newton fails.
StaticResult solve_static(const BeamModel& model, const StaticOptions& options);

}  // namespace aeroel::structure
