// Time integrators for a BeamModel (paper sec. III.B): the nonlinear trapezoidal rule and
// Crisfield's implicit corotational energy-conserving scheme (ICEC), both with full Newton
// iterations. They are separate types over the same model and state.
//
// Trapezoidal rule (Newmark, beta = 1/4, gamma = 1/2), equilibrium at t + dt:
//   M a_next + f_i(p_next) = f_e(t + dt),
//   p_next = p + dt v + dt^2/4 (a + a_next),  v_next = v + dt/2 (a + a_next).
// ICEC, eq. (47)-(49): the midpoint rule with Crisfield's midpoint internal force,
//   M (v_next - v)/dt + f_mid(p, p_next) = f_e(t + dt/2),  p_next - p = dt/2 (v + v_next),
// whose energy balance is exact: Delta(K + U + V_g) = f_e(t + dt/2)^T (p_next - p).
//
// Newton (newton.h) balances the residual against max(||M dv/dt||, ||f_i||, ||f_e||) and
// throws SolverError with the residual when it fails.
#pragma once

#include "solver/run_control.h"
#include "solver/structure/beam_model.h"
#include "solver/structure/newton.h"

namespace aeroel::structure {

enum class IntegratorKind { Trapezoidal, Icec };

// What both integrators take from the model once, before the first step.
class IntegratorBase {
 public:
  IntegratorBase(const BeamModel& model, NewtonOptions newton);
  // Sets the accelerations of `state` from equilibrium at its time: M a = f_e - f_i on the
  // DOFs with mass (zero on the others).
  void initialize(BeamState& state) const;

 protected:
  const BeamModel& model_;
  NewtonOptions newton_;
  Eigen::VectorXd mass_;     // lumped mass diagonal
  Eigen::VectorXd free_;     // 1 on free DOFs, 0 on supported ones
  Eigen::VectorXd gravity_;  // weight of the lumped masses
  double extent_;
};

class TrapezoidalIntegrator : public IntegratorBase {
 public:
  using IntegratorBase::IntegratorBase;
  StepReport step(BeamState& state, double dt) const;
  // The same step with `held` added to the load at t + dt and held over the step (its work
  // held^T dp joins external_work); the rule itself does not conserve energy, so the balance
  // is the rule's own.
  StepReport step(BeamState& state, double dt, const Eigen::VectorXd& held) const;
};

class IcecIntegrator : public IntegratorBase {
 public:
  using IntegratorBase::IntegratorBase;
  StepReport step(BeamState& state, double dt) const;
  // The same step with `held` (a full DOF vector) added to the midstep load: a load the
  // caller holds over the step, such as the fluid's pressure at t + dt/2 in the staggered
  // coupling (notes sec. 6). Its work held^T dp joins external_work, so the energy balance
  // stays exact.
  StepReport step(BeamState& state, double dt, const Eigen::VectorXd& held) const;
};

// One output sample of a simulation.
struct BeamSample {
  const BeamState& state;
  Energy energy;
  StepReport report;  // of the step that produced the state (zero at t = 0)
};

struct SimulationOptions {
  IntegratorKind integrator = IntegratorKind::Icec;
  double dt = 0.0;
  double t_end = 0.0;
  int output_every = 1;  // steps between samples; the first and last states are always sampled
  NewtonOptions newton;
};

// Integrates from `initial` to t_end, calling `on_sample` at t = 0, every output_every
// steps and at the end, and `progress` after every step. Returns the final state.
BeamState simulate(const BeamModel& model, const BeamState& initial,
                   const SimulationOptions& options,
                   const std::function<void(const BeamSample&)>& on_sample,
                   const ProgressCallback& progress = {});

}  // namespace aeroel::structure
