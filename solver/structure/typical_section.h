// The pitch/plunge typical section, eq. (21)-(22), in ARC2D units (method notes sec. 1):
// time t* = t a_inf / c, plunge q_h = h/c (positive down), pitch alpha in radians (positive
// nose up). With x_alpha the centre of mass aft of the elastic axis in semichords,
// r_alpha_sq = I_alpha/(m b^2), mu = m/(pi rho b^2), U* = U/(b omega_alpha):
//   M = [[1, x_alpha/2], [x_alpha/2, r_alpha_sq/4]],
//   K = diag(4 (omega_h/omega_alpha)^2 M_inf^2 / U*^2, r_alpha_sq M_inf^2 / U*^2),
//   F = (-2 M_inf^2 C_l / (pi mu), 2 M_inf^2 C_m / (pi mu)).
// Optional viscous structural damping C q' (not in the paper): ratios zeta_h, zeta_alpha of
// critical damping of the uncoupled modes, C = diag(2 zeta_h sqrt(K11 M11), 2 zeta_alpha
// sqrt(K22 M22)).
// Integrated with the trapezoidal rule (Newmark beta = 1/4, gamma = 1/2); the generalized
// force over a step comes from the caller (the aerodynamic coupling plugs in there).
#pragma once

#include <functional>

#include <Eigen/Core>

#include "solver/run_control.h"

namespace aeroel::structure {

struct TypicalSection {
  double mach = 0.5;
  double u_star = 4.0;
  double omega_ratio = 0.2;  // omega_h / omega_alpha
  double x_alpha = 0.25;
  double r_alpha_sq = 0.25;
  double mu = 100.0;
  double zeta_h = 0.0, zeta_alpha = 0.0;  // structural damping ratios (0: undamped)

  Eigen::Matrix2d mass() const;
  Eigen::Matrix2d stiffness() const;
  Eigen::Matrix2d damping() const;
  // Generalized force of eq. (22) from the lift and moment coefficients.
  Eigen::Vector2d aero_force(double cl, double cm) const;
};

struct SectionState {
  long step = 0;
  double t = 0.0;  // t*
  Eigen::Vector2d q = Eigen::Vector2d::Zero();      // (h/c, alpha_rad)
  Eigen::Vector2d q_dot = Eigen::Vector2d::Zero();  // d/dt*
  Eigen::Vector2d q_ddot = Eigen::Vector2d::Zero();
  double force_work = 0.0;    // work of F since t = 0
  double damping_work = 0.0;  // energy the structural damping took since t = 0 (>= 0)
};

// Kinetic plus elastic energy, 1/2 q'^T M q' + 1/2 q^T K q (units of eq. 22).
double section_energy(const TypicalSection& section, const SectionState& state);

class SectionTrapezoidal {
 public:
  explicit SectionTrapezoidal(const TypicalSection& section);
  // Sets q_ddot from M q'' = F - C q' - K q.
  void initialize(SectionState& state, const Eigen::Vector2d& force) const;
  // Advances by dt with F(t) given at the new time level (force_next) and its old value
  // taken from the state's last step; the work counted is the trapezoidal (F_n + F_n+1)/2 dq,
  // and the damping's C (q'_n + q'_n+1)/2 . dq, so that E_n+1 - E_n = work - damping work.
  void step(SectionState& state, double dt, const Eigen::Vector2d& force_now,
            const Eigen::Vector2d& force_next) const;

 private:
  Eigen::Matrix2d M_, C_, K_;
};

// Generalized force as a function of t*.
using SectionForce = std::function<Eigen::Vector2d(double t)>;

// Integrates from `initial` for `steps` steps of dt, sampling every state (t = 0 included).
std::vector<SectionState> simulate_section(const TypicalSection& section,
                                           const SectionState& initial, double dt, long steps,
                                           const SectionForce& force,
                                           const ProgressCallback& progress = {});

}  // namespace aeroel::structure
