// Outputs of the "flexible" kind as text: series.csv (the response, as the aeroelastic
// kind's), skin.csv (the skin's shape over time) and summary.json.
#pragma once

#include <string>
#include <vector>

#include "api/errors.h"
#include "api/flexible_case.h"

namespace aeroel::api {

// "t,alpha_deg,h_over_c,cl,cm,energy,work": t in c/a_inf (the paper's t*), alpha the panel's
// rotation nose up, h/c positive down, C_m about the elastic axis nose up; energy and work
// in lbm in^2/s^2 per inch of span (flexible) or in the units of eq. (22) (rigid).
std::string flexible_series_row(double t_over_c_a, const aeroelastic::FlexibleFlowSample& s);

// "t,node,x,y,x_rigid,y_rigid": t in c/a_inf; each skin node in chain order (0 the trailing
// edge, then the upper surface, the leading edge and the lower surface), its position and
// where the panel's rigid-body motion alone would carry it, in chords.
std::string skin_header();
std::string skin_rows(double t_over_c_a, const structure::FlexibleAirfoil& skin,
                      const structure::BeamState& state);

// skin.vtp: the skin of `state` as a closed VTK XML polyline (ParaView), in chords, with the
// point arrays "elastic_displacement" (the position minus the rigid-body one of skin_rows;
// Warp By Vector with a scale factor of 10 draws the paper's Fig. 19-21 and 24-25) and
// "node" (the chain index).
std::string skin_vtp(const structure::FlexibleAirfoil& skin, const structure::BeamState& state);

// Mean outward normal deflections of the skin over a run (structure::mean_normal_deflection).
struct DeflectionRecord {
  double upper_final = 0.0, lower_final = 0.0;  // at the last step, chords
  double upper_mean = 0.0, lower_mean = 0.0;    // averaged over the steps, chords
  double max_abs = 0.0;                         // of either, chords
  long samples = 0;
  void add(const structure::SurfaceDeflection& d, double chord);
};

// The derived quantities of a case (speed, a_inf, q_inf, mu, frequencies, section data).
Json flexible_derived(const FlexibleCase& c, const structure::FlexibleAirfoil& skin);

Json flexible_summary(const FlexibleCase& c, const structure::FlexibleAirfoil& skin,
                      const aeroelastic::FlexibleFlowResult& result,
                      const DeflectionRecord& deflection, double wall_time_s);
Json rigid_summary(const FlexibleCase& c, const structure::FlexibleAirfoil& skin,
                   const aeroelastic::SectionFlowResult& result, double wall_time_s);

}  // namespace aeroel::api
