#include "solver/structure/typical_section.h"

#include <cmath>
#include <numbers>

#include <Eigen/LU>

namespace aeroel::structure {

Eigen::Matrix2d TypicalSection::mass() const {
  Eigen::Matrix2d M;
  M << 1.0, 0.5 * x_alpha, 0.5 * x_alpha, 0.25 * r_alpha_sq;
  return M;
}

Eigen::Matrix2d TypicalSection::stiffness() const {
  const double m2_u2 = mach * mach / (u_star * u_star);
  Eigen::Matrix2d K;
  K << 4.0 * omega_ratio * omega_ratio * m2_u2, 0.0, 0.0, r_alpha_sq * m2_u2;
  return K;
}

Eigen::Matrix2d TypicalSection::damping() const {
  const Eigen::Matrix2d M = mass(), K = stiffness();
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  C(0, 0) = 2.0 * zeta_h * std::sqrt(K(0, 0) * M(0, 0));
  C(1, 1) = 2.0 * zeta_alpha * std::sqrt(K(1, 1) * M(1, 1));
  return C;
}

Eigen::Vector2d TypicalSection::aero_force(double cl, double cm) const {
  const double f = 2.0 * mach * mach / (std::numbers::pi * mu);
  return Eigen::Vector2d(-f * cl, f * cm);
}

double section_energy(const TypicalSection& section, const SectionState& s) {
  return 0.5 * s.q_dot.dot(section.mass() * s.q_dot) + 0.5 * s.q.dot(section.stiffness() * s.q);
}

SectionTrapezoidal::SectionTrapezoidal(const TypicalSection& section)
    : M_(section.mass()), C_(section.damping()), K_(section.stiffness()) {}

void SectionTrapezoidal::initialize(SectionState& state, const Eigen::Vector2d& force) const {
  state.q_ddot = M_.partialPivLu().solve(force - C_ * state.q_dot - K_ * state.q);
}

void SectionTrapezoidal::step(SectionState& s, double dt, const Eigen::Vector2d& force_now,
                              const Eigen::Vector2d& force_next) const {
  // (4/dt^2 M + 2/dt C + K) q_next = F_next + M (4/dt^2 q + 4/dt q' + q'') + C (2/dt q + q').
  const double c = 4.0 / (dt * dt);
  const Eigen::Matrix2d A = c * M_ + (2.0 / dt) * C_ + K_;
  const Eigen::Vector2d rhs = force_next + M_ * (c * s.q + (4.0 / dt) * s.q_dot + s.q_ddot) +
                              C_ * ((2.0 / dt) * s.q + s.q_dot);
  const Eigen::Vector2d q_next = A.partialPivLu().solve(rhs);
  const Eigen::Vector2d a_next = c * (q_next - s.q - dt * s.q_dot) - s.q_ddot;
  const Eigen::Vector2d v_next = s.q_dot + 0.5 * dt * (s.q_ddot + a_next);
  s.force_work += 0.5 * (force_now + force_next).dot(q_next - s.q);
  s.damping_work += 0.5 * (C_ * (s.q_dot + v_next)).dot(q_next - s.q);
  s.q_dot = v_next;
  s.q_ddot = a_next;
  s.q = q_next;
  s.t += dt;
  ++s.step;
}

std::vector<SectionState> simulate_section(const TypicalSection& section,
                                           const SectionState& initial, double dt, long steps,
                                           const SectionForce& force,
                                           const ProgressCallback& progress) {
  const SectionTrapezoidal integrator(section);
  SectionState s = initial;
  Eigen::Vector2d f_now = force(s.t);
  integrator.initialize(s, f_now);
  std::vector<SectionState> history{s};
  history.reserve(steps + 1);
  for (long n = 0; n < steps; ++n) {
    const Eigen::Vector2d f_next = force(s.t + dt);
    integrator.step(s, dt, f_now, f_next);
    f_now = f_next;
    history.push_back(s);
    if (progress && !progress(Progress{s.step, steps, s.t})) throw Cancelled(s.step);
  }
  return history;
}

}  // namespace aeroel::structure
