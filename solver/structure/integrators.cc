#include "solver/structure/integrators.h"

#include <cmath>

namespace aeroel::structure {

namespace {

double masked_inf_norm(const Eigen::VectorXd& x, const Eigen::VectorXd& free) {
  return x.cwiseProduct(free).lpNorm<Eigen::Infinity>();
}

}  // namespace

IntegratorBase::IntegratorBase(const BeamModel& model, NewtonOptions newton)
    : model_(model),
      newton_(newton),
      mass_(lumped_mass(model)),
      free_(free_dofs(model)),
      gravity_(gravity_loads(model)),
      extent_(model_extent(model)) {}

void IntegratorBase::initialize(BeamState& state) const {
  Eigen::VectorXd f_i;
  internal_force(model_, state.p, f_i, nullptr);
  const Eigen::VectorXd net = applied_loads(model_, state.t) + gravity_ - f_i;
  state.a = Eigen::VectorXd::Zero(mass_.size());
  for (int i = 0; i < mass_.size(); ++i) {
    if (mass_[i] > 0.0 && free_[i] != 0.0) state.a[i] = net[i] / mass_[i];
  }
}

StepReport TrapezoidalIntegrator::step(BeamState& state, double dt) const {
  return step(state, dt, Eigen::VectorXd::Zero(mass_.size()));
}

StepReport TrapezoidalIntegrator::step(BeamState& state, double dt,
                                       const Eigen::VectorXd& held) const {
  const double t_next = state.t + dt;
  const Eigen::VectorXd f_e_next = applied_loads(model_, t_next);
  const Eigen::VectorXd load_next = f_e_next + gravity_ + held;
  const double c = 4.0 / (dt * dt);
  Eigen::VectorXd p_next = state.p + dt * state.v + 0.5 * dt * dt * state.a;
  Eigen::VectorXd f_i;
  const StepReport report = newton_solve(
      p_next, free_, extent_, newton_, state.step + 1, t_next, "Newton",
      [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& J, double& scale) {
        const Eigen::VectorXd inertia =
            mass_.cwiseProduct(c * (p - state.p - dt * state.v) - state.a);
        internal_force(model_, p, f_i, &J);
        r = inertia + f_i - load_next;
        J.diagonal() += c * mass_;
        scale = std::max({masked_inf_norm(inertia, free_), masked_inf_norm(f_i, free_),
                          masked_inf_norm(load_next, free_)});
      });
  const Eigen::VectorXd dp = p_next - state.p;
  const Eigen::VectorXd a_next = c * (dp - dt * state.v) - state.a;
  state.external_work += (0.5 * (applied_loads(model_, state.t) + f_e_next) + held).dot(dp);
  state.v += 0.5 * dt * (state.a + a_next);
  state.a = a_next;
  state.p = p_next;
  state.t = t_next;
  ++state.step;
  return report;
}

StepReport IcecIntegrator::step(BeamState& state, double dt) const {
  return step(state, dt, Eigen::VectorXd::Zero(mass_.size()));
}

StepReport IcecIntegrator::step(BeamState& state, double dt, const Eigen::VectorXd& held) const {
  const double t_next = state.t + dt;
  // Eq. (47): the external load enters at the midstep, so its work f_e^T dp is the energy
  // the discrete system receives.
  const Eigen::VectorXd f_e_mid = applied_loads(model_, state.t + 0.5 * dt) + held;
  const Eigen::VectorXd load_mid = f_e_mid + gravity_;
  const double c = 2.0 / (dt * dt);
  Eigen::VectorXd p_next = state.p + dt * state.v;
  Eigen::VectorXd f_mid;
  const StepReport report = newton_solve(
      p_next, free_, extent_, newton_, state.step + 1, t_next, "Newton",
      [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& J, double& scale) {
        // M (v_next - v)/dt with v_next = 2 dp/dt - v.
        const Eigen::VectorXd inertia = mass_.cwiseProduct(c * (p - state.p - dt * state.v));
        midpoint_internal_force(model_, state.p, p, f_mid, &J);
        r = inertia + f_mid - load_mid;
        J.diagonal() += c * mass_;
        scale = std::max({masked_inf_norm(inertia, free_), masked_inf_norm(f_mid, free_),
                          masked_inf_norm(load_mid, free_)});
      });
  const Eigen::VectorXd dp = p_next - state.p;
  const Eigen::VectorXd v_next = 2.0 / dt * dp - state.v;
  state.external_work += f_e_mid.dot(dp);
  state.a = (v_next - state.v) / dt;
  state.v = v_next;
  state.p = p_next;
  state.t = t_next;
  ++state.step;
  return report;
}

namespace {

// A state that overflowed (an initial velocity of 1e200 m/s has an infinite kinetic energy)
// is a failure, not a sample: nothing after it means anything.
void require_finite(const BeamState& state, const Energy& e) {
  const char* what = !state.p.allFinite()   ? "a position"
                     : !state.v.allFinite() ? "a velocity"
                     : !state.a.allFinite() ? "an acceleration"
                     : !std::isfinite(e.kinetic) ? "the kinetic energy"
                     : !std::isfinite(e.strain)  ? "the strain energy"
                     : !std::isfinite(e.gravity) ? "the gravity potential"
                                                 : nullptr;
  if (what) {
    throw SolverError(state.step, state.t,
                      std::string("the state is not finite: ") + what +
                          " overflowed or is NaN (are the inputs of a physical size?)");
  }
}

template <class Integrator>
BeamState run(const Integrator& integrator, const BeamModel& model, const BeamState& initial,
              const SimulationOptions& options,
              const std::function<void(const BeamSample&)>& on_sample,
              const ProgressCallback& progress) {
  BeamState state = initial;
  integrator.initialize(state);
  const long steps = std::lround(options.t_end / options.dt);
  const long every = std::max(1, options.output_every);
  require_finite(state, energy(model, state));
  if (on_sample) on_sample(BeamSample{state, energy(model, state), StepReport{}});
  for (long n = 0; n < steps; ++n) {
    const StepReport report = integrator.step(state, options.dt);
    const Energy e = energy(model, state);
    require_finite(state, e);
    if (on_sample && (state.step % every == 0 || n + 1 == steps)) {
      on_sample(BeamSample{state, e, report});
    }
    if (progress && !progress(Progress{state.step, steps, state.t})) throw Cancelled(state.step);
  }
  return state;
}

}  // namespace

BeamState simulate(const BeamModel& model, const BeamState& initial,
                   const SimulationOptions& options,
                   const std::function<void(const BeamSample&)>& on_sample,
                   const ProgressCallback& progress) {
  if (options.integrator == IntegratorKind::Trapezoidal) {
    return run(TrapezoidalIntegrator(model, options.newton), model, initial, options, on_sample,
               progress);
  }
  return run(IcecIntegrator(model, options.newton), model, initial, options, on_sample,
             progress);
}

}  // namespace aeroel::structure
