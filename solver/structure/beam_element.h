// Two-node corotational beam element (paper sec. III.B, eq. 23-49 and Appendix A2-A7;
// Crisfield, "Non-linear Finite Element Analysis of Solids and Structures", vol. 1 ch. 7).
//
// Storage and conventions
// - Global element displacements p = {u1, v1, theta1, u2, v2, theta2} (eq. 23): nodal
//   translations from the initial position and total cross-section rotations, anticlockwise
//   positive.
// - The paper writes the local deformations as the 6-vector p_L = {0, 0, thL1, u_L, 0, thL2}
//   (eq. 26) and T as a 6x6 matrix with three zero rows (eq. 40). We keep only the non-zero
//   rows, in the order (u_L, thL1, thL2), so T is 3x6 and f_L = {N, M1, M2} (eq. 44).
// - The element's rigid rotation alpha (eq. 29) is taken from atan2 of the cross and dot
//   products of the initial and current chords, so it is exact for any angle; the local
//   rotations thL = theta - alpha (eq. 27) are wrapped to (-pi, pi], which keeps them small
//   when the nodes have turned through several revolutions (flying beam).
// - Units: the element is unit-consistent (EA in force, EI in force x length^2, ...). The
//   "structure" case kind feeds it SI values.
#pragma once

#include <Eigen/Core>

namespace aeroel::structure {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;

// Section and material of one element, per unit length.
struct BeamSection {
  double EA = 0.0;    // axial stiffness
  double EI = 0.0;    // bending stiffness
  double rhoA = 0.0;  // mass per unit length
  double rhoI = 0.0;  // rotary inertia per unit length
};

// Element geometry that never changes: the initial chord X21 = X2 - X1 and its length l0.
struct BeamElement {
  int node1 = 0;
  int node2 = 0;
  Vec2 X21 = Vec2::Zero();
  double l0 = 0.0;
  BeamSection section;
};

BeamElement make_element(int node1, int node2, const Vec2& X1, const Vec2& X2,
                         const BeamSection& section);

// The corotated frame and local deformations of an element in configuration p.
struct ElementKinematics {
  double lc = 0.0;              // current length
  Vec2 e = Vec2::Zero();        // unit chord, eq. (41)
  Vec2 b = Vec2::Zero();        // unit normal, e rotated by +90 degrees, eq. (41)
  double alpha = 0.0;           // rigid rotation from the initial chord, eq. (29), in (-pi, pi]
  Vec3 local = Vec3::Zero();    // (u_L, thL1, thL2), eq. (27)-(28)
};

ElementKinematics kinematics(const BeamElement& element, const Vec6& p);

// Eq. (44): f_L = K_l p_L with K_l = diag(EA/l0, 2EI/l0 [[2,1],[1,2]]).
Mat3 local_stiffness(const BeamElement& element);
Vec3 local_forces(const BeamElement& element, const ElementKinematics& kin);

// Eq. (40): delta p_L = T delta p, rows (u_L, thL1, thL2).
Mat36 transformation(const ElementKinematics& kin);

// Eq. (31): f_i = T^T f_L.
Vec6 internal_force(const BeamElement& element, const Vec6& p);

// Eq. (35), (45)-(46): K_T = T^T K_l T + K_tsigma.
Mat6 tangent_stiffness(const BeamElement& element, const Vec6& p);

// Strain energy 1/2 p_L^T K_l p_L of the corotated linear element.
double strain_energy(const BeamElement& element, const Vec6& p);

// ICEC midpoint internal force, eq. (48)-(49), between configurations p_t and p_next:
//   f_mid = [D T0_mid + I_bar]^T (f_L,t + f_L,next)/2,
// built so that f_mid^T (p_next - p_t) equals the exact change of strain energy
// (docs/structure.md derives it). `tangent`, if given, receives d f_mid / d p_next,
// the ICEC tangent of eq. (A2)-(A7).
Vec6 midpoint_internal_force(const BeamElement& element, const Vec6& p_t, const Vec6& p_next,
                             Mat6* tangent = nullptr);

}  // namespace aeroel::structure
