// Unit tests of the corotational element, eq. (26)-(49): internal force against the energy
// gradient, K_T (35) and the ICEC tangent (A2)-(A7) against central finite differences,
// the exact energy identity of the midpoint force (48), and rigid-body invariance.
#include "solver/structure/beam_element.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace aeroel::structure {
namespace {

constexpr double kPi = std::numbers::pi;

// A random element and a configuration: rigid rotation phi in [-pi, pi], a translation, and
// a small elastic deformation (stretch up to 2%, local rotations up to 0.2 rad).
struct Config {
  BeamElement element;
  Vec6 p;
};

Vec6 configuration(const Vec2& X1, const Vec2& X2, double phi, const Vec2& shift, double stretch,
                   double thL1, double thL2) {
  const Eigen::Rotation2Dd R(phi);
  const Vec2 x1 = X1 + shift;
  const Vec2 x2 = x1 + (1.0 + stretch) * (R * (X2 - X1));
  Vec6 p;
  p << x1 - X1, phi + thL1, x2 - X2, phi + thL2;
  return p;
}

Config random_config(std::mt19937& rng, double phi_max = kPi) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec2 X1(u(rng), u(rng));
  const double len = 1.0 + 0.5 * u(rng);
  const double dir = kPi * u(rng);
  const Vec2 X2 = X1 + len * Vec2(std::cos(dir), std::sin(dir));
  // EA/EI of order 10: both axial and bending terms are visible in a relative norm.
  const BeamSection section{20.0 + 5.0 * u(rng), 2.0 + u(rng), 1.0, 0.0};
  Config c{make_element(0, 1, X1, X2, section), Vec6::Zero()};
  c.p = configuration(X1, X2, phi_max * u(rng), Vec2(u(rng), u(rng)), 0.02 * u(rng),
                      0.2 * u(rng), 0.2 * u(rng));
  return c;
}

// Central-difference Jacobian of g at p; step h is small against the element length (~1)
// so truncation (h^2 ~ 1e-12) and round-off (1e-16/h ~ 1e-10) both sit far below 1e-6.
template <class G>
Mat6 fd_jacobian(G&& g, const Vec6& p, double h = 1e-6) {
  Mat6 J;
  for (int j = 0; j < 6; ++j) {
    Vec6 plus = p, minus = p;
    plus[j] += h;
    minus[j] -= h;
    J.col(j) = (g(plus) - g(minus)) / (2.0 * h);
  }
  return J;
}

double relative_difference(const Mat6& a, const Mat6& b) { return (a - b).norm() / b.norm(); }

TEST(BeamElement, InternalForceIsGradientOfStrainEnergy) {
  std::mt19937 rng(1);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Config c = random_config(rng);
    // f_i = T^T f_L (31) must be dU/dp of U = 1/2 p_L^T K_l p_L.
    Vec6 grad;
    const double h = 1e-6;
    for (int j = 0; j < 6; ++j) {
      Vec6 plus = c.p, minus = c.p;
      plus[j] += h;
      minus[j] -= h;
      grad[j] = (strain_energy(c.element, plus) - strain_energy(c.element, minus)) / (2.0 * h);
    }
    const Vec6 f = internal_force(c.element, c.p);
    worst = std::max(worst, (f - grad).norm() / f.norm());
    EXPECT_LT((f - grad).norm() / f.norm(), 1e-6) << "trial " << trial;
  }
  std::printf("worst relative difference f_i vs dU/dp: %.2e\n", worst);
}

TEST(BeamElement, TangentStiffnessMatchesFiniteDifferences) {
  std::mt19937 rng(2);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Config c = random_config(rng);
    const Mat6 K = tangent_stiffness(c.element, c.p);
    const Mat6 K_fd = fd_jacobian([&](const Vec6& q) { return internal_force(c.element, q); }, c.p);
    // Tolerance of the issue: relative 1e-6 (Frobenius).
    worst = std::max(worst, relative_difference(K, K_fd));
    EXPECT_LT(relative_difference(K, K_fd), 1e-6) << "trial " << trial;
  }
  std::printf("worst relative difference K_T vs finite differences: %.2e\n", worst);
}

TEST(BeamElement, RigidMotionGivesNoInternalForce) {
  const BeamSection section{1e6, 1.0, 1.0, 0.0};
  const Vec2 X1(0.3, -0.2), X2(1.1, 0.4);
  const BeamElement el = make_element(0, 1, X1, X2, section);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 2.0 * kPi);
  std::vector<double> angles{0.0, 0.5 * kPi, kPi, 1.5 * kPi, 2.0 * kPi, -kPi};
  for (int i = 0; i < 20; ++i) angles.push_back(u(rng));
  for (double phi : angles) {
    const Vec6 p = configuration(X1, X2, phi, Vec2(3.0, -7.0), 0.0, 0.0, 0.0);
    // Bound of the issue: 1e-10 EA.
    EXPECT_LT(internal_force(el, p).lpNorm<Eigen::Infinity>(), 1e-10 * section.EA) << "phi " << phi;
  }
}

TEST(BeamElement, LocalRotationsStaySmallAfterManyTurns) {
  // Nodes that have turned through three revolutions plus a small bend.
  const BeamElement el = make_element(0, 1, Vec2(0, 0), Vec2(1, 0), BeamSection{1e4, 10, 1, 0});
  const double turns = 6.0 * kPi + 0.3;
  const Vec6 p = configuration(Vec2(0, 0), Vec2(1, 0), turns, Vec2::Zero(), 0.0, 0.01, -0.02);
  const ElementKinematics kin = kinematics(el, p);
  EXPECT_NEAR(kin.local[1], 0.01, 1e-12);
  EXPECT_NEAR(kin.local[2], -0.02, 1e-12);
}

// A step of the ICEC scheme: p_next = p_t plus a further rigid rotation dphi, stretch and bend.
struct StepPair {
  BeamElement element;
  Vec6 p_t, p_next;
};

StepPair random_step(std::mt19937& rng, double dalpha_max) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Config c = random_config(rng);
  const BeamElement& el = c.element;
  const double alpha_next = kinematics(el, c.p).alpha + dalpha_max * u(rng);
  const double chord_angle = std::atan2(el.X21.y(), el.X21.x()) + alpha_next;
  const Vec2 x21_next =
      el.l0 * (1.0 + 0.02 * u(rng)) * Vec2(std::cos(chord_angle), std::sin(chord_angle));
  const Vec2 d1_next = c.p.head<2>() + 0.05 * Vec2(u(rng), u(rng));
  const Vec2 d2_next = d1_next + x21_next - el.X21;
  StepPair s{el, c.p, Vec6::Zero()};
  s.p_next << d1_next, alpha_next + 0.2 * u(rng), d2_next, alpha_next + 0.2 * u(rng);
  return s;
}

TEST(BeamElement, MidpointForceChangesStrainEnergyExactly) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const StepPair s = random_step(rng, trial < 10 ? 0.5 : 1e-6);
    const Vec6 f = midpoint_internal_force(s.element, s.p_t, s.p_next);
    const double dU = strain_energy(s.element, s.p_next) - strain_energy(s.element, s.p_t);
    const double scale = strain_energy(s.element, s.p_next) + strain_energy(s.element, s.p_t);
    // Eq. (47) with exact D (49): f_mid^T dp = dU to round-off.
    EXPECT_LT(std::abs(f.dot(s.p_next - s.p_t) - dU), 1e-12 * scale) << "trial " << trial;
  }
}

TEST(BeamElement, MidpointForceReducesToInternalForceWithoutMotion) {
  std::mt19937 rng(5);
  const Config c = random_config(rng);
  const Vec6 f = midpoint_internal_force(c.element, c.p, c.p);
  EXPECT_LT((f - internal_force(c.element, c.p)).norm(), 1e-12 * f.norm());
}

TEST(BeamElement, IcecTangentMatchesFiniteDifferences) {
  // The tangent is our exact derivative of f_mid (see beam_element.cc); the paper's printed
  // (A5)-(A7) are the same terms up to the averaging of b/l (docs/structure.md), so an
  // exact match here is what makes Newton converge quadratically.
  std::mt19937 rng(6);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const StepPair s = random_step(rng, trial < 10 ? 0.5 : 1e-5);
    Mat6 K;
    midpoint_internal_force(s.element, s.p_t, s.p_next, &K);
    const Mat6 K_fd = fd_jacobian(
        [&](const Vec6& q) { return midpoint_internal_force(s.element, s.p_t, q); }, s.p_next);
    worst = std::max(worst, relative_difference(K, K_fd));
    EXPECT_LT(relative_difference(K, K_fd), 1e-6) << "trial " << trial;
  }
  std::printf("worst relative difference ICEC tangent vs finite differences: %.2e\n", worst);
}

}  // namespace
}  // namespace aeroel::structure
