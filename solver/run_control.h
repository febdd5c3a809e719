// Progress reporting, cooperative cancellation and the one error type of the solver.
//
// Every long computation takes a ProgressCallback, as Ceres' IterationCallback: it is called
// after each step and returns false to ask the solver to stop (the caller then receives
// Cancelled). A numerical failure (Newton not converging, a non-finite value) throws
// SolverError naming the step, the time and what failed.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace aeroel {

struct Progress {
  long step = 0;         // steps completed
  long total_steps = 0;  // steps the run will take (0 if unknown)
  double time = 0.0;     // simulated time reached, in the run's time unit; NaN for a steady
                         // (pseudo-time) iteration, which has none
};

// Returns true to continue, false to stop the run.
using ProgressCallback = std::function<bool(const Progress&)>;

class SolverError : public std::runtime_error {
 public:
  SolverError(long step, double time, const std::string& what);
  long step() const { return step_; }
  double time() const { return time_; }
  // What failed, without the step and time prefix.
  const std::string& reason() const { return reason_; }

 private:
  long step_;
  double time_;
  std::string reason_;
};

// Thrown when a ProgressCallback asked the run to stop.
class Cancelled : public std::runtime_error {
 public:
  explicit Cancelled(long step) : std::runtime_error("cancelled"), step_(step) {}
  long step() const { return step_; }

 private:
  long step_;
};

}  // namespace aeroel
