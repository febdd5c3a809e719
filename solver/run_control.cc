#include "solver/run_control.h"

#include <cmath>
#include <cstdio>

namespace aeroel {

namespace {
std::string format_failure(long step, double time, const std::string& what) {
  char prefix[96];
  if (std::isfinite(time)) {
    std::snprintf(prefix, sizeof prefix, "step %ld (t = %.6g): ", step, time);
  } else {
    std::snprintf(prefix, sizeof prefix, "iteration %ld: ", step);
  }
  return prefix + what;
}
}  // namespace

SolverError::SolverError(long step, double time, const std::string& what)
    : std::runtime_error(format_failure(step, time, what)), step_(step), time_(time), reason_(what) {}

}  // namespace aeroel
