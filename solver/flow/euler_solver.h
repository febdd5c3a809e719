// Euler solver on an O-grid, ARC2D style (paper sec. II.B; Pulliam, AIAA J. 24(12) 1986;
// Pulliam & Chaussee, J. Comput. Phys. 39, 1981), relative to the frame the grid rides on
// (docs/moving-frames.md; a frame at rest is the fixed-frame solver):
// - residual R = -(delta_xi E^ + delta_eta F^) + D + S^, second-order central differences of
//   the fluxes of eq. (7) with the pressure of eq. (8), Pulliam's nonlinear 2nd/4th-difference
//   dissipation D (notes sec. 4) applied to Q, so a uniform flow stays uniform on any grid,
//   and the frame source S^ of eq. (10) when the frame moves;
// - the diagonal approximate factorization of eq. (16):
//     T_xi (I + h delta_xi Lambda_xi - h D_xi) T_xi^-1 T_eta (I + h delta_eta Lambda_eta
//     - h D_eta) T_eta^-1 (I - h D^) dQ^ = h R,
//   scalar pentadiagonal solves (periodic in xi across the wake of the O-grid);
// - steady runs (solve): local time step h = dt_ref / (1 + sqrt(J)), Euler implicit;
//   time-accurate runs (step): eq. (11) by sub-iterations in pseudo-time;
// - explicit boundary conditions after each update: inviscid wall and characteristic far
//   field with the point-vortex correction.
//
// State: FlowState, conserved (rho, rho_u, rho_v, e) per grid point relative to the frame,
// not scaled by J^-1. The grid and its metrics are fixed parameters; the solver owns only
// scratch arrays and the frame.
#pragma once

#include <functional>
#include <vector>

#include "solver/flow/gas.h"
#include "solver/flow/moving_frame.h"
#include "solver/flow/pentadiagonal.h"
#include "solver/grid/grid.h"
#include "solver/run_control.h"

namespace aeroel::flow {

struct FlowState {
  std::vector<double> q;  // 4 per point, index 4 * (j + nj * k) + component
};

struct SteadySettings {
  double dt_ref = 5.0;       // reference time step of the local time stepping
  int startup_iterations = 50;  // dt ramps from dt_ref/10 to dt_ref over these (impulsive start)
  double kappa2 = 0.25;      // second-difference dissipation (shocks), notes sec. 4
  double kappa4 = 0.01;      // fourth-difference background dissipation
  double implicit_dissipation = 2.0;  // implicit / explicit dissipation coefficients
  int max_iterations = 5000;
  double residual_drop_orders = 10.0;  // stop when the L2 residual fell by this much
  bool circulation_correction = true;
  double moment_x = 0.25, moment_y = 0.0;  // moment reference point (chords)
};

struct AeroCoefficients {
  double cl = 0.0, cd = 0.0, cm = 0.0;
};

struct IterationRecord {
  int iteration;
  double residual;  // L2 norm of the density residual dQ/dt
  AeroCoefficients coefficients;
};

struct SteadyResult {
  int iterations = 0;
  double residual_drop_orders = 0.0;
  bool converged = false;
  AeroCoefficients coefficients;
  std::vector<IterationRecord> history;
};

class EulerSolver {
 public:
  EulerSolver(const grid::StructuredGrid& grid, const FlowConditions& flow,
              const SteadySettings& settings);

  // The frame every grid line rides on (rigid motion; moving_frame.h). The state is relative
  // to it: set the frame of time t^(n+1) before a step. The freestream of FlowConditions is
  // inertial; the frame sees it at the incidence alpha_relative() = alpha - frame angle.
  // Default: a frame at rest with the inertial axes.
  void set_frame(const FrameMotion& frame);
  const FrameMotion& frame() const { return frame_; }
  double alpha_relative() const;
  // Sets the frame and re-expresses the state relative to it, keeping the absolute velocity,
  // density and pressure at every point: how a run starts moving from a steady solution
  // without an impulse to the fluid (the frame's velocity may jump at t = 0). Then applies
  // the time-accurate boundary conditions.
  void reframe(FlowState& state, const FrameMotion& frame);

  // Uniform freestream relative to the frame (boundary conditions not applied).
  FlowState freestream_state() const;

  // One implicit step with the local time step scaled by dt_factor; returns the L2 density
  // residual before the step.
  double iterate(FlowState& state, int iteration, double dt_factor = 1.0);

  // Iterates to the residual drop or the iteration cap. Throws SolverError on divergence
  // (non-finite, negative density or pressure: iteration, cell and value).
  // `on_iteration`, if given, sees the result so far after every iteration (to stream the
  // history).
  SteadyResult solve(FlowState& state, const ProgressCallback& progress = {},
                     const std::function<void(const SteadyResult&)>& on_iteration = {});

  struct StepResult {
    int subiterations = 0;
    // L2 norm of the density part of the unsteady residual R* at the first and last
    // sub-iteration.
    double first_correction = 0.0, last_correction = 0.0;
  };
  // One physical step of eq. (11) from `now` (t^n, frame of t^n) and `before` (t^(n-1), or
  // null on the first step: Euler implicit) to t^(n+1) with the frame already set to
  // t^(n+1): `subiterations` sub-iterations of eq. (13) in pseudo-time with the local step
  // dtau_ref / (1 + sqrt(J)) on `state` (start: a copy of `now`) through the factored
  // operator of eq. (16) and (I - h D^). Time-accurate boundary conditions from then on.
  // Throws SolverError(step_index, time, ...) on divergence.
  StepResult step(FlowState& state, const FlowState& now, const FlowState* before, double dt,
                  int subiterations, double dtau_ref, int step_index, double time);

  // The residual R (per unit J^-1) at every interior point, 4 per point; zero at the
  // boundary rows. For freestream-preservation tests.
  std::vector<double> residual(const FlowState& state);

  AeroCoefficients coefficients(const FlowState& state) const;
  // Surface pressure coefficient at each wall point j.
  std::vector<double> surface_cp(const FlowState& state) const;

  const grid::StructuredGrid& grid() const { return grid_; }
  const grid::Metrics& metrics() const { return metrics_; }

 private:
  void primitives(const FlowState& state);
  void compute_rhs(const FlowState& state);
  void sweep_xi();
  void sweep_eta();
  void apply_boundaries(FlowState& state, double cl);
  void implicit_update(FlowState& state, int step, double time);
  void solve_source_factor();
  void check(const FlowState& state, int step, double time) const;

  const grid::StructuredGrid& grid_;
  grid::Metrics metrics_;
  FlowConditions flow_;
  SteadySettings settings_;
  int nj_, nk_;
  // Fixed per point: J, |grad xi| / J, |grad eta| / J, steady local time step; h_ is the
  // step the implicit operator uses (local, or the dual-time step of step()).
  std::vector<double> jac_, norm_xi_, norm_eta_, h_local_, h_;
  // Per point, set with the frame: r^ from the frame origin, V_t (eq. 3) and |V_t|^2.
  std::vector<double> rx_, ry_, vtx_, vty_, vt2_;
  FrameMotion frame_;
  bool moving_ = false;         // the frame has a velocity, acceleration or rotation
  bool time_accurate_ = false;  // set by step() and reframe(): wall density from entropy
  // Per point, each iteration: primitive variables and sound speed; contravariant
  // velocities U/J, V/J; second-difference coefficients eps2 in xi and eta.
  std::vector<double> rho_, u_, v_, p_, a_, uc_, vc_, eps_xi_, eps_eta_;
  std::vector<double> rhs_;  // 4 per point: h R, then the ADI unknowns in place
  // Scratch of one grid line, 4 per point (fluxes, faces, pentadiagonal bands).
  std::vector<double> flux_, face_, band_a_, band_b_, band_c_, band_d_, band_e_, line_;
  std::vector<double> radius_, sens_line_;
  PeriodicPentadiagonal4 periodic_;
  double cl_ = 0.0;
  double wall_extrapolation_ = 1.0;  // weight of the linear wall extrapolation (apply_boundaries)
};

}  // namespace aeroel::flow
