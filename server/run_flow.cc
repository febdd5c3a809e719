#include "server/run_flow.h"

#include <chrono>
#include <cstdio>

#include "api/flow_results.h"

namespace aeroel::server {

namespace {

std::string series_row(const flow::IterationRecord& r) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%d,%.10g,%.10g,%.10g,%.10g\n", r.iteration, r.residual,
                r.coefficients.cl, r.coefficients.cd, r.coefficients.cm);
  return buffer;
}

}  // namespace

RunOutcome run_flow(const api::FlowCase& c, RunSink& sink) {
  sink.begin(c.filled, "iteration,residual,cl,cd,cm\n");
  const auto start = std::chrono::steady_clock::now();
  const auto wall_time_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const grid::StructuredGrid g = grid::make_ogrid(c.airfoil(), c.grid);
  flow::EulerSolver solver(g, c.conditions, c.settings);
  flow::FlowState state = solver.freestream_state();
  RunOutcome outcome;
  flow::SteadyResult result;
  size_t streamed = 0;
  const auto stream = [&](const flow::SteadyResult& r) {
    for (; streamed < r.history.size(); ++streamed) {
      const flow::IterationRecord& rec = r.history[streamed];
      sink.sample(rec.iteration, rec.iteration, series_row(rec));
    }
  };
  try {
    result = solver.solve(state, [&](const Progress& p) {
      outcome.steps = p.step;
      return sink.progress(p);
    }, [&](const flow::SteadyResult& partial) { stream(partial); });
  } catch (const SolverError& e) {
    outcome.status = RunStatus::Failed;
    outcome.error = describe(e);
    outcome.steps = e.step() - 1;
    outcome.summary = {{"kind", "flow"}, {"name", c.name}, {"status", "failed"},
                       {"error", outcome.error}, {"iterations", outcome.steps},
                       {"wall_time_s", wall_time_s()}};
    return outcome;
  } catch (const Cancelled& e) {
    outcome.status = RunStatus::Cancelled;
    outcome.steps = e.step();
    outcome.summary = {{"kind", "flow"}, {"name", c.name}, {"status", "cancelled"},
                       {"iterations", outcome.steps}, {"wall_time_s", wall_time_s()}};
    return outcome;
  }
  stream(result);
  sink.file("surface.csv", "text/csv", api::surface_csv(g, solver.surface_cp(state)));
  sink.file("grid.vts", "application/xml", api::grid_vts(g));
  sink.file("flow.vts", "application/xml", api::flow_vts(g, state, c.conditions));
  outcome.steps = result.iterations;
  outcome.summary = api::flow_summary(c, result, wall_time_s());
  return outcome;
}

}  // namespace aeroel::server
