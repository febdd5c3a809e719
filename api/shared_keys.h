// The keys every flow-coupled kind shares (airfoil, grid, numerics, the freestream, the
// dual-time stepping, the work limit), read by one function each so that every kind accepts
// them with the same defaults and rules (docs/case-format.md). Nondimensional as in method
// notes sec. 1: chord 1, freestream density and speed of sound 1, time in c/a_inf.
#pragma once

#include <numbers>

#include <optional>
#include <string>
#include <vector>

#include "api/json_reader.h"
#include "solver/flow/euler_solver.h"
#include "solver/grid/ogrid.h"

namespace aeroel::api {

// Limits that keep one job within reason. A flow's work is its grid points times its
// physical steps times the sub-iterations of each step (times the runs of a search).
inline constexpr long kMaxGridPoints = 400000;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr long kMaxFlowIterations = 200000;
inline constexpr double kMaxFlowPointSubiterations = 1e10;
inline constexpr long kMaxSubiterations = 50;

// "airfoil" (required): {"naca": "0012"}, {"name": "naca64a010"} or
// {"coordinates": [[x, y], ...]}; `label` is "NACA 0012", "NACA 64A010" or
// "coordinates (N points)", `points` in Selig order.
void read_airfoil(ObjectReader& top, std::string& label, std::vector<grid::Vec2>& points);
// "grid" (optional): the O-grid's points, far field and spacings.
void read_grid(ObjectReader& top, grid::OGridSettings& grid);
// "numerics" (optional): dissipation and the steady iteration.
void read_numerics(ObjectReader& top, flow::SteadySettings& settings);

// Keys of a "flow" object. mach: 0 < M <= 0.95 (the far field's characteristic condition
// needs a subsonic freestream); alpha_deg: [-30, 30]; gamma: (1, 5/3], default 1.4. Without
// a fallback the key is required.
std::optional<double> read_mach(ObjectReader& flow, std::optional<double> fallback);
inline constexpr Range kMachRange{0.0, false, 0.95, true};
std::optional<double> read_alpha_deg(ObjectReader& flow, std::optional<double> fallback);
std::optional<double> read_gamma(ObjectReader& flow);

// "subiterations" (1 to 50) and "pseudo_dt_ref" (> 0) of the dual-time stepping (flow/unsteady.h)
// in the object `r` (a flow case's "motion", the coupled kinds' "time"); the defaults are the
// values passed in.
void read_dual_time(ObjectReader& r, int& subiterations, double& pseudo_dt_ref);

// Points x steps x sub-iterations of a case against kMaxFlowPointSubiterations; the error
// goes to `path` (the key that sets the steps) with its `value`.
void check_flow_work(double points, double steps, double subiterations, long runs,
                     const std::string& path, const Json& value, Errors& errors);

// Checks of airfoil coordinates in Selig order (used by the parser; exposed for tests):
// an empty string when they are acceptable, else the rule they break.
std::string airfoil_coordinates_problem(const std::vector<grid::Vec2>& points);

}  // namespace aeroel::api
