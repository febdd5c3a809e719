// Results of a steady flow run as text: summary.json, series.csv (the convergence history),
// surface.csv (x, y, C_p at every wall point) and VTK XML structured grids (grid.vts,
// flow.vts) that ParaView opens. No file I/O here; the caller writes the strings.
//
// Units: ARC2D's nondimensional ones (method notes sec. 1): lengths in chords, density in
// rho_inf, velocity in a_inf, pressure in rho_inf a_inf^2 (so p_inf = 1/gamma).
#pragma once

#include <string>

#include "api/errors.h"
#include "api/flow_case.h"

namespace aeroel::api {

// summary.json of a finished steady run.
Json flow_summary(const FlowCase& c, const flow::SteadyResult& result, double wall_time_s);

// "iteration,residual,cl,cd,cm" and one row per iteration.
std::string flow_series_csv(const flow::SteadyResult& result);

// "x,y,cp", one row per wall point, starting at the trailing edge and running clockwise
// (lower surface first).
std::string surface_csv(const grid::StructuredGrid& grid, const std::vector<double>& cp);

// The grid alone (grid.vts), and the grid with density, velocity, pressure, Mach number and
// C_p (flow.vts). The periodic direction is closed by repeating j = 0 at the end.
std::string grid_vts(const grid::StructuredGrid& grid);
std::string flow_vts(const grid::StructuredGrid& grid, const flow::FlowState& state,
                     const flow::FlowConditions& conditions);

}  // namespace aeroel::api
