// The static aeroelastic equilibrium of the fixed flexible presets on regenerated grids
// (solver/aeroelastic/static_flexible.h), and the same settled shape as each coupling method
// shows it to the flow on the fixed grid: how far each method's view of the deformation moves
// the skin (flexible issue, acceptance 7; docs/flexible-airfoil.md).
//   static_flexible [PRESET ...]   (default flexible-fixed-a0 flexible-fixed-a5)
// About 10 s for a0; a5 runs its 30 passes (~3 min): its steady flow at M 0.8 and 5 deg
// does not converge, and the passes wander with its shock, so their last ten give the
// reference as a mean and a range.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "api/case.h"
#include "api/flexible_case.h"
#include "api/presets.h"

namespace {

using namespace aeroel;

int run(const std::string& name) {
  const auto preset = api::preset(name);
  if (!preset.ok()) {
    std::fprintf(stderr, "no preset %s\n", name.c_str());
    return 2;
  }
  const api::FlexibleCase c =
      std::get<api::FlexibleCase>(api::parse_case(preset.value()).value().body);
  const structure::FlexibleAirfoil skin = api::make_skin(c);
  const aeroelastic::StaticFlexibleSettings settings = api::static_flexible_settings(c);
  const double L = settings.scales.length;
  std::printf("%s: M %.3f, alpha %.2f deg, grid %d x %d, skin %zu elements\n", name.c_str(),
              c.mach, (c.alpha_flow_rad + c.alpha0_rad) * 57.29577951308232, c.grid.nj,
              c.grid.nk, skin.skin_elements.size());
  int pass = 0;
  const aeroelastic::StaticFlexibleResult r = aeroelastic::static_flexible_equilibrium(
      skin, c.airfoil(), structure::rigid_body_state(skin, -c.alpha0_rad, {0.0, 0.0}), settings,
      [&](const aeroelastic::StaticFlexiblePass& p) {
        std::printf("  pass %2d: flow %d iterations (%.1f orders), C_l %.5f; mean outward "
                    "deflection upper %+.6f c, lower %+.6f c\n",
                    ++pass, p.flow.iterations, p.flow.residual_drop_orders,
                    p.flow.coefficients.cl, p.deflection.upper / L, p.deflection.lower / L);
        std::fflush(stdout);
      });
  structure::SurfaceDeflection ref = r.passes.back().deflection;
  if (r.converged) {
    std::printf("%s: converged in %zu passes: upper %+.6f c, lower %+.6f c\n", name.c_str(),
                r.passes.size(), ref.upper / L, ref.lower / L);
  } else {
    const int n = static_cast<int>(r.passes.size()), from = std::max(0, n - 10);
    double up_lo = 1e300, up_hi = -1e300, lo_lo = 1e300, lo_hi = -1e300;
    ref = {0.0, 0.0};
    for (int i = from; i < n; ++i) {
      const auto& d = r.passes[i].deflection;
      ref.upper += d.upper / (n - from);
      ref.lower += d.lower / (n - from);
      up_lo = std::min(up_lo, d.upper);
      up_hi = std::max(up_hi, d.upper);
      lo_lo = std::min(lo_lo, d.lower);
      lo_hi = std::max(lo_hi, d.lower);
    }
    std::printf("%s: not converged in %d passes; the last %d: upper %+.6f c (%+.6f to %+.6f), "
                "lower %+.6f c (%+.6f to %+.6f)\n",
                name.c_str(), n, n - from, ref.upper / L, up_lo / L, up_hi / L, ref.lower / L,
                lo_lo / L, lo_hi / L);
  }
  const grid::StructuredGrid g = grid::make_ogrid(c.airfoil(), c.grid);
  for (const bool integrated : {true, false}) {
    const aeroelastic::CouplingView v =
        aeroelastic::coupling_view(skin, g, r.state, settings, integrated);
    const structure::SurfaceDeflection d = structure::mean_normal_deflection(
        skin, aeroelastic::static_equilibrium(skin, r.state, v.loads));
    std::printf("  the last shape as the %-10s method shows it (fixed grid, %.1f orders): "
                "C_l %.5f; equilibrium under its loads: upper %+.6f c (%+.1f%%), lower %+.6f c "
                "(%+.1f%%)\n",
                integrated ? "integrated" : "original", v.flow.residual_drop_orders,
                v.flow.coefficients.cl, d.upper / L, 100.0 * (d.upper / ref.upper - 1.0),
                d.lower / L, 100.0 * (d.lower / ref.lower - 1.0));
  }
  return r.converged ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) names.push_back(argv[i]);
  if (names.empty()) names = {"flexible-fixed-a0", "flexible-fixed-a5"};
  int status = 0;
  for (const std::string& n : names) status = std::max(status, run(n));
  return status;
}
