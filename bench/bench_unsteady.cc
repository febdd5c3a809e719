// Time-accurate Euler on a moving frame: agard-ct3 (NACA 0012, M = 0.6, alpha = 4.86 +
// 2.44 sin(varpi t) deg, k = 0.081, pivot c/4) on the default 148 x 51 grid with the default
// numerics (180 steps per cycle, 30 sub-iterations): three cycles after the steady start.
// Prints the seconds per physical step and the wall time of the three cycles.
//   bench_unsteady [--enforce]   exit 1 above the 30 s budget for three cycles
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "solver/flow/unsteady.h"
#include "solver/grid/ogrid.h"

int main(int argc, char** argv) {
  using namespace aeroel;
  const bool enforce = argc > 1 && std::strcmp(argv[1], "--enforce") == 0;
  const double deg = std::numbers::pi / 180.0;
  flow::Motion m;
  m.alpha_mean_rad = 4.86 * deg;
  m.alpha_amplitude_rad = 2.44 * deg;
  m.reduced_frequency = 0.081;
  const flow::UnsteadySettings settings;
  const grid::StructuredGrid g = grid::make_ogrid(grid::naca4("0012"), {});

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto first_step = start;
  const flow::UnsteadyResult r = flow::simulate_motion(
      g, 0.6, 1.4, m, {}, settings, {},
      [&](const flow::UnsteadySample& s, const flow::EulerSolver&, const flow::FlowState&) {
        if (s.step == 0) first_step = clock::now();
      });
  const auto end = clock::now();
  const double steady_s = std::chrono::duration<double>(first_step - start).count();
  const double cycles_s = std::chrono::duration<double>(end - first_step).count();
  const int steps = static_cast<int>(r.samples.size()) - 1;
  std::printf("agard-ct3, grid %d x %d, %d steps per cycle, %d sub-iterations\n", g.nj, g.nk,
              settings.steps_per_cycle, settings.subiterations);
  std::printf("steady start: %.2f s (%d iterations)\n", steady_s, r.initial.iterations);
  std::printf("%d cycles: %.1f s, %.4f s per physical step (budget 30 s for three cycles)\n",
              settings.cycles, cycles_s, cycles_s / steps);
  std::printf("last cycle: C_l mean %.4f, amplitude %.4f, phase %.2f deg\n", r.cl.mean,
              r.cl.amplitude, r.cl.phase_deg);
  const bool within = cycles_s <= 30.0;
  std::printf("%s\n", within ? "within budget" : "over budget");
  return enforce && !within ? 1 : 0;
}
