// The coupled typical section against the flow alone: pitch-plunge-u4 (M = 0.5, released
// from 5 deg) for 10 uncoupled pitch periods on the default grid, then the same number of
// flow steps of a prescribed pitch with the same time step and sub-iterations. Prints the
// wall times and the cost of a coupled step relative to a flow step (budget 1.1).
//   bench_aeroelastic [--search RUNS.csv]   also time the flutter search over U* in [4, 8] at
//                                           M = 0.5, writing its runs for plot_flutter.py
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <vector>

#include "solver/aeroelastic/flutter_search.h"
#include "solver/flow/unsteady.h"
#include "solver/grid/ogrid.h"

int main(int argc, char** argv) {
  using namespace aeroel;
  using clock = std::chrono::steady_clock;
  const bool search = argc > 2 && std::strcmp(argv[1], "--search") == 0;
  const grid::StructuredGrid g = grid::make_ogrid(grid::naca4("0012"), {});
  structure::TypicalSection section;
  section.mach = 0.5;
  section.u_star = 4.0;
  structure::SectionState initial;
  initial.q[1] = 5.0 * std::numbers::pi / 180.0;
  const aeroelastic::SectionFlowSettings settings;

  auto start = clock::now(), released = start;
  const aeroelastic::SectionFlowResult coupled = aeroelastic::simulate_section_flow(
      g, 1.4, section, initial, {}, settings, {},
      [&](const aeroelastic::SectionFlowSample& s) {
        if (s.step == 0) released = clock::now();
      });
  const double coupled_s = std::chrono::duration<double>(clock::now() - released).count();
  const int steps = static_cast<int>(coupled.samples.size()) - 1;

  // Cost of a step, coupled against the flow alone with the same dt and sub-iterations (a
  // prescribed pitch of 1 deg at the coupled run's frequency): two pitch periods of each,
  // alternated three times, medians (the machine's load drifts between runs).
  flow::Motion m;
  m.alpha_mean_rad = 5.0 * std::numbers::pi / 180.0;
  m.alpha_amplitude_rad = 1.0 * std::numbers::pi / 180.0;
  m.reduced_frequency = coupled.response.frequency / (2.0 * section.mach);
  flow::UnsteadySettings u;
  u.subiterations = settings.subiterations;
  u.pseudo_dt_ref = settings.pseudo_dt_ref;
  const double period = 2.0 * std::numbers::pi / m.angular_frequency(section.mach);
  u.steps_per_cycle = static_cast<int>(std::lround(period / coupled.dt));
  u.cycles = 1;
  aeroelastic::SectionFlowSettings short_run = settings;
  short_run.periods = 2.0;
  std::vector<double> per_coupled, per_flow;
  for (int rep = 0; rep < 3; ++rep) {
    auto t0 = clock::now(), t1 = t0;
    const auto c = aeroelastic::simulate_section_flow(
        g, 1.4, section, initial, {}, short_run, {},
        [&](const aeroelastic::SectionFlowSample& s) {
          if (s.step == 0) t1 = clock::now();
        });
    per_coupled.push_back(std::chrono::duration<double>(clock::now() - t1).count() /
                          (c.samples.size() - 1));
    auto f0 = clock::now(), f1 = f0;
    const auto a = flow::simulate_motion(
        g, section.mach, 1.4, m, {}, u, {},
        [&](const flow::UnsteadySample& s, const flow::EulerSolver&, const flow::FlowState&) {
          if (s.step == 0) f1 = clock::now();
        });
    per_flow.push_back(std::chrono::duration<double>(clock::now() - f1).count() /
                       (a.samples.size() - 1));
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double pc = median(per_coupled), pf = median(per_flow);
  std::printf("pitch-plunge-u4, %d x %d grid, %d sub-iterations: %d coupled steps (10 pitch "
              "periods) in %.1f s (%s, sigma %.5f)\n",
              g.nj, g.nk, settings.subiterations, steps, coupled_s,
              coupled.response.classification.c_str(), coupled.response.growth_rate);
  std::printf("per step, median of 3 alternated runs of 2 periods: coupled %.4f s, flow alone "
              "%.4f s (%d steps per run)\n", pc, pf, u.steps_per_cycle);
  std::printf("coupled / flow step: %.3f (budget 1.1)\n", pc / pf);
  if (search) {
    const auto t0 = clock::now();
    std::FILE* csv = std::fopen(argv[2], "w");
    if (!csv) {
      std::perror(argv[2]);
      return 2;
    }
    std::fprintf(csv, "mach,u_star,growth_rate,frequency,classification,hit_alpha_limit,steps\n");
    const aeroelastic::FlutterSearchResult r = aeroelastic::flutter_search(
        g, 1.4, section, initial, {}, settings, {}, {}, [&](const aeroelastic::FlutterRun& run) {
          std::fprintf(csv, "%.2f,%.6f,%.6e,%.6e,%s,%d,%d\n", section.mach, run.u_star,
                       run.response.growth_rate, run.response.frequency,
                       run.response.classification.c_str(), run.response.hit_alpha_limit ? 1 : 0,
                       run.steps);
          std::fflush(csv);
        });
    std::fclose(csv);
    std::printf("flutter search U* in [4, 8] at M = 0.5: U* %.4f, frequency %.5f, %zu runs, "
                "%.0f s\n", r.flutter_u_star, r.flutter_frequency, r.runs.size(),
                std::chrono::duration<double>(clock::now() - t0).count());
  }
  return 0;
}
