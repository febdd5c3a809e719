// Results of a structure run: one CSV row per BeamSample and a summary as JSON.
//
// Columns (all SI): step, t_s, the energies in J (kinetic, strain, gravity potential,
// their total, the work of the nodal loads, and the energy error
// total(t) - total(0) - external_work(t), which ICEC keeps at the Newton tolerance), the
// angular momentum about the origin, the Newton iterations of the step, then the current
// position and rotation x_n = X + u, y_n = Y + v, theta_n of every node.
//
// No file I/O: rows come back as text as the samples arrive, so the caller can stream them
// to disk and keep what was computed when a run fails.
#pragma once

#include <optional>
#include <string>

#include "api/errors.h"
#include "api/structure_case.h"
#include "solver/run_control.h"

namespace aeroel::api {

class StructureResults {
 public:
  // `c` must outlive the results.
  explicit StructureResults(const StructureCase& c);

  // The header row, with its newline.
  std::string csv_header() const;
  // Records a sample; returns its CSV row, with its newline.
  std::string add(const structure::BeamSample& sample);

  long samples() const { return samples_; }

  // summary.json of a run that reached t_end; wall_time_s is measured by the caller.
  Json summary(double wall_time_s) const;
  // The same for a run that stopped, with "status" and the "error".
  Json failed_summary(double wall_time_s, const SolverError& error) const;
  Json cancelled_summary(double wall_time_s, long steps_completed) const;

 private:
  Json summary_with(std::string_view status, long steps, double wall_time_s, Json error) const;
  Json energy_summary() const;
  Json angular_momentum_summary() const;

  const StructureCase& case_;
  bool track_angular_momentum_;  // free body without gravity: L is conserved
  double angular_momentum_after_s_;

  long samples_ = 0;
  long last_step_ = 0;
  double initial_total_J_ = 0.0;
  double final_total_J_ = 0.0;
  double final_external_work_J_ = 0.0;
  double scale_J_ = 0.0;
  double max_abs_error_J_ = 0.0;
  std::optional<double> reference_L_;
  double max_L_drift_ = 0.0;
  int max_iterations_ = 0;
  long iterations_sum_ = 0;
  long stepped_samples_ = 0;
  Json final_nodes_ = Json::array();
};

}  // namespace aeroel::api
