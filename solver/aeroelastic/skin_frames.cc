#include "solver/aeroelastic/skin_frames.h"

#include <cmath>

#include <Eigen/Geometry>

namespace aeroel::aeroelastic {

std::vector<structure::SurfacePoint> attach_wall(const structure::FlexibleAirfoil& skin,
                                                 const grid::StructuredGrid& grid,
                                                 const FlowScales& scales) {
  std::vector<structure::SurfacePoint> wall(grid.nj);
  for (int j = 0; j < grid.nj; ++j) {
    wall[j] = structure::locate(skin, scales.length * structure::Vec2(grid.x[j], grid.y[j]));
  }
  return wall;
}

flow::FrameMotion flow_frame(const structure::ElementFrame& ef, const FlowScales& scales) {
  const double L = scales.length, T = scales.time;
  flow::FrameMotion f;
  f.angle = ef.angle;
  f.omega = ef.omega * T;
  f.omega_dot = ef.omega_dot * T * T;
  f.origin_hat_x = ef.origin_hat.x() / L;
  f.origin_hat_y = ef.origin_hat.y() / L;
  f.origin_x = ef.origin.x() / L;
  f.origin_y = ef.origin.y() / L;
  const auto v = f.to_frame(ef.velocity.x() * T / L, ef.velocity.y() * T / L);
  const auto a = f.to_frame(ef.acceleration.x() * T * T / L, ef.acceleration.y() * T * T / L);
  f.vx = v[0];
  f.vy = v[1];
  f.ax = a[0];
  f.ay = a[1];
  return f;
}

std::vector<flow::FrameMotion> line_frames(const structure::FlexibleAirfoil& skin,
                                           const structure::BeamState& state,
                                           const std::vector<structure::SurfacePoint>& wall,
                                           const FlowScales& scales) {
  std::vector<flow::FrameMotion> frames(wall.size());
  // Lines on the same element share its frame: compute each element's once.
  std::vector<int> done(skin.model.elements.size(), -1);
  for (std::size_t j = 0; j < wall.size(); ++j) {
    const int e = wall[j].element;
    if (done[e] >= 0) {
      frames[j] = frames[done[e]];
      continue;
    }
    frames[j] = flow_frame(structure::element_frame(skin, state, e), scales);
    done[e] = static_cast<int>(j);
  }
  return frames;
}

structure::ElementFrame panel_frame(const structure::FlexibleAirfoil& skin,
                                    const structure::BeamState& state) {
  return structure::element_frame(skin, state, skin.panel_elements[0]);
}

void wall_offsets(const structure::FlexibleAirfoil& skin, const structure::BeamState& state,
                  const std::vector<structure::SurfacePoint>& wall, const FlowScales& scales,
                  bool integrated, std::vector<double>& dx, std::vector<double>& dy) {
  const double L = scales.length;
  dx.resize(wall.size());
  dy.resize(wall.size());
  const structure::ElementFrame panel = panel_frame(skin, state);
  const Eigen::Rotation2Dd back(-panel.angle), turn(panel.angle);
  for (std::size_t j = 0; j < wall.size(); ++j) {
    const structure::SurfacePoint& sp = wall[j];
    structure::Vec2 o;
    if (integrated) {
      o = structure::elastic_offset(skin, state, sp);
    } else {
      const auto& e = skin.model.elements[sp.element];
      const structure::Vec2 x = skin.model.nodes[e.node1] + sp.s * e.X21;
      const structure::Vec2 rigid = panel.origin + turn * (x - panel.origin_hat);
      o = back * (structure::current_position(skin, state, sp) - rigid);
    }
    dx[j] = o.x() / L;
    dy[j] = o.y() / L;
  }
}

}  // namespace aeroel::aeroelastic
