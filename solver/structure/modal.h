// Small-amplitude natural frequencies of a BeamModel about a configuration p: the
// eigenvalues of M^-1 K_T(p) on the free DOFs. DOFs without mass (rotations when rhoI = 0,
// as in Euler-Bernoulli theory) are condensed out exactly first:
//   K_c = K_mm - K_mz K_zz^-1 K_zm.
#pragma once

#include <vector>

#include "solver/structure/beam_model.h"

namespace aeroel::structure {

// Angular frequencies (rad per time unit), ascending; rigid-body modes give ~0.
std::vector<double> natural_frequencies(const BeamModel& model, const Eigen::VectorXd& p);

}  // namespace aeroel::structure
