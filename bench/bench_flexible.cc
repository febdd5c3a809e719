// The cost of a coupled flexible step against a rigid aeroelastic step (flexible issue,
// acceptance 8: at most 1.5): flexible-pp-u1.19 for two pitch periods (200 steps, 30
// sub-iterations) with the skin of 64 elements (ICEC, pressure loads, eq. (50) offsets and
// the GCL metrics update, the original coupling) and as the rigid typical section with the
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
  std::vector<double> flexible, rigid;
  for (int rep = 0; rep < 3; ++rep) {
    auto released = clock::now();
    const auto f = aeroelastic::simulate_flexible_flow(
        g, c.gamma, skin, structure::rigid_body_state(skin, -c.alpha0_rad, {0, 0}), c.numerics,
        api::flexible_flow_settings(c), {},
        [&](const aeroelastic::FlexibleFlowSample& s, const structure::BeamState&) {
          if (s.step == 0) released = clock::now();
        });
    flexible.push_back(std::chrono::duration<double>(clock::now() - released).count() /
                       (f.samples.size() - 1));
    structure::SectionState start;
    start.q.y() = c.alpha0_rad;
    const auto r = aeroelastic::simulate_section_flow(
        g, c.gamma, api::rigid_section(c, skin), start, c.numerics, api::rigid_settings(c, skin),
        {}, [&](const aeroelastic::SectionFlowSample& s) {
          if (s.step == 0) released = clock::now();
        });
    rigid.push_back(std::chrono::duration<double>(clock::now() - released).count() /
                    (r.samples.size() - 1));
    std::printf("run %d: flexible %.4f s per step, rigid %.4f s per step\n", rep + 1,
                flexible.back(), rigid.back());
  }
  std::sort(flexible.begin(), flexible.end());
  std::sort(rigid.begin(), rigid.end());
  const double ratio = flexible[1] / rigid[1];
  std::printf("medians: flexible step %.4f s, rigid step %.4f s: ratio %.3f (budget 1.5)\n",
              flexible[1], rigid[1], ratio);
  return ratio <= 1.5 ? 0 : 1;
}
