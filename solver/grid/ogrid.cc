#include "solver/grid/ogrid.h"

#include <cmath>
#include <numbers>

namespace aeroel::grid {

namespace {

// Solves sinh(d)/d = b (b > 1) or sin(d)/d = b (b < 1) for d by Newton from a safe start.
double vinokur_delta(double b) {
  if (std::abs(b - 1.0) < 1e-12) return 0.0;
  double d = b > 1.0 ? std::log(2.0 * b) + 1.0 : std::sqrt(6.0 * (1.0 - b));
  for (int it = 0; it < 100; ++it) {
    const double f = b > 1.0 ? std::sinh(d) / d - b : std::sin(d) / d - b;
    const double df = b > 1.0 ? (std::cosh(d) * d - std::sinh(d)) / (d * d)
                              : (std::cos(d) * d - std::sin(d)) / (d * d);
    const double step = f / df;
    d -= step;
    if (b < 1.0) d = std::min(d, std::numbers::pi - 1e-9);
    if (std::abs(step) < 1e-14 * d) break;
  }
  return d;
}

}  // namespace

double growth_ratio(int n, double ds, double total) {
  double lo = 1.0 + 1e-12, hi = 10.0;
  for (int it = 0; it < 200; ++it) {
    const double r = 0.5 * (lo + hi);
    const double sum = ds * (std::pow(r, n) - 1.0) / (r - 1.0);
    (sum > total ? hi : lo) = r;
  }
  return 0.5 * (lo + hi);
}

std::vector<double> two_sided_stretching(int n, double ds0, double ds1) {
  std::vector<double> s(n + 1);
  const double a = std::sqrt(ds0 / ds1);
  const double b = 1.0 / (n * std::sqrt(ds0 * ds1));
  const double d = vinokur_delta(b);
  for (int i = 0; i <= n; ++i) {
    const double xi = static_cast<double>(i) / n;
    double u;
    if (d == 0.0) {
      u = xi;
    } else if (b > 1.0) {
      u = 0.5 * (1.0 + std::tanh(d * (xi - 0.5)) / std::tanh(0.5 * d));
    } else {
      u = 0.5 * (1.0 + std::tan(d * (xi - 0.5)) / std::tan(0.5 * d));
    }
    s[i] = u / (a + (1.0 - a) * u);
  }
  s[0] = 0.0;
  s[n] = 1.0;
  return s;
}

StructuredGrid make_ogrid(const Airfoil& airfoil, const OGridSettings& st) {
  const int nj = st.nj, nk = st.nk, half = nj / 2;
  StructuredGrid g;
  g.nj = nj;
  g.nk = nk;
  g.x.resize(nj * nk);
  g.y.resize(nj * nk);

  // Surface points, clockwise: lower surface (spline s from length() down to s_le), then
  // upper surface (s_le down to 0).
  const double s_le = airfoil.leading_edge_s();
  const double lower_len = airfoil.length() - s_le, upper_len = s_le;
  const std::vector<double> lo = two_sided_stretching(half, st.te_spacing / lower_len, st.le_spacing / lower_len);
  const std::vector<double> up = two_sided_stretching(half, st.le_spacing / upper_len, st.te_spacing / upper_len);
  std::vector<Vec2> surf(nj);
  for (int j = 0; j <= half; ++j) surf[j] = airfoil.point_at(airfoil.length() - lo[j] * lower_len);
  for (int j = 1; j < half; ++j) surf[half + j] = airfoil.point_at(s_le - up[j] * upper_len);
  surf[0] = 0.5 * (airfoil.point_at(0.0) + airfoil.point_at(airfoil.length()));

  // Far-field angle: cos(theta) = 2 x~ - 1 with x~ the chordwise position between the
  // leading edge (minimum x) and the trailing edge, below the chord on the lower side.
  const double x_le = surf[half].x(), x_te = surf[0].x();
  std::vector<Vec2> radial(nj);
  for (int j = 0; j < nj; ++j) {
    const double x_rel = (surf[j].x() - x_le) / (x_te - x_le);
    const double c = std::clamp(2.0 * x_rel - 1.0, -1.0, 1.0);
    double theta = std::acos(c);
    if (j > 0 && j < half) theta = -theta;
    if (j == half) theta = std::numbers::pi;
    radial[j] = Vec2(std::cos(theta), std::sin(theta));
  }

  // Extrusion directions: outward normals (left of the clockwise tangent), turned toward the
  // radial direction within te_fan of the sharp trailing edge, where the normal jumps by
  // ~180 degrees between neighbours: the grid lines then fan out smoothly behind it.
  std::vector<Vec2> normal(nj);
  double s_from_te = 0.0;
  std::vector<double> te_distance(nj, 0.0);
  for (int j = 1; j <= half; ++j) te_distance[j] = te_distance[j - 1] + (surf[j] - surf[j - 1]).norm();
  for (int j = nj - 1; j > half; --j) {
    s_from_te += (surf[(j + 1) % nj] - surf[j]).norm();
    te_distance[j] = s_from_te;
  }
  for (int j = 0; j < nj; ++j) {
    const Vec2 t = surf[(j + 1) % nj] - surf[(j + nj - 1) % nj];
    const Vec2 n = Vec2(-t.y(), t.x()).normalized();
    const double beta = std::exp(-std::pow(te_distance[j] / st.te_fan, 2));
    normal[j] = ((1.0 - beta) * n + beta * radial[j]).normalized();
  }

  const double r = growth_ratio(nk - 1, st.wall_spacing, st.far_field_radius);
  std::vector<double> dist(nk, 0.0);
  for (int k = 1; k < nk; ++k) dist[k] = dist[k - 1] + st.wall_spacing * std::pow(r, k - 1);

  const Vec2 centre(0.5, 0.0);
  for (int j = 0; j < nj; ++j) {
    const Vec2 dir = radial[j];
    const double r_surface = (surf[j] - centre).norm();
    for (int k = 0; k < nk; ++k) {
      const double d = dist[k];
      const double w = 1.0 - std::exp(-(d / st.blend_distance) * (d / st.blend_distance));
      const Vec2 near = surf[j] + d * normal[j];
      // The circle reaches the far-field radius at the last k.
      const double radius = r_surface + d * (st.far_field_radius - r_surface) / st.far_field_radius;
      const Vec2 far = centre + radius * dir;
      const Vec2 p = (1.0 - w) * near + w * far;
      g.x[g.index(j, k)] = p.x();
      g.y[g.index(j, k)] = p.y();
    }
  }
  return g;
}

}  // namespace aeroel::grid
