#include "solver/aeroelastic/static_flexible.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/structure/static_solver.h"

namespace aeroel::aeroelastic {

namespace {

using structure::BeamState;
using structure::Vec2;

// The material point of the current skin nearest to `point` (structure units): the
// projection on the nearest current element chord.
structure::SurfacePoint locate_current(const structure::FlexibleAirfoil& skin, const BeamState& s,
                                       const Vec2& point) {
  structure::SurfacePoint best;
  double best_d = std::numeric_limits<double>::max();
  for (int e : skin.skin_elements) {
    const auto& el = skin.model.elements[e];
    const Vec2 a = skin.model.nodes[el.node1] + s.p.segment<2>(3 * el.node1);
    const Vec2 b = skin.model.nodes[el.node2] + s.p.segment<2>(3 * el.node2);
    const double t = std::clamp((point - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const double d = (a + t * (b - a) - point).norm();
    if (d < best_d) {
      best_d = d;
      best = {e, t};
    }
  }
  return best;
}

double chain_arc(const structure::FlexibleAirfoil& skin, const structure::SurfacePoint& sp) {
  int c = 0;
  while (skin.skin_elements[c] != sp.element) ++c;
  return skin.skin_arc[c] + sp.s * (skin.skin_arc[c + 1] - skin.skin_arc[c]);
}

// Nodal loads of the steady flow `q` on `grid`, whose wall point j is the material point
// wall[j]; pressure_loads wants the skin chain's order, and the O-grid may run the other way.
Eigen::VectorXd wall_loads(const structure::FlexibleAirfoil& skin, const BeamState& s,
                           const grid::StructuredGrid& grid, const flow::FlowState& q,
                           const std::vector<structure::SurfacePoint>& wall,
                           const StaticFlexibleSettings& settings) {
  const double gamma = settings.flow.gamma;
  const double p_inside =
      settings.p_inside >= 0.0 ? settings.p_inside : settings.pressure_scale / gamma;
  const bool reversed = chain_arc(skin, wall[1]) > chain_arc(skin, wall[grid.nj - 1]);
  std::vector<structure::SurfacePoint> points;
  std::vector<double> p;
  for (int n = 0; n < grid.nj; ++n) {
    const int j = reversed ? (grid.nj - n) % grid.nj : n;
    const double* w = &q.q[4 * j];
    points.push_back(wall[j]);
    p.push_back(settings.pressure_scale * (gamma - 1.0) *
                (w[3] - 0.5 * (w[1] * w[1] + w[2] * w[2]) / w[0]));
  }
  return structure::pressure_loads(skin, s, points, p, p_inside);
}

}  // namespace

BeamState static_equilibrium(const structure::FlexibleAirfoil& skin, const BeamState& state,
                             const Eigen::VectorXd& loads) {
  structure::BeamModel model = skin.model;
  model.loads.clear();
  for (int n = 0; n < static_cast<int>(model.nodes.size()); ++n) {
    model.loads.push_back({n, loads[3 * n], loads[3 * n + 1], loads[3 * n + 2]});
  }
  structure::StaticOptions options;
  options.load_steps = 4;
  BeamState s = state;
  s.p = structure::solve_static(model, options).p;
  return s;
}

StaticFlexibleResult static_flexible_equilibrium(
    const structure::FlexibleAirfoil& skin, const grid::Airfoil& airfoil, const BeamState& start,
    const StaticFlexibleSettings& settings,
    const std::function<void(const StaticFlexiblePass&)>& on_pass) {
  const double L = settings.scales.length;
  std::vector<structure::SurfacePoint> stations;
  for (const Vec2& q : airfoil.points()) stations.push_back(structure::locate(skin, q * L));
  StaticFlexibleResult result;
  result.state = start;
  for (int pass = 1; pass <= settings.max_passes; ++pass) {
    BeamState& s = result.state;
    std::vector<Vec2> shape;
    for (const auto& sp : stations) shape.push_back(structure::current_position(skin, s, sp) / L);
    shape.back() = shape.front();  // the trailing edge closes the curve
    const grid::StructuredGrid g = grid::make_ogrid(grid::Airfoil(shape), settings.grid);
    flow::EulerSolver solver(g, settings.flow, settings.numerics);
    flow::FlowState q = solver.freestream_state();
    StaticFlexiblePass record;
    record.flow = solver.solve(q);
    std::vector<structure::SurfacePoint> wall(g.nj);
    for (int j = 0; j < g.nj; ++j) wall[j] = locate_current(skin, s, Vec2(g.x[j], g.y[j]) * L);
    s = static_equilibrium(skin, s, wall_loads(skin, s, g, q, wall, settings));
    record.deflection = structure::mean_normal_deflection(skin, s);
    result.passes.push_back(record);
    if (on_pass) on_pass(record);
    if (pass > 1) {
      const auto& a = result.passes[pass - 2].deflection;
      const auto& b = record.deflection;
      const double change = std::max(std::abs(b.upper - a.upper), std::abs(b.lower - a.lower));
      if (change < settings.tolerance * std::max(std::abs(b.upper), std::abs(b.lower))) {
        result.converged = true;
        break;
      }
    }
  }
  return result;
}

CouplingView coupling_view(const structure::FlexibleAirfoil& skin, const grid::StructuredGrid& grid,
                           const BeamState& state, const StaticFlexibleSettings& settings,
                           bool integrated) {
  const std::vector<structure::SurfacePoint> wall = attach_wall(skin, grid, settings.scales);
  std::vector<double> dx, dy;
  wall_offsets(skin, state, wall, settings.scales, integrated, dx, dy);
  const std::vector<double> zero(grid.nj, 0.0);
  flow::EulerSolver solver(grid, settings.flow, settings.numerics);
  solver.set_deformation(dx, dy, zero, zero);
  if (integrated) {
    solver.set_frames(line_frames(skin, state, wall, settings.scales));
  } else {
    solver.set_frame(flow_frame(panel_frame(skin, state), settings.scales));
  }
  flow::FlowState q = solver.freestream_state();
  CouplingView view;
  view.flow = solver.solve(q);
  view.loads = wall_loads(skin, state, grid, q, wall, settings);
  return view;
}

}  // namespace aeroel::aeroelastic
