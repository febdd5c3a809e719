// Algebraic O-grid around an airfoil.
//
// Surface: nj points (periodic), j = 0 at the trailing edge, then the lower surface to the
// leading edge at j = nj/2 and the upper surface back, placed along the airfoil's spline by
// Vinokur's two-sided stretching (J. Comput. Phys. 50, 1983) between the trailing-edge and
// leading-edge arc-length spacings.
// Away from the wall: distances d_k grow geometrically from the wall spacing to the far-field
// radius. Point (j, k) blends the wall-normal extrusion x_s + d n_s (orthogonal near the
// wall) into a circle of radius d about mid-chord at the angle theta_j with
// cos(theta_j) = 2 x_s - 1, using the weight 1 - exp(-(d/blend_distance)^2): the grid is
// orthogonal at the wall to O(d^2) and circular at the far field.
#pragma once

#include "solver/grid/airfoil.h"
#include "solver/grid/grid.h"

namespace aeroel::grid {

struct OGridSettings {
  int nj = 148;                    // points around (even)
  int nk = 51;                     // points from the wall to the far field
  double far_field_radius = 20.0;  // chords, from mid-chord
  double wall_spacing = 0.002;     // chords, first cell height
  double le_spacing = 0.004;       // chords, arc length between surface points at the LE
  double te_spacing = 0.004;       // chords, at the TE
  double blend_distance = 1.0;     // chords, where the grid turns from normal to radial
  double te_fan = 0.05;            // chords of arc over which lines fan out at the TE
};

StructuredGrid make_ogrid(const Airfoil& airfoil, const OGridSettings& settings);

// Geometric growth ratio r of n intervals starting at ds and adding up to total:
// ds (r^n - 1)/(r - 1) = total. Halving a grid in k (every other point) squares r and
// makes the first interval ds (1 + r): that is how a nested family of grids is built.
double growth_ratio(int n, double ds, double total);

// Vinokur's two-sided stretching: n + 1 values from 0 to 1 with first and last intervals
// ds0 and ds1 (fractions of the total); falls back to uniform when both exceed 1/n.
std::vector<double> two_sided_stretching(int n, double ds0, double ds1);

}  // namespace aeroel::grid
