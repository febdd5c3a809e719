#include "solver/structure/beam_element.h"

#include <cmath>
#include <numbers>

namespace aeroel::structure {

namespace {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // (-pi, pi]
  return a;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Places a 2x2 translational block G as [[G, -G], [-G, G]] on (u1, v1) and (u2, v2):
// the form of eq. (45) and (A4), since the element's geometry depends on d2 - d1 only.
void add_chord_block(const Eigen::Matrix2d& G, Mat6& K) {
  K.block<2, 2>(0, 0) += G;
  K.block<2, 2>(0, 3) -= G;
  K.block<2, 2>(3, 0) -= G;
  K.block<2, 2>(3, 3) += G;
}

}  // namespace

BeamElement make_element(int node1, int node2, const Vec2& X1, const Vec2& X2,
                         const BeamSection& section) {
  BeamElement el;
  el.node1 = node1;
  el.node2 = node2;
  el.X21 = X2 - X1;
  el.l0 = el.X21.norm();
  el.section = section;
  return el;
}

ElementKinematics kinematics(const BeamElement& element, const Vec6& p) {
  ElementKinematics kin;
  const Vec2 d21(p[3] - p[0], p[4] - p[1]);
  const Vec2 x21 = element.X21 + d21;
  kin.lc = x21.norm();
  kin.e = x21 / kin.lc;
  kin.b = Vec2(-kin.e.y(), kin.e.x());
  kin.alpha = std::atan2(cross(element.X21, x21), element.X21.dot(x21));  // eq. (29)
  // Eq. (28) written as (lc^2 - l0^2)/(lc + l0): no cancellation for small strains.
  const double l0 = element.l0;
  kin.local[0] = (x21.squaredNorm() - l0 * l0) / (kin.lc + l0);
  kin.local[1] = wrap_angle(p[2] - kin.alpha);  // eq. (27)
  kin.local[2] = wrap_angle(p[5] - kin.alpha);
  return kin;
}

Mat3 local_stiffness(const BeamElement& element) {
  const double l0 = element.l0;
  const double k_axial = element.section.EA / l0;
  const double k_bend = 2.0 * element.section.EI / l0;
  Mat3 K;
  K << k_axial, 0.0, 0.0,
       0.0, 2.0 * k_bend, k_bend,
       0.0, k_bend, 2.0 * k_bend;
  return K;
}

Vec3 local_forces(const BeamElement& element, const ElementKinematics& kin) {
  return local_stiffness(element) * kin.local;
}

Mat36 transformation(const ElementKinematics& kin) {
  // Eq. (37)-(40): du_L = e^T dd21, dalpha = b^T dd21 / lc, dthL = dtheta - dalpha.
  const Vec2 bl = kin.b / kin.lc;
  Mat36 T;
  T << -kin.e.x(), -kin.e.y(), 0.0, kin.e.x(), kin.e.y(), 0.0,
       bl.x(), bl.y(), 1.0, -bl.x(), -bl.y(), 0.0,
       bl.x(), bl.y(), 0.0, -bl.x(), -bl.y(), 1.0;
  return T;
}

Vec6 internal_force(const BeamElement& element, const Vec6& p) {
  const ElementKinematics kin = kinematics(element, p);
  return transformation(kin).transpose() * local_forces(element, kin);
}

Mat6 tangent_stiffness(const BeamElement& element, const Vec6& p) {
  const ElementKinematics kin = kinematics(element, p);
  const Vec3 fL = local_forces(element, kin);
  const Mat36 T = transformation(kin);
  Mat6 K = T.transpose() * local_stiffness(element) * T;
  // Eq. (46): the 2x2 non-zero part of the 3x3 block.
  const double lc = kin.lc;
  const Eigen::Matrix2d G = (fL[0] / lc) * kin.b * kin.b.transpose() +
                            ((fL[1] + fL[2]) / (lc * lc)) *
                                (kin.e * kin.b.transpose() + kin.b * kin.e.transpose());
  add_chord_block(G, K);
  return K;
}

double strain_energy(const BeamElement& element, const Vec6& p) {
  const ElementKinematics kin = kinematics(element, p);
  return 0.5 * kin.local.dot(local_forces(element, kin));
}

Vec6 midpoint_internal_force(const BeamElement& element, const Vec6& p_t, const Vec6& p_next,
                             Mat6* tangent) {
  const ElementKinematics k0 = kinematics(element, p_t);
  const ElementKinematics k1 = kinematics(element, p_next);
  const Vec3 f_av = 0.5 * (local_forces(element, k0) + local_forces(element, k1));
  const double n_av = f_av[0];
  const double m_sum = f_av[1] + f_av[2];

  // Rotation of the chord over the step, exact for any angle below pi.
  const double dalpha = std::atan2(cross(k0.e, k1.e), k0.e.dot(k1.e));
  const double c = std::cos(dalpha);
  const double s = std::sin(dalpha);
  // Eq. (49) diagonal of D: dalpha/sin(dalpha) (rotation rows) and 2/(1 + cos dalpha) (axial
  // row), with their derivatives in dalpha; a series below 1e-4 rad where 0/0 looms.
  double d_rot, d_rot_prime;
  if (std::abs(dalpha) < 1e-4) {
    d_rot = 1.0 + dalpha * dalpha / 6.0;
    d_rot_prime = dalpha / 3.0;
  } else {
    d_rot = dalpha / s;
    d_rot_prime = (s - dalpha * c) / (s * s);
  }
  const double inv_1pc = 1.0 / (1.0 + c);

  // Rows of the midpoint transformation [D T0_mid + I_bar] acting on d21:
  //   du_L    = g_u^T dd21,  g_u = (e_t + e_next)/(1 + cos dalpha)           (exact)
  //   dalpha  = g_a^T dd21,  g_a = (dalpha/sin dalpha)(b_t + b_next)/(l_t + l_next) (exact)
  // T0_mid averages e and b and uses the mean length (l_t + l_next)/2; averaging b/l instead
  // would make f_mid^T dp differ from the strain energy change at second order in the
  // stretch, and the scheme would no longer conserve energy exactly.
  const Vec2 e_sum = k0.e + k1.e;
  const Vec2 b_sum = k0.b + k1.b;
  const double l_sum = k0.lc + k1.lc;
  const Vec2 g_u = e_sum * inv_1pc;
  const Vec2 g_a = (d_rot / l_sum) * b_sum;

  const Vec2 f_chord = n_av * g_u - m_sum * g_a;  // force on node 2; node 1 gets minus it
  Vec6 f;
  f << -f_chord, f_av[1], f_chord, f_av[2];

  if (tangent) {
    // Eq. (A3): K_1 = B_mid^T (K_l T_next)/2, B_mid the 3x6 midpoint transformation.
    Mat36 B_mid;
    B_mid << -g_u.x(), -g_u.y(), 0.0, g_u.x(), g_u.y(), 0.0,
             g_a.x(), g_a.y(), 1.0, -g_a.x(), -g_a.y(), 0.0,
             g_a.x(), g_a.y(), 0.0, -g_a.x(), -g_a.y(), 1.0;
    Mat6 K = 0.5 * B_mid.transpose() * local_stiffness(element) * transformation(k1);

    // Eq. (A4)-(A7): derivative of B_mid^T at fixed averaged local forces, using
    // d e_next = b_next b_next^T/l_next, d b_next = -e_next b_next^T/l_next,
    // d l_next = e_next^T and d dalpha = b_next^T/l_next (all per dd21 at t + dt).
    const double l1 = k1.lc;
    const Eigen::RowVector2d dalpha_dx = k1.b.transpose() / l1;
    // "A" (axial part) and "C" of the paper: N_av d g_u.
    const Eigen::Matrix2d dg_u = inv_1pc * k1.b * dalpha_dx +
                                 (s * inv_1pc * inv_1pc) * e_sum * dalpha_dx;
    // "A" (moment part) and "B": d g_a.
    const Eigen::Matrix2d dg_a = (d_rot_prime / l_sum) * b_sum * dalpha_dx +
                                 (d_rot / l_sum) * (-k1.e * dalpha_dx) -
                                 (d_rot / (l_sum * l_sum)) * b_sum * k1.e.transpose();
    add_chord_block(n_av * dg_u - m_sum * dg_a, K);
    *tangent = K;
  }
  return f;
}

}  // namespace aeroel::structure
