#include "solver/structure/flexible_airfoil.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

namespace aeroel::structure {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 perp(const Vec2& a) { return Vec2(-a.y(), a.x()); }

// The arc-length parameter in [lo, hi] where the airfoil's x equals `x`, x monotonic there.
double s_at_x(const grid::Airfoil& airfoil, double x, double lo, double hi) {
  const bool increasing = airfoil.point_at(hi).x() > airfoil.point_at(lo).x();
  for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((airfoil.point_at(mid).x() < x) == increasing) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Hermitian transverse shape functions on s in [0, 1]; N2 and N4 multiply l theta.
struct Hermite {
  double n1, n2, n3, n4;
};
Hermite hermite(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {1.0 - 3.0 * s2 + 2.0 * s3, s - 2.0 * s2 + s3, 3.0 * s2 - 2.0 * s3, s3 - s2};
}

}  // namespace

FlexibleAirfoil make_flexible_airfoil(const grid::Airfoil& airfoil,
                                      const FlexibleAirfoilSettings& settings) {
  assert(settings.skin_elements >= 4 && settings.skin_elements % 2 == 0);
  FlexibleAirfoil fa;
  fa.settings = settings;
  const double chord = settings.chord;
  const int n = settings.skin_elements / 2;  // elements per surface

  const double s_le = airfoil.leading_edge_s(), s_end = airfoil.length();
  const Vec2 te = airfoil.point_at(0.0), le = airfoil.point_at(s_le);
  // Cosine parameter xi in [0, 1] from the leading edge: x(xi) = x_le + (x_te - x_le)(1 - cos pi xi)/2,
  // split at xi_ea so that one station lands on the elastic axis.
  const double x_ea = settings.elastic_axis_x / chord;  // in the airfoil's unit chord
  const double xi_ea = std::acos(1.0 - 2.0 * (x_ea - le.x()) / (te.x() - le.x())) / std::numbers::pi;
  const int n_fore = std::clamp(static_cast<int>(std::lround(n * xi_ea)), 1, n - 1);
  auto station_x = [&](int i) {  // i = 0 at the leading edge, n at the trailing edge
    if (i == n_fore) return x_ea;
    const double xi = i < n_fore ? xi_ea * i / n_fore
                                 : xi_ea + (1.0 - xi_ea) * (i - n_fore) / double(n - n_fore);
    return le.x() + (te.x() - le.x()) * 0.5 * (1.0 - std::cos(std::numbers::pi * xi));
  };

  BeamModel& model = fa.model;
  model.nodes.push_back(chord * te);
  for (int c = 1; c < n; ++c)  // upper surface, trailing edge to leading edge
    model.nodes.push_back(chord * airfoil.point_at(s_at_x(airfoil, station_x(n - c), 0.0, s_le)));
  model.nodes.push_back(chord * le);
  for (int c = n + 1; c < 2 * n; ++c)  // lower surface, leading edge to trailing edge
    model.nodes.push_back(chord * airfoil.point_at(s_at_x(airfoil, station_x(c - n), s_le, s_end)));
  const int n_skin = 2 * n;
  for (int c = 0; c < n_skin; ++c) fa.skin_nodes.push_back(c);
  // The panel nodes sit at x_ea to bisection round-off; set x exactly so the panel is vertical.
  fa.panel_upper_node = n - n_fore;
  fa.panel_lower_node = n + n_fore;
  model.nodes[fa.panel_upper_node].x() = settings.elastic_axis_x;
  model.nodes[fa.panel_lower_node].x() = settings.elastic_axis_x;

  double perimeter = 0.0, area2 = 0.0;
  fa.skin_arc.push_back(0.0);
  for (int c = 0; c < n_skin; ++c) {
    const Vec2& a = model.nodes[c];
    const Vec2& b = model.nodes[(c + 1) % n_skin];
    perimeter += (b - a).norm();
    area2 += cross(a, b);
    fa.skin_arc.push_back(perimeter);
  }
  assert(area2 > 0.0);  // Selig order is anticlockwise; pressure_loads relies on it
  (void)area2;

  const double E = settings.youngs_modulus, t = settings.skin_thickness;
  BeamSection skin;
  skin.EA = E * t;
  skin.EI = E * t * t * t / 12.0;
  skin.rhoA = settings.skin_mass / perimeter;
  skin.rhoI = skin.rhoA * t * t / 12.0;
  for (int c = 0; c < n_skin; ++c) fa.skin_elements.push_back(model.add_element(c, (c + 1) % n_skin, skin));

  // Axis node on the chord line (leading edge to trailing edge) at x_ea.
  const double y_chord = le.y() + (te.y() - le.y()) * (x_ea - le.x()) / (te.x() - le.x());
  fa.elastic_axis = Vec2(settings.elastic_axis_x, chord * y_chord);
  fa.axis_node = static_cast<int>(model.nodes.size());
  model.nodes.push_back(fa.elastic_axis);
  // EI = EA l^2/12 makes each panel element as stiff across (12 EI/l^3) as along (EA/l): the
  // panel is rigid in both senses without a stiffer term than needed worsening the conditioning.
  auto add_panel = [&](int node1, int node2) {
    BeamSection panel;
    panel.EA = settings.panel_stiffness_ratio * skin.EA;
    panel.EI = panel.EA * (model.nodes[node2] - model.nodes[node1]).squaredNorm() / 12.0;
    return model.add_element(node1, node2, panel);
  };
  fa.panel_elements.push_back(add_panel(fa.panel_upper_node, fa.axis_node));
  fa.panel_elements.push_back(add_panel(fa.axis_node, fa.panel_lower_node));
  model.springs.push_back(GroundSpring{fa.axis_node, settings.k_s, settings.k_h, settings.k_alpha});

  const Eigen::VectorXd m = lumped_mass(model);
  for (int i = 0; i < static_cast<int>(model.nodes.size()); ++i) {
    const Vec2 r = model.nodes[i] - fa.elastic_axis;
    fa.mass += m[3 * i];
    fa.static_moment += m[3 * i] * r.x();
    fa.inertia += m[3 * i] * r.squaredNorm() + m[3 * i + 2];
  }
  return fa;
}

BeamState rigid_body_state(const FlexibleAirfoil& airfoil, double angle, const Vec2& translation) {
  const BeamModel& model = airfoil.model;
  BeamState state = rest_state(model);
  const Eigen::Rotation2Dd rotation(angle);
  for (int i = 0; i < static_cast<int>(model.nodes.size()); ++i) {
    const Vec2& X = model.nodes[i];
    const Vec2 x = airfoil.elastic_axis + rotation * (X - airfoil.elastic_axis) + translation;
    state.p.segment<2>(3 * i) = x - X;
    state.p[3 * i + 2] = angle;
  }
  return state;
}

SurfacePoint locate(const FlexibleAirfoil& airfoil, const Vec2& point) {
  SurfacePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int e : airfoil.skin_elements) {
    const BeamElement& el = airfoil.model.elements[e];
    const Vec2 d = point - airfoil.model.nodes[el.node1];
    const double s = std::clamp(d.dot(el.X21) / (el.l0 * el.l0), 0.0, 1.0);
    const double d2 = (d - s * el.X21).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = SurfacePoint{e, s};
    }
  }
  return best;
}

Eigen::VectorXd pressure_loads(const FlexibleAirfoil& airfoil, const BeamState& state,
                               const std::vector<SurfacePoint>& points,
                               const std::vector<double>& pressure, double p_inside) {
  const BeamModel& model = airfoil.model;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs());
  const int n_points = static_cast<int>(points.size());
  if (n_points == 0) return f;
  assert(pressure.size() == points.size());

  // Position of skin element e in the chain, to turn an element index into arc length.
  std::vector<int> chain_index(model.elements.size(), -1);
  for (int c = 0; c < static_cast<int>(airfoil.skin_elements.size()); ++c)
    chain_index[airfoil.skin_elements[c]] = c;
  const double perimeter = airfoil.skin_arc.back();
  auto arc = [&](const SurfacePoint& sp) {
    const int c = chain_index[sp.element];
    assert(c >= 0);
    return airfoil.skin_arc[c] + sp.s * (airfoil.skin_arc[c + 1] - airfoil.skin_arc[c]);
  };

  // Knots (arc, p) of the periodic piecewise-linear pressure: the points unwrapped into one
  // increasing sequence (a drop of more than half the perimeter is the wrap), repeated one
  // period before and after so that every element of [0, perimeter] lies inside the knots.
  std::vector<double> unwrapped(n_points);
  unwrapped[0] = arc(points[0]);
  for (int k = 1; k < n_points; ++k) {
    double a = arc(points[k]);
    while (a < unwrapped[k - 1] - 0.5 * perimeter) a += perimeter;
    unwrapped[k] = std::max(a, unwrapped[k - 1]);
  }
  assert(unwrapped.back() - unwrapped.front() <= perimeter * (1.0 + 1e-12));
  std::vector<double> knot_arc, knot_q;
  knot_arc.reserve(3 * n_points);
  knot_q.reserve(3 * n_points);
  for (int copy = -1; copy <= 1; ++copy) {
    for (int k = 0; k < n_points; ++k) {
      knot_arc.push_back(unwrapped[k] + copy * perimeter);
      knot_q.push_back(pressure[k] - p_inside);
    }
  }

  // Three-point Gauss-Legendre on [0, 1]: exact for the cubic shape functions times the
  // linear pressure of one sub-interval.
  constexpr double kG = 0.7745966692414834;  // sqrt(3/5)
  const double gauss_x[3] = {0.5 * (1.0 - kG), 0.5, 0.5 * (1.0 + kG)};
  const double gauss_w[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

  for (int c = 0; c < static_cast<int>(airfoil.skin_elements.size()); ++c) {
    const BeamElement& el = model.elements[airfoil.skin_elements[c]];
    const ElementKinematics kin = kinematics(el, element_dofs(el, state.p));
    const double a = airfoil.skin_arc[c], b = airfoil.skin_arc[c + 1];
    const double len0 = b - a;
    // Integrals over s of q N1, q N2, q N3, q N4.
    double I1 = 0.0, I2 = 0.0, I3 = 0.0, I4 = 0.0;
    size_t j = std::upper_bound(knot_arc.begin(), knot_arc.end(), a) - knot_arc.begin() - 1;
    double t0 = a;
    while (t0 < b && j + 1 < knot_arc.size()) {
      const double k0 = knot_arc[j], k1 = knot_arc[j + 1];
      const double t1 = std::min(k1, b);
      if (t1 > t0 && k1 > k0) {
        const double s0 = (t0 - a) / len0, ds = (t1 - t0) / len0;
        for (int g = 0; g < 3; ++g) {
          const double s = s0 + ds * gauss_x[g];
          const double xi = a + s * len0;
          const double q = knot_q[j] + (knot_q[j + 1] - knot_q[j]) * (xi - k0) / (k1 - k0);
          const Hermite h = hermite(s);
          const double w = gauss_w[g] * ds * q;
          I1 += w * h.n1;
          I2 += w * h.n2;
          I3 += w * h.n3;
          I4 += w * h.n4;
        }
      }
      t0 = std::max(t0, t1);
      ++j;
    }
    // Force (p - p_inside) b per current length: -n = b for the anticlockwise chain.
    const double lc = kin.lc;
    f.segment<2>(3 * el.node1) += (lc * I1) * kin.b;
    f[3 * el.node1 + 2] += lc * lc * I2;
    f.segment<2>(3 * el.node2) += (lc * I3) * kin.b;
    f[3 * el.node2 + 2] += lc * lc * I4;
  }
  return f;
}

ElementFrame element_frame(const FlexibleAirfoil& airfoil, const BeamState& state, int element) {
  const BeamElement& el = airfoil.model.elements[element];
  const ElementKinematics kin = kinematics(el, element_dofs(el, state.p));
  ElementFrame frame;
  // kin.alpha is exact but wrapped to (-pi, pi]; theta1 - thL1 is the same angle on the
  // branch of node 1's unwrapped rotation (eq. 27).
  frame.angle = state.p[3 * el.node1 + 2] - kin.local[1];
  const int i1 = 3 * el.node1, i2 = 3 * el.node2;
  frame.origin_hat = airfoil.model.nodes[el.node1];
  frame.origin = frame.origin_hat + state.p.segment<2>(i1);
  frame.velocity = state.v.segment<2>(i1);
  frame.acceleration = state.a.segment<2>(i1);
  const Vec2 c = el.X21 + state.p.segment<2>(i2) - state.p.segment<2>(i1);
  const Vec2 c_dot = state.v.segment<2>(i2) - state.v.segment<2>(i1);
  const Vec2 c_ddot = state.a.segment<2>(i2) - state.a.segment<2>(i1);
  const double c2 = c.squaredNorm();
  // angle = atan2 of the chord: its first and second time derivatives.
  frame.omega = cross(c, c_dot) / c2;
  frame.omega_dot = cross(c, c_ddot) / c2 - 2.0 * c.dot(c_dot) * cross(c, c_dot) / (c2 * c2);
  return frame;
}

Vec2 elastic_offset(const FlexibleAirfoil& airfoil, const BeamState& state, SurfacePoint point) {
  const BeamElement& el = airfoil.model.elements[point.element];
  const ElementKinematics kin = kinematics(el, element_dofs(el, state.p));
  const Hermite h = hermite(point.s);
  const double w = kin.lc * (h.n2 * kin.local[1] + h.n4 * kin.local[2]);
  // In the corotated basis (e, b) the offset is (s u_L, w); the frame's own basis is that
  // basis turned back by the rigid rotation, i.e. the initial chord basis (e0, b0).
  const Vec2 e0 = el.X21 / el.l0;
  return point.s * kin.local[0] * e0 + w * perp(e0);
}

Vec2 current_position(const FlexibleAirfoil& airfoil, const BeamState& state, SurfacePoint point) {
  const ElementFrame ef = element_frame(airfoil, state, point.element);
  const BeamElement& el = airfoil.model.elements[point.element];
  const Vec2 x = airfoil.model.nodes[el.node1] + point.s * el.X21;
  return ef.origin + Eigen::Rotation2Dd(ef.angle) *
                         (x - ef.origin_hat + elastic_offset(airfoil, state, point));
}

std::vector<Vec2> rigid_body_positions(const FlexibleAirfoil& airfoil, const BeamState& state) {
  const ElementFrame panel = element_frame(airfoil, state, airfoil.panel_elements[0]);
  const Eigen::Rotation2Dd turn(panel.angle);
  std::vector<Vec2> rigid;
  rigid.reserve(airfoil.skin_nodes.size());
  for (int node : airfoil.skin_nodes) {
    rigid.push_back(panel.origin + turn * (airfoil.model.nodes[node] - panel.origin_hat));
  }
  return rigid;
}

SurfaceDeflection mean_normal_deflection(const FlexibleAirfoil& airfoil, const BeamState& state) {
  const std::vector<Vec2> rigid = rigid_body_positions(airfoil, state);
  const Eigen::Rotation2Dd turn(element_frame(airfoil, state, airfoil.panel_elements[0]).angle);
  const int n = static_cast<int>(airfoil.skin_nodes.size());
  const double chord = airfoil.settings.chord;
  double x_le = airfoil.model.nodes[airfoil.skin_nodes[0]].x();
  for (int node : airfoil.skin_nodes) x_le = std::min(x_le, airfoil.model.nodes[node].x());
  SurfaceDeflection mean;
  int upper = 0, lower = 0;
  for (int i = 0; i < n; ++i) {
    const int node = airfoil.skin_nodes[i];
    const Vec2& x0 = airfoil.model.nodes[node];
    const double x_over_c = (x0.x() - x_le) / chord;
    if (x_over_c <= 0.02 || x_over_c >= 0.98) continue;
    // The chain runs anticlockwise: the outward normal is the tangent turned by -90 degrees.
    const Vec2 t = airfoil.model.nodes[airfoil.skin_nodes[(i + 1) % n]] -
                   airfoil.model.nodes[airfoil.skin_nodes[(i + n - 1) % n]];
    const Vec2 normal = turn * Vec2(t.y(), -t.x()).normalized();
    const double d = (x0 + state.p.segment<2>(3 * node) - rigid[i]).dot(normal);
    if (x0.y() > 0.0) {
      mean.upper += d;
      ++upper;
    } else {
      mean.lower += d;
      ++lower;
    }
  }
  if (upper) mean.upper /= upper;
  if (lower) mean.lower /= lower;
  return mean;
}

}  // namespace aeroel::structure
