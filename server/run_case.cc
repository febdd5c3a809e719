#include "server/run_case.h"

#include <cstdio>
#include <optional>
#include <string>

#include "api/json_text.h"
#include "server/output_files.h"
#include "server/progress.h"
#include "server/runner.h"

namespace aeroel::server {

namespace {

std::string format_g(double x, const char* format = "%.6g") {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

// The command line's sink: case.json, series.csv (streamed), progress on stderr.
class DirectorySink : public RunSink {
 public:
  DirectorySink(const std::filesystem::path& dir, RunContext& context, std::string_view time_unit)
      : dir_(dir), context_(context), progress_(context.err, context.err_is_terminal, time_unit) {}

  void begin(const api::Json& filled, const std::string& header) override {
    // Clears what a previous run into the same directory left, so that a stale summary can
    // never be read as this run's.
    std::filesystem::create_directories(dir_);
    std::filesystem::remove(dir_ / "summary.json");
    write_file_atomically(dir_ / "case.json", api::pretty_json(filled));
    series_.emplace(dir_ / "series.csv");
    series_->append(header);
  }
  void sample(long, double, const std::string& row) override { series_->append(row); }
  void file(const std::string& name, const std::string&, const std::string& content) override {
    write_file_atomically(dir_ / name, content);
    files_.push_back(name);
  }
  const std::vector<std::string>& files() const { return files_; }
  bool progress(const Progress& p) override {
    progress_.report(p);
    return !(context_.stop_requested && context_.stop_requested());
  }

  void end(const api::Json& summary) {
    progress_.finish();
    if (series_) series_->close();
    write_file_atomically(dir_ / "summary.json", api::pretty_json(summary));
  }

 private:
  std::filesystem::path dir_;
  RunContext& context_;
  ProgressReporter progress_;
  std::optional<StreamedFile> series_;
  std::vector<std::string> files_;
};

void print_headline(std::ostream& out, const std::filesystem::path& dir, const api::Json& s,
                    const std::vector<std::string>& files) {
  out << "results in " << dir.string() << ": case.json, summary.json, series.csv";
  for (const std::string& f : files) out << ", " << f;
  out << "\n";
  if (s["kind"] == "flow" && s.contains("motion")) {
    out << "steps " << s["steps"].get<long>() << " (t = " << format_g(s["t_end"].get<double>())
        << " c/a_inf), steady start " << s["steady_start"]["iterations"].get<long>()
        << " iterations, wall time " << format_g(s["wall_time_s"].get<double>(), "%.3g") << " s\n";
    if (s["cl_mean"].is_number()) {
      for (const char* c : {"cl", "cm"}) {
        const std::string key(c);
        out << (key == "cl" ? "last cycle: C_l " : "            C_m ")
            << format_g(s[key + "_mean"].get<double>(), "%.5f") << " + "
            << format_g(s[key + "_amplitude"].get<double>(), "%.5f") << " sin(varpi t "
            << format_g(s[key + "_phase_deg"].get<double>(), "%+.2f") << " deg)\n";
      }
    } else {
      const api::Json& f = s["final"];
      out << "final: C_l " << format_g(f["cl"].get<double>(), "%.5f") << ", C_d "
          << format_g(f["cd"].get<double>(), "%.5f") << ", C_m "
          << format_g(f["cm"].get<double>(), "%.5f") << "\n";
    }
    return;
  }
  if (s["kind"] == "flow") {
    out << "iterations " << s["iterations"].get<long>() << ", residual drop "
        << format_g(s["residual_drop_orders"].get<double>(), "%.3g") << " orders, wall time "
        << format_g(s["wall_time_s"].get<double>(), "%.3g") << " s: C_l "
        << format_g(s["cl"].get<double>(), "%.5f") << ", C_d "
        << format_g(s["cd"].get<double>(), "%.5f") << ", C_m "
        << format_g(s["cm"].get<double>(), "%.5f") << "\n";
    if (!s["converged"].get<bool>()) {
      out << "not converged: the iteration cap numerics.max_iterations was reached first\n";
    }
    return;
  }
  if (s["kind"] == "aeroelastic") {
    out << "steps " << s["steps"].get<long>() << " (dt = " << format_g(s["dt"].get<double>())
        << " c/a_inf), wall time " << format_g(s["wall_time_s"].get<double>(), "%.3g")
        << " s: " << s["classification"].get<std::string>() << ", sigma "
        << format_g(s["growth_rate"].get<double>(), "%.4g") << ", frequency "
        << format_g(s["frequency"].get<double>(), "%.4g") << " rad per c/a_inf\n";
    return;
  }
  if (s["kind"] == "flexible") {
    out << s["structure_type"].get<std::string>() << " airfoil";
    if (s["method"].is_string()) out << " (" << s["method"].get<std::string>() << " method)";
    out << ", U* " << format_g(s["u_star"].get<double>(), "%.4g") << ", steps "
        << s["steps"].get<long>() << ", wall time "
        << format_g(s["wall_time_s"].get<double>(), "%.3g") << " s: "
        << s["classification"].get<std::string>() << ", sigma "
        << format_g(s["growth_rate"].get<double>(), "%.4g") << " per c/a_inf";
    if (s["lco_amplitude_deg"].is_number()) {
      out << ", LCO amplitude " << format_g(s["lco_amplitude_deg"].get<double>(), "%.3g") << " deg";
    }
    out << "\n";
    if (s.contains("deflection")) {
      out << "mean outward skin deflection at the end: upper "
          << format_g(s["deflection"]["upper_final"].get<double>(), "%.3g") << ", lower "
          << format_g(s["deflection"]["lower_final"].get<double>(), "%.3g") << " chords\n";
    }
    return;
  }
  if (s["kind"] == "flutter_search") {
    out << s["runs"].size() << " runs, wall time "
        << format_g(s["wall_time_s"].get<double>(), "%.3g") << " s: ";
    if (s["found"].get<bool>()) {
      out << "flutter at U* " << format_g(s["flutter_u_star"].get<double>(), "%.5g")
          << ", frequency " << format_g(s["flutter_frequency"].get<double>(), "%.4g")
          << " rad per c/a_inf\n";
    } else {
      out << "no flutter speed: " << s["reason"].get<std::string>() << "\n";
    }
    return;
  }
  const api::Json& rel = s["energy"]["max_rel_error"];
  out << "steps " << s["steps"].get<long>() << ", wall time "
      << format_g(s["wall_time_s"].get<double>(), "%.3g") << " s, max relative energy error "
      << (rel.is_number() ? format_g(rel.get<double>(), "%.3g") : std::string("n/a")) << "\n";
}

}  // namespace

int run_case(const api::Case& c, const std::filesystem::path& dir, RunContext& context) {
  DirectorySink sink(dir, context, c.time_unit());
  const RunOutcome outcome = run(c, sink);
  sink.end(outcome.summary);
  switch (outcome.status) {
    case RunStatus::Failed:
      context.err << outcome.error << "\npartial results in " << dir.string() << "\n";
      return kExitSolver;
    case RunStatus::Cancelled:
      context.err << "cancelled after step " << outcome.steps << "; partial results in "
                  << dir.string() << "\n";
      return kExitCancelled;
    case RunStatus::Succeeded:
      break;
  }
  print_headline(context.out, dir, outcome.summary, sink.files());
  return kExitOk;
}

}  // namespace aeroel::server
