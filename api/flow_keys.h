// The keys a flow case shares with the aeroelastic kinds (airfoil, grid, numerics), read by
// one function each so that every kind accepts them with the same defaults and rules
// (docs/case-format.md).
#pragma once

#include <string>
#include <vector>

#include "api/json_reader.h"
#include "solver/flow/euler_solver.h"
#include "solver/grid/ogrid.h"

namespace aeroel::api {

// "airfoil" (required): {"naca": "0012"} or {"coordinates": [[x, y], ...]}; `label` is
// "NACA 0012" or "coordinates (N points)", `points` in Selig order.
void read_airfoil(ObjectReader& top, std::string& label, std::vector<grid::Vec2>& points);
// "grid" (optional): the O-grid's points, far field and spacings.
void read_grid(ObjectReader& top, grid::OGridSettings& grid);
// "numerics" (optional): dissipation and the steady iteration.
void read_numerics(ObjectReader& top, flow::SteadySettings& settings);

}  // namespace aeroel::api
