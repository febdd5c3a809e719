// Unit tests of the integrators' Newton iterations: quadratic convergence of the ICEC step
// on its tangent (A2)-(A7), and the failure report when Newton cannot converge.
#include "solver/structure/integrators.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "tests/solver/structure/line_model.h"

namespace aeroel::structure {
namespace {

// A free beam, pushed and twisted at one end (the flying-beam layout of notes sec. 7).
BeamModel pushed_beam() {
  BeamModel model = testing::line_model(Vec2(0, 8), Vec2(6, 0), 10, BeamSection{1e4, 100, 1, 10});
  model.loads.push_back(NodalLoad{10, 8.0, 0.0, 80.0, 0.0, 2.5});
  return model;
}

TEST(Integrators, IcecNewtonConvergesQuadratically) {
  const BeamModel model = pushed_beam();
  const IcecIntegrator icec(model, NewtonOptions{});
  BeamState s = rest_state(model);
  icec.initialize(s);
  const double dt = 0.1;
  for (int n = 0; n < 20; ++n) icec.step(s, dt);  // well into large rotations

  // Repeat the next step by hand, recording the residual after each Newton update.
  const Eigen::VectorXd m = lumped_mass(model);
  const Eigen::VectorXd f_e = applied_loads(model, s.t + 0.5 * dt);
  Eigen::VectorXd p = s.p + dt * s.v, f;
  Eigen::MatrixXd K;
  std::vector<double> residuals;
  for (int it = 0; it < 6; ++it) {
    midpoint_internal_force(model, s.p, p, f, &K);
    const Eigen::VectorXd r = m.cwiseProduct(2.0 / (dt * dt) * (p - s.p - dt * s.v)) + f - f_e;
    residuals.push_back(r.lpNorm<Eigen::Infinity>());
    K.diagonal() += 2.0 / (dt * dt) * m;
    p -= K.partialPivLu().solve(r);
  }
  for (size_t k = 0; k < residuals.size(); ++k) std::printf("iteration %zu: |r| = %.3e\n", k, residuals[k]);
  // Quadratic convergence: while above round-off (1e-9 of the load 80), each residual is
  // below the square of the previous one times a modest constant, and falls by orders.
  for (size_t k = 1; k < residuals.size() && residuals[k] > 1e-9 * 80; ++k) {
    EXPECT_LT(residuals[k], 1e-2 * residuals[k - 1]) << "iteration " << k;
    EXPECT_LT(residuals[k], 10.0 * residuals[k - 1] * residuals[k - 1]) << "iteration " << k;
  }
  EXPECT_LT(residuals.back(), 1e-9 * 80);
}

// An L-shaped frame with a shared corner node, a pinned support, springs to ground, point
// masses, rotary inertia, gravity and a load that switches off mid-run: every assembly term
// enters the energy balance, which ICEC must close to round-off (bound 1e-9 of max E).
TEST(Integrators, IcecClosesEnergyBalanceOnAFrame) {
  BeamModel model;
  for (int i = 0; i <= 4; ++i) model.nodes.push_back(Vec2(0.25 * i, 0.0));
  for (int i = 1; i <= 4; ++i) model.nodes.push_back(Vec2(1.0, 0.25 * i));
  const BeamSection section{5e3, 4.0, 2.0, 0.01};
  for (int i = 0; i < 8; ++i) model.add_element(i, i + 1, section);
  model.supports.push_back(Support{0, true, true, false});
  model.springs.push_back(GroundSpring{8, 50.0, 20.0, 3.0});
  model.springs.push_back(GroundSpring{4, 0.0, 0.0, 10.0});
  model.point_masses.push_back(PointMass{4, 1.5, 0.1});
  model.gravity = Vec2(0.0, -9.81);
  model.loads.push_back(NodalLoad{8, 30.0, -10.0, 5.0, 0.0, 0.35});
  SimulationOptions options;
  options.dt = 0.01;
  options.t_end = 2.0;
  double e0 = 0.0, scale = 0.0, worst = 0.0;
  bool first = true;
  simulate(model, rest_state(model), options, [&](const BeamSample& s) {
    if (first) e0 = s.energy.total();
    first = false;
    scale = std::max(scale, s.energy.kinetic + s.energy.strain + std::abs(s.energy.gravity));
    worst = std::max(worst, std::abs(s.energy.total() - e0 - s.state.external_work));
  });
  std::printf("frame: max |E - E0 - W| / max E = %.2e (max E = %.3g J)\n", worst / scale, scale);
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst / scale, 1e-9);
}

// A load held over each step (the coupling's fluid load) enters the balance like the nodal
// loads: with a different held load every step, E - E0 equals the work of all loads to the
// Newton tolerance (same bound as above).
TEST(Integrators, IcecHeldLoadClosesTheEnergyBalance) {
  BeamModel model = pushed_beam();
  model.loads.clear();
  const IcecIntegrator icec(model, NewtonOptions{});
  BeamState s = rest_state(model);
  const double e0 = energy(model, s).total();
  double scale = 0.0, worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    Eigen::VectorXd held = Eigen::VectorXd::Zero(model.dofs());
    held[3 * 10] = 8.0 * std::cos(0.05 * n);  // a force and torque at the free end
    held[3 * 10 + 2] = 40.0 * std::sin(0.03 * n);
    icec.step(s, 0.05, held);
    const Energy e = energy(model, s);
    scale = std::max(scale, e.kinetic + e.strain);
    worst = std::max(worst, std::abs(e.total() - e0 - s.external_work));
  }
  std::printf("held loads: max |E - E0 - W| / max E = %.2e (max E = %.3g)\n", worst / scale, scale);
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst / scale, 1e-9);
}

TEST(Integrators, TrapezoidalHeldLoadIsTheAppliedLoad) {
  // The coupling's trapezoidal option: a load held over every step is the same as that load
  // applied for all time, including the starting accelerations and the work.
  BeamModel applied = pushed_beam();
  applied.loads = {NodalLoad{10, 8.0, 0.0, 80.0, 0.0, 1e300}};
  BeamModel bare = applied;
  bare.loads.clear();
  const TrapezoidalIntegrator with_loads(applied, NewtonOptions{}), held_loads(bare, NewtonOptions{});
  Eigen::VectorXd held = Eigen::VectorXd::Zero(bare.dofs());
  held[3 * 10] = 8.0;
  held[3 * 10 + 2] = 80.0;
  BeamState a = rest_state(applied), b = rest_state(bare);
  with_loads.initialize(a);
  b.a = a.a;  // the same start: the equilibrium accelerations of the load
  for (int n = 0; n < 40; ++n) {
    with_loads.step(a, 0.05);
    held_loads.step(b, 0.05, held);
  }
  EXPECT_GT(a.p.norm(), 1.0);  // it moved
  EXPECT_LT((a.p - b.p).norm(), 1e-10 * a.p.norm());
  EXPECT_LT((a.v - b.v).norm(), 1e-10 * a.v.norm());
  EXPECT_NEAR(a.external_work, b.external_work, 1e-10 * std::abs(a.external_work));
}

TEST(Integrators, NewtonFailureNamesStepAndTime) {
  const BeamModel model = pushed_beam();
  SimulationOptions options;
  options.dt = 0.1;
  options.t_end = 1.0;
  options.newton = NewtonOptions{1e-12, 1, {}};
  try {
    simulate(model, rest_state(model), options, {});
    FAIL() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.step(), 1);
    EXPECT_NEAR(e.time(), 0.1, 1e-12);
    EXPECT_NE(std::string(e.what()).find("step 1 (t = 0.1)"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("after 1 iterations"), std::string::npos) << e.what();
  }
}

TEST(Integrators, ProgressCallbackCancels) {
  const BeamModel model = pushed_beam();
  SimulationOptions options;
  options.dt = 0.1;
  options.t_end = 1.0;
  long seen = 0;
  EXPECT_THROW(simulate(model, rest_state(model), options, {},
                        [&](const Progress& p) {
                          seen = p.step;
                          return p.step < 3;
                        }),
               Cancelled);
  EXPECT_EQ(seen, 3);
}

}  // namespace
}  // namespace aeroel::structure
