// Verification of the flexible airfoil (paper sec. III.B, VII, Fig. 3): geometry and mass
// properties, the pressure load transfer against the divergence theorem, the element frames
// (eq. 41) against finite differences, the elastic wall offset (eq. 50) against rigid motions
// and the Hermitian bending shapes, the rigidity of the shear panel, ICEC energy conservation
// with the flow off (issue #7 acceptance 3) and the stiff-skin limit of the typical section.
#include "solver/structure/flexible_airfoil.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "solver/structure/integrators.h"
#include "solver/structure/modal.h"

namespace aeroel::structure {
namespace {

constexpr double kPi = std::numbers::pi;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

const grid::Airfoil& naca0012() {
  static const grid::Airfoil airfoil = grid::naca4("0012");
  return airfoil;
}

FlexibleAirfoil default_airfoil(int elements = 64) {
  FlexibleAirfoilSettings settings;
  settings.skin_elements = elements;
  return make_flexible_airfoil(naca0012(), settings);
}

Vec2 position(const FlexibleAirfoil& fa, const BeamState& state, int node) {
  return fa.model.nodes[node] + state.p.segment<2>(3 * node);
}

Vec2 position(const FlexibleAirfoil& fa, const BeamState& state, const SurfacePoint& sp) {
  const BeamElement& el = fa.model.elements[sp.element];
  return (1.0 - sp.s) * position(fa, state, el.node1) + sp.s * position(fa, state, el.node2);
}

// Net force and moment about the inertial origin of a nodal load vector on the current nodes.
Vec3 resultant(const FlexibleAirfoil& fa, const BeamState& state, const Eigen::VectorXd& f) {
  Vec3 r = Vec3::Zero();
  for (int i = 0; i < static_cast<int>(fa.model.nodes.size()); ++i) {
    const Vec2 force = f.segment<2>(3 * i);
    r.head<2>() += force;
    r[2] += cross(position(fa, state, i), force) + f[3 * i + 2];
  }
  return r;
}

// Area and centroid of the current skin chord polygon (shoelace).
struct Polygon {
  double area = 0.0;
  Vec2 centroid = Vec2::Zero();
};
Polygon skin_polygon(const FlexibleAirfoil& fa, const BeamState& state) {
  Polygon poly;
  const int n = static_cast<int>(fa.skin_nodes.size());
  for (int c = 0; c < n; ++c) {
    const Vec2 a = position(fa, state, fa.skin_nodes[c]);
    const Vec2 b = position(fa, state, fa.skin_nodes[(c + 1) % n]);
    const double w = cross(a, b);
    poly.area += 0.5 * w;
    poly.centroid += w * (a + b) / 6.0;
  }
  poly.centroid /= poly.area;
  return poly;
}

// Wall points as a fluid grid would place them: on the spline surface, equally spaced in arc
// length from the trailing edge, in chain order, not at the nodes.
std::vector<SurfacePoint> fluid_wall_points(const FlexibleAirfoil& fa, int count) {
  std::vector<SurfacePoint> points;
  const grid::Airfoil& airfoil = naca0012();
  for (int j = 0; j < count; ++j)
    points.push_back(locate(fa, fa.settings.chord * airfoil.point_at(airfoil.length() * j / count)));
  return points;
}

// Every skin node and two points inside every element, in chain order: the pressure
// interpolated between them is exactly a linear field on the chord polygon.
std::vector<SurfacePoint> nodes_and_interior_points(const FlexibleAirfoil& fa) {
  std::vector<SurfacePoint> points;
  for (int e : fa.skin_elements) {
    points.push_back(SurfacePoint{e, 0.0});
    points.push_back(SurfacePoint{e, 0.31});
    points.push_back(SurfacePoint{e, 0.77});
  }
  return points;
}

// Skin and panel displaced by a smooth, non-rigid field (for "any state" checks).
BeamState deformed_state(const FlexibleAirfoil& fa, double amplitude) {
  BeamState state = rigid_body_state(fa, 0.4, Vec2(0.1, -0.05));
  for (int i = 0; i < static_cast<int>(fa.model.nodes.size()); ++i) {
    const Vec2& X = fa.model.nodes[i];
    state.p[3 * i] += amplitude * std::sin(7.0 * X.x() + 3.0 * X.y());
    state.p[3 * i + 1] += amplitude * std::cos(5.0 * X.x() - 11.0 * X.y());
    state.p[3 * i + 2] += 10.0 * amplitude * std::sin(3.0 * X.x());
  }
  return state;
}

TEST(FlexibleAirfoil, GeometryAndMassProperties) {
  const FlexibleAirfoil fa = default_airfoil();
  const FlexibleAirfoilSettings& set = fa.settings;
  const int n = set.skin_elements;
  ASSERT_EQ(static_cast<int>(fa.skin_nodes.size()), n);  // closed chain: as many nodes as elements
  ASSERT_EQ(static_cast<int>(fa.skin_elements.size()), n);
  const Vec2 te = fa.model.nodes[fa.skin_nodes[0]];
  const Vec2 le = fa.model.nodes[fa.skin_nodes[n / 2]];
  const Vec2 up = fa.model.nodes[fa.panel_upper_node];
  const Vec2 lo = fa.model.nodes[fa.panel_lower_node];
  const Vec2 axis = fa.model.nodes[fa.axis_node];
  std::printf("TE (%.15f, %.3e), LE (%.3e, %.3e), panel upper (%.17g, %.10f) lower (%.17g, %.10f)\n",
              te.x(), te.y(), le.x(), le.y(), up.x(), up.y(), lo.x(), lo.y());
  // The shared trailing-edge node closes the chain: the last element ends at node 0.
  EXPECT_EQ(fa.model.elements[fa.skin_elements[n - 1]].node2, fa.skin_nodes[0]);
  EXPECT_NEAR(te.x(), 1.0, 1e-12);
  EXPECT_NEAR(le.x(), 0.0, 1e-12);
  // Panel ends exactly at the elastic axis, and on the NACA 0012 surface: the spline through
  // 201 cosine stations reproduces the analytic thickness at x = 0.25 to ~1e-10 (measured);
  // bound 1e-7, far below the skin's deflections.
  EXPECT_EQ(up.x(), set.elastic_axis_x);
  EXPECT_EQ(lo.x(), set.elastic_axis_x);
  const double x = 0.25;
  const double y_naca = 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                               0.2843 * x * x * x - 0.1036 * x * x * x * x);
  std::printf("panel end y - NACA thickness: %.3e, %.3e\n", up.y() - y_naca, lo.y() + y_naca);
  EXPECT_NEAR(up.y(), y_naca, 1e-7);
  EXPECT_NEAR(lo.y(), -y_naca, 1e-7);
  // On the chord line from the spline's leading edge, whose y is ~2e-12 (golden-section
  // search in airfoil.cc), to the trailing edge.
  EXPECT_EQ(axis.x(), 0.25);
  EXPECT_NEAR(axis.y(), 0.0, 1e-11);

  // Lumped mass: rhoA = skin_mass / perimeter of the chords, so the total is exact.
  std::printf("perimeter %.6f, mass %.15f, S_alpha %.6f, I_alpha %.6f\n", fa.skin_arc.back(),
              fa.mass, fa.static_moment, fa.inertia);
  EXPECT_NEAR(fa.mass, set.skin_mass, 1e-14);

  // Static and polar moments against the continuous skin (uniform mass per arc length on the
  // spline surface, 40000 chords): lumping on n chords errs at O(h^2), so the error must
  // fall by ~4 per doubling of n (observed order 2 +- 0.3) and be below 2e-3 at 64 elements.
  const grid::Airfoil& airfoil = naca0012();
  const int fine = 40000;
  double len = 0.0, s_int = 0.0, i_int = 0.0;
  for (int k = 0; k < fine; ++k) {
    const Vec2 a = airfoil.point_at(airfoil.length() * k / fine);
    const Vec2 b = airfoil.point_at(airfoil.length() * (k + 1) / fine);
    const double dl = (b - a).norm();
    const Vec2 mid = 0.5 * (a + b) - fa.elastic_axis;
    len += dl;
    s_int += mid.x() * dl;
    i_int += mid.squaredNorm() * dl;
  }
  const double t = set.skin_thickness;
  const double S_exact = set.skin_mass * s_int / len;
  const double I_exact = set.skin_mass * (i_int / len + t * t / 12.0);
  std::printf("continuous skin: perimeter %.6f, S_alpha %.6f, I_alpha %.6f\n", len, S_exact, I_exact);
  double err_s[3], err_i[3];
  const int counts[3] = {64, 128, 256};
  for (int k = 0; k < 3; ++k) {
    const FlexibleAirfoil f = default_airfoil(counts[k]);
    err_s[k] = std::abs(f.static_moment / S_exact - 1.0);
    err_i[k] = std::abs(f.inertia / I_exact - 1.0);
    std::printf("%d elements: S_alpha error %.3e, I_alpha error %.3e\n", counts[k], err_s[k], err_i[k]);
  }
  EXPECT_LT(err_s[0], 2e-3);
  EXPECT_LT(err_i[0], 2e-3);
  for (int k = 0; k < 2; ++k) {
    std::printf("orders: S_alpha %.3f, I_alpha %.3f\n", std::log2(err_s[k] / err_s[k + 1]),
                std::log2(err_i[k] / err_i[k + 1]));
    EXPECT_NEAR(std::log2(err_s[k] / err_s[k + 1]), 2.0, 0.3);
    EXPECT_NEAR(std::log2(err_i[k] / err_i[k + 1]), 2.0, 0.3);
  }

  // The units (rho_inf = 1, U_inf = 7.96, b = c/2) in the typical-section numbers.
  const double b = 0.5 * set.chord;
  const double omega_h = std::sqrt(set.k_h / fa.mass), omega_a = std::sqrt(set.k_alpha / fa.inertia);
  std::printf("x_alpha %.4f, r_alpha^2 %.4f, omega_h %.4f, omega_alpha %.4f (ratio %.4f), "
              "mu = m/(pi rho b^2) %.4f, U* at U = 7.96: %.4f\n",
              fa.static_moment / (fa.mass * b), fa.inertia / (fa.mass * b * b), omega_h, omega_a,
              omega_h / omega_a, fa.mass / (kPi * b * b), 7.96 / (b * omega_a));
}

TEST(FlexibleAirfoil, UniformPressureHasNoResultant) {
  // A uniform pressure on any closed polygon has zero net force and moment (sum n l = 0,
  // sum r_mid x n l = sum (|x2|^2 - |x1|^2)/2 = 0), whatever the points; the bound is
  // round-off of the sum, 1e-13 of |dp| x perimeter (x chord for the moment).
  const FlexibleAirfoil fa = default_airfoil();
  const std::vector<SurfacePoint> points = fluid_wall_points(fa, 151);
  const std::vector<double> pressure(points.size(), 3.7);
  const double dp = 3.7 - 1.2, scale = dp * fa.skin_arc.back();
  const BeamState states[3] = {rest_state(fa.model), rigid_body_state(fa, 2.1, Vec2(0.4, -0.3)),
                               deformed_state(fa, 0.01)};
  const char* names[3] = {"undeformed", "rigidly moved", "deformed"};
  for (int k = 0; k < 3; ++k) {
    const Vec3 r = resultant(fa, states[k], pressure_loads(fa, states[k], points, pressure, 1.2));
    std::printf("%s: net force (%.3e, %.3e), moment %.3e (scale %.3f)\n", names[k], r[0], r[1],
                r[2], scale);
    EXPECT_LT(r.head<2>().norm(), 1e-13 * scale);
    EXPECT_LT(std::abs(r[2]), 1e-13 * scale);
  }
}

TEST(FlexibleAirfoil, LinearPressureGivesBuoyancy) {
  // Divergence theorem on the chord polygon of area A and centroid (x_c, y_c):
  // p = p0 + g y gives F = -g A e_y, M_origin = -g A x_c; p = p0 + g x gives F = -g A e_x,
  // M_origin = g A y_c. The nodal loads carry the exact resultants of the interpolated
  // pressure, which is the linear field itself at these points, so the bound is round-off:
  // 1e-12 of g A (times the chord for moments).
  const FlexibleAirfoil fa = default_airfoil();
  const std::vector<SurfacePoint> points = nodes_and_interior_points(fa);
  const double p0 = 5.0, g = 2.3, p_inside = 0.7;
  const BeamState states[2] = {rest_state(fa.model), rigid_body_state(fa, 2.6, Vec2(-0.7, 1.9))};
  const char* names[2] = {"undeformed", "rotated 2.6 rad + translated"};
  for (int k = 0; k < 2; ++k) {
    const BeamState& st = states[k];
    const Polygon poly = skin_polygon(fa, st);
    const double tol = 1e-12 * g * poly.area;
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<double> pressure;
      for (const SurfacePoint& sp : points) pressure.push_back(p0 + g * position(fa, st, sp)[axis]);
      const Eigen::VectorXd f = pressure_loads(fa, st, points, pressure, p_inside);
      const Vec3 r = resultant(fa, st, f);
      const Vec3 expected = axis == 1 ? Vec3(0.0, -g * poly.area, -g * poly.area * poly.centroid.x())
                                      : Vec3(-g * poly.area, 0.0, g * poly.area * poly.centroid.y());
      std::printf("%s, p linear in %c: F = (%.15e, %.15e), M = %.15e; expected (%.15e, %.15e), %.15e\n",
                  names[k], axis ? 'y' : 'x', r[0], r[1], r[2], expected[0], expected[1], expected[2]);
      EXPECT_LT((r - expected).norm(), tol);

      // The same pressure listed from another starting point gives the same loads.
      std::vector<SurfacePoint> shifted(points);
      std::vector<double> p_shifted(pressure);
      std::rotate(shifted.begin(), shifted.begin() + 77, shifted.end());
      std::rotate(p_shifted.begin(), p_shifted.begin() + 77, p_shifted.end());
      const double diff = (pressure_loads(fa, st, shifted, p_shifted, p_inside) - f).lpNorm<Eigen::Infinity>();
      EXPECT_LT(diff, 1e-13 * g * fa.skin_arc.back());
    }
  }
}

// A prescribed smooth motion: every node on x = R(phi) (X + D_i sin(w t)) + T(t) with
// rotations theta = phi + eps_i sin(w t), and its exact first and second time derivatives.
struct Motion {
  double w = 2.7;
  double phi(double t) const { return 0.3 + 2.0 * t + 0.5 * std::sin(3.0 * t); }
  double phi_d(double t) const { return 2.0 + 1.5 * std::cos(3.0 * t); }
  double phi_dd(double t) const { return -4.5 * std::sin(3.0 * t); }
  Vec2 T(double t) const { return Vec2(0.2 * t * t, std::sin(t)); }
  Vec2 T_d(double t) const { return Vec2(0.4 * t, std::cos(t)); }
  Vec2 T_dd(double t) const { return Vec2(0.4, -std::sin(t)); }
};

BeamState moving_state(const FlexibleAirfoil& fa, const Motion& m, double t, double amplitude) {
  BeamState s = rest_state(fa.model);
  const Eigen::Matrix2d J = (Eigen::Matrix2d() << 0, -1, 1, 0).finished();
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(m.phi(t)).toRotationMatrix();
  const double sn = std::sin(m.w * t), cs = std::cos(m.w * t);
  for (int i = 0; i < static_cast<int>(fa.model.nodes.size()); ++i) {
    const Vec2& X = fa.model.nodes[i];
    const Vec2 D = amplitude * Vec2(std::sin(13.0 * X.x() + i), std::cos(17.0 * X.y() + 2 * i));
    const double eps = 50.0 * amplitude * std::sin(5.0 * X.x());
    const Vec2 y = X + D * sn, y_d = D * m.w * cs, y_dd = -D * m.w * m.w * sn;
    const double pd = m.phi_d(t), pdd = m.phi_dd(t);
    const Vec2 x = R * y + m.T(t);
    const Vec2 x_d = pd * J * R * y + R * y_d + m.T_d(t);
    const Vec2 x_dd = pdd * J * R * y - pd * pd * R * y + 2.0 * pd * J * R * y_d + R * y_dd + m.T_dd(t);
    s.p.segment<2>(3 * i) = x - X;
    s.v.segment<2>(3 * i) = x_d;
    s.a.segment<2>(3 * i) = x_dd;
    s.p[3 * i + 2] = m.phi(t) + eps * sn;
    s.v[3 * i + 2] = pd + eps * m.w * cs;
    s.a[3 * i + 2] = pdd - eps * m.w * m.w * sn;
  }
  return s;
}

template <class F>
auto derivative(F&& f, double t, double h) -> decltype(f(t)) {  // fourth-order central difference
  return (8.0 * (f(t + h) - f(t - h)) - (f(t + 2 * h) - f(t - 2 * h))) / (12.0 * h);
}

TEST(FlexibleAirfoil, FrameKinematicsMatchFiniteDifferences) {
  // Fourth-order differences with h = 1e-3 err by ~h^4 |f^(5)| ~ 1e-10 (rates ~3^5 here) plus
  // round-off ~1e-16 |f| / h ~ 1e-12: bound 1e-8 absolute on quantities of order 1-10.
  const FlexibleAirfoil fa = default_airfoil();
  const Motion m;
  const double h = 1e-3, amplitude = 2e-4;
  double worst[5] = {0, 0, 0, 0, 0}, max_elastic = 0.0;
  for (double t = 0.0; t <= 2.0; t += 0.25) {  // phi runs from 0.3 to 4.9 rad: past pi
    for (int e : {fa.skin_elements[0], fa.skin_elements[17], fa.skin_elements[32],
                  fa.skin_elements[50], fa.panel_elements[0]}) {
      auto frame = [&](double tt) { return element_frame(fa, moving_state(fa, m, tt, amplitude), e); };
      const ElementFrame f = frame(t);
      const double d_angle = derivative([&](double tt) { return frame(tt).angle; }, t, h);
      const double d_omega = derivative([&](double tt) { return frame(tt).omega; }, t, h);
      const Vec2 d_origin = derivative([&](double tt) -> Vec2 { return frame(tt).origin; }, t, h);
      const Vec2 d_velocity = derivative([&](double tt) -> Vec2 { return frame(tt).velocity; }, t, h);
      worst[0] = std::max(worst[0], std::abs(f.omega - d_angle));
      worst[1] = std::max(worst[1], std::abs(f.omega_dot - d_omega));
      worst[2] = std::max(worst[2], (f.velocity - d_origin).norm());
      worst[3] = std::max(worst[3], (f.acceleration - d_velocity).norm());
      // The origin is node 1 and the angle is continuous: within the small elastic turn of the
      // chord of the rigid phi (no 2 pi jumps).
      const BeamElement& el = fa.model.elements[e];
      worst[4] = std::max(worst[4], (f.origin_hat - fa.model.nodes[el.node1]).norm());
      max_elastic = std::max(max_elastic, std::abs(f.angle - m.phi(t)));
    }
  }
  std::printf("max |omega - d angle/dt| %.3e, |omega_dot - d omega/dt| %.3e, "
              "|V - d origin/dt| %.3e, |a - dV/dt| %.3e, |angle - phi| %.3e\n",
              worst[0], worst[1], worst[2], worst[3], max_elastic);
  for (int k = 0; k < 4; ++k) EXPECT_LT(worst[k], 1e-8) << k;
  EXPECT_EQ(worst[4], 0.0);
  EXPECT_LT(max_elastic, 0.2);  // chord turns by ~|D|/l, elements >= 0.008 long

  // Rigid motion: angle = phi exactly (round-off 1e-14), also after several turns.
  for (double phi : {-2.9, 3.1, 7.4, 20.0}) {
    const BeamState st = rigid_body_state(fa, phi, Vec2(1.0, 2.0));
    double err = 0.0;
    for (int e = 0; e < static_cast<int>(fa.model.elements.size()); ++e)
      err = std::max(err, std::abs(element_frame(fa, st, e).angle - phi));
    std::printf("rigid rotation %.1f rad: max |angle - phi| %.3e\n", phi, err);
    EXPECT_LT(err, 1e-13);
  }
}

TEST(FlexibleAirfoil, ElasticOffsetIsZeroForRigidMotionAndHermitianInBending) {
  const FlexibleAirfoil fa = default_airfoil();
  const double s_values[5] = {0.0, 0.2, 0.5, 0.83, 1.0};
  // Rigid motion, including rotations beyond 2 pi: bound 1e-12 (round-off of u_L and thL on
  // unit-chord coordinates is ~1e-16).
  double rigid = 0.0;
  for (double phi : {0.0, 0.9, -2.5, 7.0}) {
    const BeamState st = rigid_body_state(fa, phi, Vec2(-3.0, 0.6));
    for (int e : fa.skin_elements)
      for (double s : s_values) rigid = std::max(rigid, elastic_offset(fa, st, SurfacePoint{e, s}).norm());
  }
  std::printf("rigid motions: max |offset| %.3e\n", rigid);
  EXPECT_LT(rigid, 1e-12);

  // Small pure bending on a rigidly moved element: end rotations (eps, -eps) are the uniform
  // curvature 2 eps/l, w = eps l s (1 - s); (eps, eps) gives w = eps l s (1 - s)(1 - 2 s).
  // Both are exact cubic Hermite shapes, in the frame's basis along b0; a stretch delta of
  // the chord gives s delta e0. The error is the round-off of the rigid part: node
  // coordinates ~1 carry ~2e-16, which turns the shortest chord (0.008) by ~5e-14 rad and
  // moves the offset by ~4e-16; bound 1e-14 chord (i.e. 1e-8 of eps l on the shortest).
  const double eps = 1e-4, delta = 3e-5;
  double worst = 0.0, worst_rel = 0.0;
  for (int c : {0, 11, 31, 40}) {
    const int e = fa.skin_elements[c];
    const BeamElement& el = fa.model.elements[e];
    const Vec2 e0 = el.X21 / el.l0, b0(-e0.y(), e0.x());
    for (int shape = 0; shape < 3; ++shape) {
      BeamState st = rigid_body_state(fa, 2.2, Vec2(0.5, 0.5));
      if (shape < 2) {
        st.p[3 * el.node1 + 2] += eps;
        st.p[3 * el.node2 + 2] += shape == 0 ? -eps : eps;
      } else {
        st.p.segment<2>(3 * el.node2) += delta * (Eigen::Rotation2Dd(2.2) * e0);
      }
      for (double s : s_values) {
        const Vec2 expected = shape == 0   ? eps * el.l0 * s * (1 - s) * b0
                              : shape == 1 ? eps * el.l0 * s * (1 - s) * (1 - 2 * s) * b0
                                           : s * delta * e0;
        const Vec2 got = elastic_offset(fa, st, SurfacePoint{e, s});
        worst = std::max(worst, (got - expected).norm());
        worst_rel = std::max(worst_rel, (got - expected).norm() / (eps * el.l0));
      }
    }
  }
  std::printf("bending and stretch: max |offset - Hermitian| %.3e chord (%.3e of eps l)\n", worst,
              worst_rel);
  EXPECT_LT(worst, 1e-14);
}

// Static equilibrium f_i(p) = f_e(p) under a follower pressure, by Newton with the tangent
// K_T plus the load stiffness by central differences, the pressure raised in `steps` equal
// increments (steps = 0: the linear solution K u = f_e at the undeformed state). `dp(x, y)`
// is p - p_inside at an undeformed wall point.
struct StaticSolution {
  Eigen::VectorXd p;
  bool converged = true;
  double residual = 0.0;  // relative, at the last increment
};

template <class Dp>
StaticSolution static_pressure(const FlexibleAirfoil& fa, Dp&& dp, int steps) {
  const std::vector<SurfacePoint> points = nodes_and_interior_points(fa);
  std::vector<double> pressure;
  for (const SurfacePoint& sp : points) {
    const Vec2 x = position(fa, rest_state(fa.model), sp);
    pressure.push_back(dp(x.x(), x.y()));
  }
  BeamState st = rest_state(fa.model);
  StaticSolution sol;
  Eigen::VectorXd f_i;
  Eigen::MatrixXd K;
  if (steps == 0) {
    internal_force(fa.model, st.p, f_i, &K);
    sol.p = K.partialPivLu().solve(pressure_loads(fa, st, points, pressure, 0.0));
    return sol;
  }
  for (int inc = 1; inc <= steps; ++inc) {
    std::vector<double> p_inc(pressure);
    for (double& p : p_inc) p *= double(inc) / steps;
    bool done = false;
    for (int it = 0; it < 30 && !done; ++it) {
      internal_force(fa.model, st.p, f_i, &K);
      const Eigen::VectorXd f_e = pressure_loads(fa, st, points, p_inc, 0.0);
      const Eigen::VectorXd r = f_i - f_e;
      sol.residual = r.lpNorm<Eigen::Infinity>() / f_e.lpNorm<Eigen::Infinity>();
      if (sol.residual <= 1e-10) {
        done = true;
        break;
      }
      for (int j = 0; j < fa.model.dofs(); ++j) {
        BeamState a = st, b = st;
        const double h = 1e-7;
        a.p[j] += h;
        b.p[j] -= h;
        K.col(j) -= (pressure_loads(fa, a, points, p_inc, 0.0) - pressure_loads(fa, b, points, p_inc, 0.0)) / (2 * h);
      }
      const Eigen::VectorXd dx = K.partialPivLu().solve(r);
      st.p -= dx;
      // The panel's stiffness puts a round-off floor under the residual (as in newton.h):
      // converged also when the update reaches round-off.
      done = dx.lpNorm<Eigen::Infinity>() <= 1e-13 * (1.0 + st.p.lpNorm<Eigen::Infinity>());
    }
    sol.converged = sol.converged && done;
  }
  sol.p = st.p;
  return sol;
}

struct PanelStrain {
  double stretch = 0.0;   // relative change of the distance between the panel's ends
  double bow = 0.0;       // distance of the axis node from the line of the ends, over the length
  double kink = 0.0;      // relative rotation of the panel's two ends, rad
  double skin_normal_max = 0.0, skin_normal_min = 0.0;  // outward normal displacement of skin nodes
  double skin_deflection() const { return std::max(skin_normal_max, -skin_normal_min); }
};

// The skin's displacement is measured relative to the panel's rigid motion (the panel's ends
// define it), so that a pitch or plunge on the springs does not count as deflection.
PanelStrain panel_strain(const FlexibleAirfoil& fa, const Eigen::VectorXd& p) {
  BeamState st = rest_state(fa.model);
  st.p = p;
  PanelStrain ps;
  const Vec2 U0 = fa.model.nodes[fa.panel_upper_node], L0 = fa.model.nodes[fa.panel_lower_node];
  const Vec2 u = position(fa, st, fa.panel_upper_node), l = position(fa, st, fa.panel_lower_node);
  const Vec2 a = position(fa, st, fa.axis_node);
  const double len0 = (U0 - L0).norm();
  ps.stretch = (u - l).norm() / len0 - 1.0;
  ps.bow = std::abs(cross(u - l, a - l)) / ((u - l).norm() * len0);
  ps.kink = p[3 * fa.panel_upper_node + 2] - p[3 * fa.panel_lower_node + 2];
  // Rigid motion of the panel: rotation of its line, translation of its midpoint.
  const double turn = std::atan2(cross(U0 - L0, u - l), (U0 - L0).dot(u - l));
  const Eigen::Rotation2Dd R(turn);
  const Vec2 mid0 = 0.5 * (U0 + L0), mid = 0.5 * (u + l);
  // Outward normal at a skin node: the neighbours' chord turned by -90 degrees.
  const int n = static_cast<int>(fa.skin_nodes.size());
  for (int c = 0; c < n; ++c) {
    const int node = fa.skin_nodes[c];
    const Vec2 t = fa.model.nodes[fa.skin_nodes[(c + 1) % n]] - fa.model.nodes[fa.skin_nodes[(c + n - 1) % n]];
    const Vec2 normal = Vec2(t.y(), -t.x()).normalized();
    const Vec2 rigid = mid + R * (fa.model.nodes[node] - mid0);
    const double d = normal.dot(R.inverse() * (position(fa, st, node) - rigid));
    ps.skin_normal_max = std::max(ps.skin_normal_max, d);
    ps.skin_normal_min = std::min(ps.skin_normal_min, d);
  }
  return ps;
}

TEST(FlexibleAirfoil, ShearPanelStaysRigidUnderPressure) {
  // "Rigid" is stated against the skin's own deflection d (relative to the panel): panel
  // stretch, bow and kink (rad) each below 1e-5 of d / chord, i.e. the panel deforms five
  // orders of magnitude less than the skin it stiffens. Loads: a lifting pressure, -dp (1.2 - x)
  // on the upper surface and +0.5 dp (1 - x) on the lower, and an inflation (1 psi more
  // inside), as large-deflection statics with follower pressure. dp = 1 psi, because this
  // skin carries little more: at 2 psi of the lifting load Newton (40 increments) already finds
  // no equilibrium, let alone at the q = rho U^2/2 = 31.7 psi (rho = 1, U = 7.96).
  const FlexibleAirfoil fa = default_airfoil();
  auto lifting = [](double x, double y) { return y > 0 ? -(1.2 - x) : 0.5 * (1.0 - x); };
  auto inflate = [](double, double) { return -1.0; };
  const StaticSolution lift = static_pressure(fa, lifting, 10);
  const StaticSolution inflated = static_pressure(fa, inflate, 10);
  ASSERT_TRUE(lift.converged) << lift.residual;
  ASSERT_TRUE(inflated.converged) << inflated.residual;
  const PanelStrain lin = panel_strain(fa, static_pressure(fa, inflate, 0).p);
  const PanelStrain ps[2] = {panel_strain(fa, lift.p), panel_strain(fa, inflated.p)};
  const char* names[2] = {"lifting 1 psi", "1 psi inside"};
  for (int k = 0; k < 2; ++k) {
    const double d = ps[k].skin_deflection();
    std::printf("%s: skin normal displacement %.4f .. %.4f chord; panel stretch %.3e, bow %.3e, "
                "kink %.3e rad\n",
                names[k], ps[k].skin_normal_min, ps[k].skin_normal_max, ps[k].stretch, ps[k].bow,
                ps[k].kink);
    EXPECT_LT(std::abs(ps[k].stretch), 1e-5 * d);
    EXPECT_LT(ps[k].bow, 1e-5 * d);
    EXPECT_LT(std::abs(ps[k].kink), 1e-5 * d);
  }
  const PanelStrain lift_lin = panel_strain(fa, static_pressure(fa, lifting, 0).p);
  std::printf("linear solutions: 1 psi inside %.4f .. %.4f chord, lifting 1 psi %.4f .. %.4f chord\n",
              lin.skin_normal_min, lin.skin_normal_max, lift_lin.skin_normal_min,
              lift_lin.skin_normal_max);
  EXPECT_GT(ps[1].skin_normal_max, 0.0);  // the skin distends
}

TEST(FlexibleAirfoil, FlowOffEnergyIsConservedByIcec) {
  // Issue #7 acceptance 3, flow off: released from a rigid nose-up pitch of 1.15 degrees
  // (anticlockwise -1.15 degrees about the elastic axis) at rest, ICEC keeps
  // kinetic + strain + spring energy constant to the Newton tolerance (eq. 47); bound 1e-6.
  // Three uncoupled pitch periods 2 pi / sqrt(k_alpha / I_alpha), 100 steps each: more than
  // two periods of the lowest rigid coupled mode (12.4 rad/s, the stiff-skin test below).
  // The panel is checked on the way under the skin's inertial loads and the spring moment,
  // with the static test's bound (stretch, bow, kink below 1e-5 of the skin's deflection).
  const FlexibleAirfoil fa = default_airfoil();
  const double omega_a = std::sqrt(fa.settings.k_alpha / fa.inertia);
  const double period = 2.0 * kPi / omega_a;
  const int steps_per_period = 100, steps = 3 * steps_per_period;
  const double dt = period / steps_per_period;
  BeamState st = rigid_body_state(fa, -1.15 * kPi / 180.0, Vec2::Zero());
  const IcecIntegrator icec(fa.model, NewtonOptions{1e-12, 30, {}});
  icec.initialize(st);
  const double e0 = energy(fa.model, st).total();
  double drift = 0.0, a_min = 1.0, a_max = -1.0, skin_strain_max = 0.0;
  double panel_ratio = 0.0, deflection_max = 0.0, stretch_max = 0.0, bow_max = 0.0, kink_max = 0.0;
  int iterations = 0;
  for (int n = 0; n < steps; ++n) {
    iterations += icec.step(st, dt).iterations;
    const Energy e = energy(fa.model, st);
    drift = std::max(drift, std::abs(e.total() / e0 - 1.0));
    const double alpha = -st.p[3 * fa.axis_node + 2];
    a_min = std::min(a_min, alpha);
    a_max = std::max(a_max, alpha);
    double skin = 0.0;
    for (int el : fa.skin_elements) skin += strain_energy(fa.model.elements[el], element_dofs(fa.model.elements[el], st.p));
    skin_strain_max = std::max(skin_strain_max, skin / e0);
    const PanelStrain ps = panel_strain(fa, st.p);
    const double d = ps.skin_deflection();
    deflection_max = std::max(deflection_max, d);
    stretch_max = std::max(stretch_max, std::abs(ps.stretch));
    bow_max = std::max(bow_max, ps.bow);
    kink_max = std::max(kink_max, std::abs(ps.kink));
    panel_ratio = std::max(panel_ratio, std::max({std::abs(ps.stretch), ps.bow, std::abs(ps.kink)}) / d);
  }
  std::printf("E0 %.6e, omega_alpha (uncoupled) %.4f, period %.5f, dt %.6f, %d steps to t = %.4f "
              "(%.2f Newton iterations/step): max |E/E0 - 1| %.3e; alpha %.4f .. %.4f deg after "
              "release; max skin strain energy / E0 %.4f; max skin deflection %.3e chord, max panel "
              "strain / deflection %.3e (stretch %.3e, bow %.3e, kink %.3e rad)\n",
              e0, omega_a, period, dt, steps, st.t, double(iterations) / steps, drift,
              a_min * 180 / kPi, a_max * 180 / kPi, skin_strain_max, deflection_max, panel_ratio,
              stretch_max, bow_max, kink_max);
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(panel_ratio, 1e-5);
}

TEST(FlexibleAirfoil, StiffSkinModesAreTheTypicalSection) {
  // With a skin 1e6 times stiffer the airfoil moves as a rigid body on its springs: the rigid
  // typical section (h up, theta anticlockwise, v = h + theta (x - x_ea)) has
  //   [[m, S], [S, I]] q'' + diag(k_h, k_alpha) q = 0,
  //   (m I - S^2) w^4 - (k_h I + k_alpha m) w^2 + k_h k_alpha = 0,
  // with m, S = sum m (x - x_ea), I (lumped, rotary inertias included) about the elastic axis.
  // The horizontal DOF couples through sum m (y - y_ea) = 0 (symmetric skin) and sits at
  // sqrt(k_s/m) = 1000; the skin and panel modes are >100 times higher, so the lowest two
  // differ from the section by (w/w_skin)^2 < 1e-4: bound 1e-3.
  FlexibleAirfoilSettings settings;
  settings.youngs_modulus *= 1e6;
  settings.panel_stiffness_ratio = 1e2;  // keeps the panel 100 times stiffer than the skin
  const FlexibleAirfoil fa = make_flexible_airfoil(naca0012(), settings);
  const std::vector<double> omega = natural_frequencies(fa.model, Eigen::VectorXd::Zero(fa.model.dofs()));
  const double m = fa.mass, S = fa.static_moment, I = fa.inertia;
  const double a = m * I - S * S, b = settings.k_h * I + settings.k_alpha * m,
               c = settings.k_h * settings.k_alpha;
  const double disc = std::sqrt(b * b - 4 * a * c);
  const double w1 = std::sqrt((b - disc) / (2 * a)), w2 = std::sqrt((b + disc) / (2 * a));
  double sy = 0.0;
  const Eigen::VectorXd lm = lumped_mass(fa.model);
  for (int i = 0; i < static_cast<int>(fa.model.nodes.size()); ++i)
    sy += lm[3 * i] * (fa.model.nodes[i].y() - fa.elastic_axis.y());
  std::printf("FE modes %.6f %.6f %.4f %.4f; typical section %.6f %.6f; sum m y %.3e\n", omega[0],
              omega[1], omega[2], omega[3], w1, w2, sy);
  EXPECT_NEAR(omega[0] / w1, 1.0, 1e-3);
  EXPECT_NEAR(omega[1] / w2, 1.0, 1e-3);

  // For the record: the paper's skin (E = 1e5) has modes near and below the rigid ones.
  const FlexibleAirfoil soft = default_airfoil();
  const std::vector<double> w_soft = natural_frequencies(soft.model, Eigen::VectorXd::Zero(soft.model.dofs()));
  std::printf("default skin, lowest modes: %.3f %.3f %.3f %.3f %.3f %.3f\n", w_soft[0], w_soft[1],
              w_soft[2], w_soft[3], w_soft[4], w_soft[5]);
}

}  // namespace
}  // namespace aeroel::structure
