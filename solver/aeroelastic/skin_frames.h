// The fluid's moving frames from the flexible skin (paper sec. IV.B, the integrated
// corotational approach): every radial grid line j rides on the frame of the skin element
// that carries its wall point j, with that element's corotated orientation (eq. 41), its
// node 1 as origin, and the velocities and accelerations of the structural solution.
//
// Units: the structure works in its own consistent units (structure/flexible_airfoil.h); the
// flow in chords and c/a_inf (notes sec. 1). FlowScales converts: lengths divide by `length`
// (the chord in structure units), times by `time` (c/a_inf in structure units), so a
// velocity scales by time/length and an acceleration by time^2/length.
#pragma once

#include <vector>

#include "solver/flow/moving_frame.h"
#include "solver/grid/grid.h"
#include "solver/structure/flexible_airfoil.h"

namespace aeroel::aeroelastic {

struct FlowScales {
  double length = 1.0;  // chord, structure units
  double time = 1.0;    // c / a_inf, structure units
};

// The skin point under each wall point j of the grid (undeformed geometry, structure units =
// grid coordinates times scales.length).
std::vector<structure::SurfacePoint> attach_wall(const structure::FlexibleAirfoil& skin,
                                                 const grid::StructuredGrid& grid,
                                                 const FlowScales& scales);

// A skin element's frame in the flow's units and flow::FrameMotion's conventions.
flow::FrameMotion flow_frame(const structure::ElementFrame& frame, const FlowScales& scales);

// One flow frame per grid line j: the frame of the element under wall point j, in the flow's
// units and in flow::FrameMotion's conventions (V_j and a_j in the frame's basis).
std::vector<flow::FrameMotion> line_frames(const structure::FlexibleAirfoil& skin,
                                           const structure::BeamState& state,
                                           const std::vector<structure::SurfacePoint>& wall,
                                           const FlowScales& scales);

// The shear panel's upper element's frame: the airfoil's rigid-body motion (alpha, h), on
// which the original method puts every line.
structure::ElementFrame panel_frame(const structure::FlexibleAirfoil& skin,
                                    const structure::BeamState& state);

// The wall offsets of eq. (50), in chords and each in its line's frame basis: with
// `integrated`, each wall point's elastic offset from its element's frame; otherwise (the
// original method) its whole departure from where the panel's rigid-body motion would carry
// it, in the panel's basis.
void wall_offsets(const structure::FlexibleAirfoil& skin, const structure::BeamState& state,
                  const std::vector<structure::SurfacePoint>& wall, const FlowScales& scales,
                  bool integrated, std::vector<double>& dx, std::vector<double>& dy);

}  // namespace aeroel::aeroelastic
