// The static aeroelastic equilibrium of a flexible airfoil on regenerated grids: the
// reference against which the coupling methods' view of a deformed skin is measured (paper
// sec. IV and VII.A; flexible issue, acceptance 7; docs/flexible-airfoil.md).
//
// Fixed point: the O-grid is generated around the skin's current shape (the airfoil's
// stations carried to where the skin holds them: element frame plus elastic offset), the
// steady Euler flow is solved on it in the inertial frame, its wall pressures become
// consistent follower loads on the current skin (structure::pressure_loads), and the skin's
// large-deflection static equilibrium under those loads is solved by Newton. No moving frame
// and no metrics update: every geometric effect of the deformation is in the grid. The next
// pass takes the loads on the new shape, so the fixed point is the follower equilibrium.
//
// Units: the structure's (flexible_airfoil.h); FlowScales and pressure_scale convert as in
// flexible_flow.h. Deflections (structure::SurfaceDeflection) are in the structure's length.
#pragma once

#include <functional>
#include <vector>

#include "solver/aeroelastic/skin_frames.h"
#include "solver/flow/euler_solver.h"
#include "solver/grid/airfoil.h"
#include "solver/grid/ogrid.h"
#include "solver/structure/flexible_airfoil.h"

namespace aeroel::aeroelastic {

struct StaticFlexibleSettings {
  flow::FlowConditions flow;      // inertial freestream
  FlowScales scales;
  double pressure_scale = 1.0;    // rho_inf a_inf^2, structure units
  double p_inside = -1.0;         // structure units; negative: the freestream pressure
  grid::OGridSettings grid;
  flow::SteadySettings numerics;
  int max_passes = 30;
  // Converged when neither surface's mean normal deflection changes by more than this
  // fraction of the larger one from one pass to the next.
  double tolerance = 1e-3;
};

struct StaticFlexiblePass {
  flow::SteadyResult flow;
  structure::SurfaceDeflection deflection;  // after the pass's static solve
};

struct StaticFlexibleResult {
  structure::BeamState state;  // the last pass's equilibrium
  std::vector<StaticFlexiblePass> passes;
  bool converged = false;
};

// From `start` (the skin at rest; its rigid-body position is kept by the springs' loads).
// Throws SolverError if a flow or a static solve fails.
StaticFlexibleResult static_flexible_equilibrium(
    const structure::FlexibleAirfoil& skin, const grid::Airfoil& airfoil,
    const structure::BeamState& start, const StaticFlexibleSettings& settings,
    const std::function<void(const StaticFlexiblePass&)>& on_pass = {});

// The skin's static equilibrium under the nodal loads `loads` (full DOF vector) held fixed,
// from `state`.
structure::BeamState static_equilibrium(const structure::FlexibleAirfoil& skin,
                                        const structure::BeamState& state,
                                        const Eigen::VectorXd& loads);

// The shape `state` (at rest) as a coupling method shows it to the flow on the fixed grid
// `grid` of the undeformed airfoil: every line on its element's frame with the elastic
// offsets (integrated), or on the shear panel's frame with the whole deformation in
// eq. (50) (original). Returns the steady flow's result and its nodal loads on the skin.
struct CouplingView {
  flow::SteadyResult flow;
  Eigen::VectorXd loads;
};
CouplingView coupling_view(const structure::FlexibleAirfoil& skin,
                           const grid::StructuredGrid& grid, const structure::BeamState& state,
                           const StaticFlexibleSettings& settings, bool integrated);

}  // namespace aeroel::aeroelastic
