// A plane frame of corotational beam elements (paper sec. III.B) with supports, springs to
// ground, point masses, nodal loads over a time window and gravity; its assembly and energy.
//
// Parameters (BeamModel) are fixed during a run; the state (BeamState) is a copyable value,
// so a checkpoint is a copy. Degrees of freedom are numbered 3*node + {0: u, 1: v, 2: theta}.
// Lumped mass (Crisfield vol. 1 sec. 7): each element gives half its rhoA*l0 to the
// translations and half its rhoI*l0 to the rotation of each node. Units are whatever the
// caller uses consistently (SI for the "structure" case kind).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/structure/beam_element.h"

namespace aeroel::structure {

struct Support {
  int node = 0;
  bool u = false, v = false, theta = false;  // which displacements are held at zero
};

// Linear springs from a node to the ground: forces -kx u, -ky v, moment -ktheta theta.
struct GroundSpring {
  int node = 0;
  double kx = 0.0, ky = 0.0, ktheta = 0.0;
};

struct PointMass {
  int node = 0;
  double mass = 0.0;
  double inertia = 0.0;  // rotary inertia about the node
};

// Dead (fixed-direction) nodal force and moment, acting for t_start <= t <= t_end.
struct NodalLoad {
  int node = 0;
  double fx = 0.0, fy = 0.0, moment = 0.0;
  double t_start = 0.0;
  double t_end = 1e300;
};

struct BeamModel {
  std::vector<Vec2> nodes;  // initial positions
  std::vector<BeamElement> elements;
  std::vector<Support> supports;
  std::vector<GroundSpring> springs;
  std::vector<PointMass> point_masses;
  std::vector<NodalLoad> loads;
  Vec2 gravity = Vec2::Zero();  // acceleration of gravity, a vector

  int dofs() const { return 3 * static_cast<int>(nodes.size()); }
  // Adds an element between two existing nodes; returns its index.
  int add_element(int node1, int node2, const BeamSection& section);
};

struct BeamState {
  long step = 0;
  double t = 0.0;
  Eigen::VectorXd p;  // displacements and rotations
  Eigen::VectorXd v;  // their rates
  Eigen::VectorXd a;  // their second rates (used by the trapezoidal rule)
  double external_work = 0.0;  // work of the nodal loads since t = 0
};

// At rest in the initial configuration.
BeamState rest_state(const BeamModel& model);

// Diagonal of the lumped mass matrix.
Eigen::VectorXd lumped_mass(const BeamModel& model);

// 1 for a free DOF, 0 for a supported one.
Eigen::VectorXd free_dofs(const BeamModel& model);

// Element displacements gathered from the global vector.
Vec6 element_dofs(const BeamElement& element, const Eigen::VectorXd& p);

// Internal force of elements and springs at p; K, if given, receives the tangent (eq. 35).
void internal_force(const BeamModel& model, const Eigen::VectorXd& p, Eigen::VectorXd& f,
                    Eigen::MatrixXd* K);

// ICEC midpoint internal force (eq. 48) of elements and springs between p_t and p_next;
// K, if given, receives d f_mid / d p_next (eq. A2-A7).
void midpoint_internal_force(const BeamModel& model, const Eigen::VectorXd& p_t,
                             const Eigen::VectorXd& p_next, Eigen::VectorXd& f,
                             Eigen::MatrixXd* K);

// Nodal loads acting at time t (gravity not included).
Eigen::VectorXd applied_loads(const BeamModel& model, double t);
// Weight of the lumped masses, constant.
Eigen::VectorXd gravity_loads(const BeamModel& model);
// Largest distance between initial node positions.
double model_extent(const BeamModel& model);

// The last time at which a nodal load acts (0 without loads).
double last_load_time(const BeamModel& model);

struct Energy {
  double kinetic = 0.0;
  double strain = 0.0;   // elements and springs
  double gravity = 0.0;  // potential of the weights, zero in the initial configuration
  double total() const { return kinetic + strain + gravity; }
};

Energy energy(const BeamModel& model, const BeamState& state);

// Angular momentum about `origin` (anticlockwise positive): lumped translational masses and
// rotary inertias.
double angular_momentum(const BeamModel& model, const BeamState& state, const Vec2& origin);

}  // namespace aeroel::structure
