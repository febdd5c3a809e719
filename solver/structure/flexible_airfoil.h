// The flexible airfoil of paper sec. III.B and VII (Fig. 3): the skin as a closed chain of
// two-node corotational beam elements (beam_element.h, eq. 23-49), stiffened by a vertical
// rigid shear panel at the elastic axis, with the springs K_s (horizontal), K_h (vertical)
// and K_alpha (torsion) from the panel to the ground at the elastic axis (on the chord line).
// This header also gives what the fluid coupling takes from it (paper sec. IV): consistent
// nodal loads of the wall pressure, the moving frame of each skin element (eq. 41) and the
// small elastic offset of a wall point from that frame (the wall Delta x^ of eq. 50).
//
// Units: any consistent system; every quantity below is per unit span. The flexible cases
// use inches, seconds and pounds-mass (api/flexible_case.h: force in lbm in/s^2, so E =
// 1e5 psi is 3.861e7), chord 1 in, skin mass 1 lbm per inch of span.
//
// Model (our choices where the paper is silent)
// - Skin nodes in Selig order (trailing edge, upper surface, leading edge, lower surface),
//   the trailing-edge node shared by both surfaces; the chain runs anticlockwise, so the
//   outward normal of an element is -b (b = e turned by +90 degrees, eq. 41). Each surface
//   has skin_elements/2 elements, cosine-spaced in x (clustered toward both edges), with the
//   cosine parameter split at the elastic axis so that a node falls exactly at
//   x = elastic_axis_x on each surface.
// - Skin section: EA = E t, EI = E t^3/12, rhoA = skin_mass / perimeter (perimeter = sum of
//   the element chords, so the lumped skin mass is exactly skin_mass), rhoI = rhoA t^2/12.
// - Rigid shear panel: two massless beam elements, upper panel node -> axis node -> lower
//   panel node, sharing rotations with the skin (the skin is clamped to the panel), with
//   EA = panel_stiffness_ratio x the skin's and EI = EA l^2/12 (l the element's length), so
//   that each is as stiff across as along. Stiff elements rather than a constraint, because
//   BeamModel has no constraints and the integrators then apply unchanged. The panel is
//   massless: the paper's mass is the skin's alone.
// - Springs: one GroundSpring at the axis node {kx = k_s, ky = k_h, ktheta = k_alpha}.
// - Pitch nose up (the paper's positive alpha, clockwise) is a negative rotation here:
//   every rotation in this header is anticlockwise positive, as in beam_element.h.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/grid/airfoil.h"
#include "solver/structure/beam_model.h"

namespace aeroel::structure {

struct FlexibleAirfoilSettings {
  double chord = 1.0;            // the airfoil's unit chord is scaled by this
  double skin_thickness = 0.01;  // absolute (1% of the default chord, paper sec. VII)
  double youngs_modulus = 1e5;   // psi in the paper
  double skin_mass = 1.0;        // total skin mass per unit span
  double k_alpha = 37.167;       // torsion spring at the elastic axis (paper sec. VII.B)
  double k_h = 253.3;            // vertical spring
  // Horizontal spring, "large" in the paper. 1e6 puts the fore-aft mode at
  // sqrt(k_s/m) = 1000 rad/s, about 60 times the plunge and pitch frequencies (~16 rad/s), and
  // holds x to ~1e-6 chord under a transonic drag (q c C_d ~ 32 x 0.05); stiffer only worsens
  // the conditioning of the Newton matrix without changing the answer.
  double k_s = 1e6;
  double elastic_axis_x = 0.25;  // absolute x of the elastic axis, on the chord line
  // Even. 32, 64 and 128 give the fixed cases' mean deflections within 4%
  // (docs/flexible-airfoil.md).
  int skin_elements = 64;
  // Panel EA over the skin's. With 1e6 the panel's stretch, bow and end-to-end kink stay
  // below 1e-5 of the skin's deflection (statics at 1 psi, the flow-off release), and its
  // compliance adds ~1e-6 to the torsion spring's; higher only worsens the Newton matrix.
  double panel_stiffness_ratio = 1e6;
};

struct FlexibleAirfoil {
  FlexibleAirfoilSettings settings;
  BeamModel model;
  // Chain order: skin element i joins skin_nodes[i] to skin_nodes[(i + 1) % n].
  std::vector<int> skin_nodes;
  std::vector<int> skin_elements;
  // Undeformed arc length along the chain (sum of element chords) at the start of each skin
  // element, and the perimeter as the last entry (size n + 1).
  std::vector<double> skin_arc;
  int panel_upper_node = 0, axis_node = 0, panel_lower_node = 0;
  std::vector<int> panel_elements;  // {upper -> axis, axis -> lower}
  Vec2 elastic_axis = Vec2::Zero();
  // From the lumped masses: total mass, static moment sum m (x - x_ea) and polar moment of
  // inertia sum m |r - r_ea|^2 + nodal rotary inertias, about the elastic axis.
  double mass = 0.0;
  double static_moment = 0.0;
  double inertia = 0.0;
};

// `airfoil` has unit chord with the leading edge at x = 0 (grid::naca4("0012")).
FlexibleAirfoil make_flexible_airfoil(const grid::Airfoil& airfoil,
                                      const FlexibleAirfoilSettings& settings);

// At rest after the rigid rotation `angle` (anticlockwise) about the elastic axis followed
// by the translation `translation`: no strain in any element.
BeamState rigid_body_state(const FlexibleAirfoil& airfoil, double angle, const Vec2& translation);

// A material point of the skin: skin element `element` (an index into model.elements) at
// s in [0, 1] along its chord from node 1.
struct SurfacePoint {
  int element = 0;
  double s = 0.0;
};

// The nearest skin element chord to `point` (undeformed geometry), and the projection on it.
SurfacePoint locate(const FlexibleAirfoil& airfoil, const Vec2& point);

// Consistent nodal loads (full DOF vector) of the wall pressure on the current skin.
// `points` are the fluid's wall points in chain order around the closed skin (one wrap
// allowed, first and last may coincide), `pressure` their pressures. The pressure is linear
// between consecutive points in the undeformed arc length (on one element: linear along the
// current chord), closing from the last point back to the first. On each element the load is
// a follower load on the current chord, force -(p - p_inside) n ds with n the outward
// normal, lumped with the Hermitian transverse shape functions on the current length lc
// (uniform q gives q lc/2 and +-q lc^2/12), so the nodal loads carry the exact resultant
// force and moment of the interpolated pressure on the chord polygon.
Eigen::VectorXd pressure_loads(const FlexibleAirfoil& airfoil, const BeamState& state,
                               const std::vector<SurfacePoint>& points,
                               const std::vector<double>& pressure, double p_inside);

// The moving frame of a skin element (paper sec. IV.B, eq. 41). Body coordinates x^ of the
// frame map to inertial x = origin + R(angle) (x^ - origin_hat), the convention of
// flow::FrameMotion, whose V_j and a_j are in the frame's basis: rotate velocity and
// acceleration by R(-angle) there.
struct ElementFrame {
  // Rigid rotation of the element chord from its initial orientation (eq. 29), anticlockwise;
  // on the branch of node 1's total rotation, so continuous over any number of turns.
  double angle = 0.0;
  double omega = 0.0;      // d angle / dt
  double omega_dot = 0.0;  // d omega / dt
  Vec2 origin = Vec2::Zero();        // node 1, current position
  Vec2 origin_hat = Vec2::Zero();    // node 1, initial position
  Vec2 velocity = Vec2::Zero();      // node 1, inertial components (state.v)
  Vec2 acceleration = Vec2::Zero();  // node 1, inertial components (state.a)
};

// With c = x2 - x1: omega = (c x c')/|c|^2, omega_dot = (c x c'')/|c|^2 - 2 (c.c')(c x c')/|c|^4.
ElementFrame element_frame(const FlexibleAirfoil& airfoil, const BeamState& state, int element);

// The current position of the point minus where the element's rigid (corotated) motion would
// carry it, in the frame's basis: the wall Delta x^ of eq. (50). The corotated element's
// local shape is the linear one: axial displacement s u_L, transverse
// w = lc (N2(s) thL1 + N4(s) thL2) with the Hermitian N2 = s - 2s^2 + s^3, N4 = s^3 - s^2.
// Exactly zero for a rigid motion. A wall point off the chord takes the offset of its
// projection.
Vec2 elastic_offset(const FlexibleAirfoil& airfoil, const BeamState& state, SurfacePoint point);

// Where `state` holds the material point `point`: its element's corotated frame carrying the
// point's undeformed place plus its elastic offset.
Vec2 current_position(const FlexibleAirfoil& airfoil, const BeamState& state, SurfacePoint point);

// Where the rigid-body motion of the shear panel (the upper panel element's corotated frame,
// the airfoil's alpha and h) alone would carry each skin node, in chain order: the current
// positions minus these are the elastic deformation of paper Fig. 19-21 and 24-25.
std::vector<Vec2> rigid_body_positions(const FlexibleAirfoil& airfoil, const BeamState& state);

// The mean elastic displacement along the outward normal of the upper and of the lower
// skin (paper Fig. 19-20: a surface "distends" when positive), over the skin nodes with
// 0.02 < x/c < 0.98 of the undeformed airfoil; the displacement is the node's departure from
// its rigid-body position (rigid_body_positions) resolved on the undeformed outward normal
// carried by the panel's rotation. Units of the airfoil (not chords).
struct SurfaceDeflection {
  double upper = 0.0, lower = 0.0;
};
SurfaceDeflection mean_normal_deflection(const FlexibleAirfoil& airfoil, const BeamState& state);

}  // namespace aeroel::structure
