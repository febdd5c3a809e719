// The flexible airfoil in the flow (flexible_flow.h) against the rigid typical section
// (section_flow.h): a skin 100 times stiffer than the paper's is a rigid airfoil, so released
// from 5 deg it must follow the typical section with the skin's own mass, static moment and
// inertia about the elastic axis, the same springs and the same flow. This checks the
// coupling end to end: the panel's frame, eq. (50) offsets (tiny here), pressure loads on the
// skin, ICEC with the held load, and the units.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/aeroelastic/flexible_flow.h"
#include "solver/aeroelastic/section_flow.h"
#include "solver/grid/ogrid.h"

namespace aeroel::aeroelastic {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Both coupling methods, against the same typical section.
void expect_stiff_skin_is_the_typical_section(bool integrated) {
  const grid::StructuredGrid g = grid::make_ogrid(grid::naca4("0012"), grid::OGridSettings{});
  // Units: chord 1, skin mass 1, omega_alpha = 1. The section: M 0.5, U* 4, mu 100,
  // omega_h / omega_alpha 0.2 (the pitch-plunge-u4 preset's flow and frequencies).
  structure::FlexibleAirfoilSettings ss;
  ss.youngs_modulus = 1e7;
  structure::FlexibleAirfoil skin = structure::make_flexible_airfoil(grid::naca4("0012"), ss);
  const double m = skin.mass, b = 0.5, omega_alpha = 1.0;
  ss.k_alpha = skin.inertia * omega_alpha * omega_alpha;
  ss.k_h = m * 0.04 * omega_alpha * omega_alpha;
  skin = structure::make_flexible_airfoil(grid::naca4("0012"), ss);
  const double mach = 0.5, u_star = 4.0, mu = 100.0;
  const double speed = u_star * b * omega_alpha, a_inf = speed / mach;
  const double rho_inf = m / (mu * std::numbers::pi * b * b);

  FlexibleFlowSettings fs;
  fs.mach = mach;
  fs.scales = FlowScales{1.0, 1.0 / a_inf};
  fs.pressure_scale = rho_inf * a_inf * a_inf;
  fs.dt = 2.0 * std::numbers::pi / omega_alpha / 100.0;  // 100 steps per pitch period
  fs.steps = 200;                                        // two periods
  // The integrated method: every line on its element's frame, the (tiny) elastic offsets in
  // eq. (50); or Lin's original: every line on the shear panel's frame, the whole (tiny)
  // deformation in eq. (50).
  fs.integrated = integrated;
  const structure::BeamState released = structure::rigid_body_state(skin, -5.0 * kDeg, {0, 0});
  const FlexibleFlowResult flex =
      simulate_flexible_flow(g, 1.4, skin, released, flow::SteadySettings{}, fs);

  structure::TypicalSection section;
  section.mach = mach;
  section.u_star = u_star;
  section.mu = mu;
  section.omega_ratio = 0.2;
  section.x_alpha = skin.static_moment / (m * b);
  section.r_alpha_sq = skin.inertia / (m * b * b);
  structure::SectionState start;
  start.q[1] = 5.0 * kDeg;
  SectionFlowSettings sfs;
  sfs.periods = 2.0;
  const SectionFlowResult rigid =
      simulate_section_flow(g, 1.4, section, start, flow::SteadySettings{}, sfs);

  ASSERT_EQ(flex.samples.size(), rigid.samples.size());
  double worst_alpha = 0.0, worst_h = 0.0, worst_energy = 0.0, energy_scale = 0.0;
  for (std::size_t n = 0; n < flex.samples.size(); ++n) {
    const FlexibleFlowSample& a = flex.samples[n];
    const SectionFlowSample& r = rigid.samples[n];
    EXPECT_NEAR(a.t * a_inf, r.t, 1e-9);  // the same instants
    worst_alpha = std::max(worst_alpha, std::abs(a.alpha_deg - r.alpha_deg));
    worst_h = std::max(worst_h, std::abs(a.h_over_c - r.h_over_c));
    const double e0 = flex.samples[0].energy;
    worst_energy = std::max(worst_energy, std::abs(a.energy - e0 - a.work));
    energy_scale = std::max(energy_scale, a.energy);
  }
  std::printf("%s method: stiff skin vs typical section (x_alpha %.4f, r_alpha^2 %.4f), two periods: "
              "max |d alpha| %.4f deg, max |d h| %.2e c; alpha at the end %.4f vs %.4f deg; "
              "skin energy change - work of the loads: %.1e of the energy\n",
              integrated ? "integrated" : "original", section.x_alpha, section.r_alpha_sq, worst_alpha, worst_h,
              flex.samples.back().alpha_deg, rigid.samples.back().alpha_deg,
              worst_energy / energy_scale);
  // 2% of the 5 deg release: the two differ by the integrator (ICEC against the trapezoidal
  // rule, each ~0.01 deg from converged at 100 steps per period, SectionFlow's order test),
  // the load (pressure on the 64-element skin polygon against the flow's 148 wall points,
  // ~0.1%) and the skin's residual flexibility (~3e-5 chord).
  EXPECT_LT(worst_alpha, 0.1);
  EXPECT_LT(worst_h, 0.02 * std::abs(rigid.samples[50].h_over_c) + 1e-3);
  // Acceptance 3 of the flexible issue: the skin's energy change is the work of the loads
  // it received, within 1% (ICEC with the held load makes it exact to the Newton tolerance).
  EXPECT_LT(worst_energy / energy_scale, 1e-2);
}

TEST(FlexibleFlow, StiffSkinIsTheTypicalSectionIntegrated) {
  expect_stiff_skin_is_the_typical_section(true);
}

TEST(FlexibleFlow, StiffSkinIsTheTypicalSectionOriginal) {
  expect_stiff_skin_is_the_typical_section(false);
}

}  // namespace
}  // namespace aeroel::aeroelastic
