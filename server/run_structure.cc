#include "server/run_structure.h"

#include <chrono>
#include <cstdio>
#include <string>

#include "api/json_text.h"
#include "api/structure_results.h"
#include "server/output_files.h"
#include "server/progress.h"

namespace aeroel::server {

namespace {

std::string format_g(double x, const char* format = "%.6g") {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

// Clears what a previous run into the same directory left, so that a stale summary can
// never be read as this run's.
void prepare_directory(const std::filesystem::path& dir, const api::Json& filled) {
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "summary.json");
  write_file_atomically(dir / "case.json", api::pretty_json(filled));
}

void write_summary(const std::filesystem::path& dir, const api::Json& summary) {
  write_file_atomically(dir / "summary.json", api::pretty_json(summary));
}

void print_headline(std::ostream& out, const std::filesystem::path& dir, const api::Json& s) {
  const api::Json& rel = s["energy"]["max_rel_error"];
  out << "results in " << dir.string() << ": case.json, summary.json, series.csv\n"
      << "steps " << s["steps"].get<long>() << ", wall time "
      << format_g(s["wall_time_s"].get<double>(), "%.3g") << " s, max relative energy error "
      << (rel.is_number() ? format_g(rel.get<double>(), "%.3g") : std::string("n/a")) << "\n";
}

}  // namespace

int run_structure(const api::StructureCase& c, const std::filesystem::path& dir,
                  RunContext& context) {
  prepare_directory(dir, c.filled);
  StreamedFile series(dir / "series.csv");
  api::StructureResults results(c);
  series.append(results.csv_header());
  ProgressReporter progress(context.err, context.err_is_terminal);

  const auto start = std::chrono::steady_clock::now();
  const auto wall_time_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  try {
    structure::simulate(
        c.model, c.initial, c.options,
        [&](const structure::BeamSample& sample) { series.append(results.add(sample)); },
        [&](const Progress& p) {
          progress.report(p);
          return !(context.stop_requested && context.stop_requested());
        });
  } catch (const SolverError& e) {
    progress.finish();
    series.close();
    write_summary(dir, results.failed_summary(wall_time_s(), e));
    context.err << "solver failure at step " << e.step() << " (t = " << format_g(e.time())
                << " s): " << e.reason() << "\n"
                << "partial results in " << dir.string() << "\n";
    return kExitSolver;
  } catch (const Cancelled& e) {
    progress.finish();
    series.close();
    write_summary(dir, results.cancelled_summary(wall_time_s(), e.step()));
    context.err << "cancelled after step " << e.step() << "; partial results in "
                << dir.string() << "\n";
    return kExitCancelled;
  }
  progress.finish();
  series.close();
  const api::Json summary = results.summary(wall_time_s());
  write_summary(dir, summary);
  print_headline(context.out, dir, summary);
  return kExitOk;
}

}  // namespace aeroel::server
