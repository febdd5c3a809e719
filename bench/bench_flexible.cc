// The cost of a coupled flexible step against a rigid aeroelastic step (flexible issue,
// acceptance 8: at most 1.5): flexible-pp-u1.19 for two pitch periods (200 steps, 30
// sub-iterations) with the skin of 64 elements (ICEC, pressure loads, eq. (50) offsets and
// the GCL metrics update) with each coupling method (original: one frame; integrated: a frame
// per element, the cell areas following the lines) and as the rigid typical section with the
// same mass properties, springs, time step and flow; alternated three times, medians of the
// time per step from release (the steady start excluded).
//   bench_flexible
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "api/case.h"
#include "api/flexible_case.h"
#include "api/presets.h"

int main() {
  using namespace aeroel;
  using clock = std::chrono::steady_clock;
  api::FlexibleCase c =
      std::get<api::FlexibleCase>(api::parse_case(api::preset("flexible-pp-u1.19").value()).value().body);
  c.steps = 200;
  const grid::StructuredGrid g = grid::make_ogrid(c.airfoil(), c.grid);
  const structure::FlexibleAirfoil skin = api::make_skin(c);
  std::vector<double> flexible, integrated, rigid;
  auto flexible_step = [&](bool integrated_method) {
    auto released = clock::now();
    aeroelastic::FlexibleFlowSettings settings = api::flexible_flow_settings(c);
    settings.integrated = integrated_method;
    const auto f = aeroelastic::simulate_flexible_flow(
        g, c.gamma, skin, structure::rigid_body_state(skin, -c.alpha0_rad, {0, 0}), c.numerics,
        settings, {}, [&](const aeroelastic::FlexibleFlowSample& s, const structure::BeamState&) {
          if (s.step == 0) released = clock::now();
        });
    return std::chrono::duration<double>(clock::now() - released).count() /
           (f.samples.size() - 1);
  };
  for (int rep = 0; rep < 3; ++rep) {
    flexible.push_back(flexible_step(false));
    integrated.push_back(flexible_step(true));
    auto released = clock::now();
    structure::SectionState start;
    start.q.y() = c.alpha0_rad;
    const auto r = aeroelastic::simulate_section_flow(
        g, c.gamma, api::rigid_section(c, skin), start, c.numerics, api::rigid_settings(c, skin),
        {}, [&](const aeroelastic::SectionFlowSample& s) {
          if (s.step == 0) released = clock::now();
        });
    rigid.push_back(std::chrono::duration<double>(clock::now() - released).count() /
                    (r.samples.size() - 1));
    std::printf("run %d: flexible %.4f s per step (original coupling), %.4f (integrated), "
                "rigid %.4f\n", rep + 1, flexible.back(), integrated.back(), rigid.back());
  }
  std::sort(flexible.begin(), flexible.end());
  std::sort(integrated.begin(), integrated.end());
  std::sort(rigid.begin(), rigid.end());
  const double ratio = flexible[1] / rigid[1], ratio_integrated = integrated[1] / rigid[1];
  std::printf("medians: flexible step %.4f s (original coupling), %.4f s (integrated), rigid "
              "step %.4f s: ratios %.3f and %.3f (budget 1.5)\n",
              flexible[1], integrated[1], rigid[1], ratio, ratio_integrated);
  return ratio <= 1.5 && ratio_integrated <= 1.5 ? 0 : 1;
}
