// Benchmark of the structural integrators on the presets of notes sec. 7: wall time per
// run (median of several) and steps per second, for ICEC and the trapezoidal rule.
//
//   build/bench/bench_structure [runs]     (default 7 runs per case)
//
// Exits 1 if cantilever-gravity with ICEC (2000 steps) takes 0.2 s or more, the budget of
// the foundation issue, so that ctest's "benchmark" label can hold the figure.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "api/case.h"
#include "api/presets.h"

namespace {

using aeroel::api::Json;

struct Timing {
  double median_s;
  long steps;
};

Timing time_preset(const std::string& name, const std::string& integrator, int runs) {
  Json doc = aeroel::api::preset(name).value();
  doc["integrator"] = integrator;
  const aeroel::api::Case c = aeroel::api::parse_case(doc).value();
  const auto& sc = std::get<aeroel::api::StructureCase>(c.body);
  std::vector<double> times;
  long steps = 0;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      steps = aeroel::structure::simulate(sc.model, sc.initial, sc.options, {}).step;
    } catch (const aeroel::SolverError& e) {
      steps = e.step() - 1;  // the trapezoidal rule may fail on flying-beam; time what ran
    }
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  return {times[times.size() / 2], steps};
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  std::printf("%-20s %-12s %8s %12s %14s\n", "preset", "integrator", "steps", "median_s",
              "steps_per_s");
  double cantilever_icec_s = 0.0;
  for (const char* name : {"cantilever-gravity", "free-chain", "flying-beam"}) {
    for (const char* integrator : {"icec", "trapezoidal"}) {
      const Timing t = time_preset(name, integrator, runs);
      std::printf("%-20s %-12s %8ld %12.5f %14.0f\n", name, integrator, t.steps, t.median_s,
                  t.steps / t.median_s);
      if (std::string(name) == "cantilever-gravity" && std::string(integrator) == "icec") {
        cantilever_icec_s = t.median_s;
      }
    }
  }
  const bool ok = cantilever_icec_s < 0.2;
  std::printf("cantilever-gravity, icec: %.4f s (budget 0.2 s): %s\n", cantilever_icec_s,
              ok ? "ok" : "OVER BUDGET");
  return ok ? 0 : 1;
}
