// Airfoil surface geometry: NACA 4-digit sections and arbitrary coordinates, held as a
// closed curve in Selig order (trailing edge, upper surface, leading edge, lower surface,
// trailing edge) with chord 1 along x and the leading edge at x = 0 (method notes sec. 2).
//
// The curve is a cubic spline in cumulative chord length through the given points, so a
// grid can place its surface points anywhere along it (`point_at`). Input checks (enough
// points, closed, orientation, no self-intersection) belong to the api layer; the solver
// assumes a valid curve.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace aeroel::grid {

using Vec2 = Eigen::Vector2d;

class Airfoil {
 public:
  // Points in Selig order; the first and last are the trailing edge.
  explicit Airfoil(std::vector<Vec2> points);

  // Position at arc-length parameter s in [0, length()], s = 0 at the trailing edge on the
  // upper surface, increasing over the leading edge to the lower trailing edge.
  Vec2 point_at(double s) const;
  double length() const { return s_.back(); }
  // Parameter of the leading edge (the point of minimum x).
  double leading_edge_s() const { return s_le_; }
  const std::vector<Vec2>& points() const { return points_; }

 private:
  std::vector<Vec2> points_;
  std::vector<double> s_;         // knots: cumulative chord length
  std::vector<Vec2> second_;      // spline second derivatives at the knots
  double s_le_ = 0.0;
};

// NACA 4-digit thickness and camber (Abbott & von Doenhoff), with the closed trailing edge
// of the -0.1036 x^4 coefficient; `points_per_side` cosine-spaced stations per surface.
Airfoil naca4(const std::string& digits, int points_per_side = 201);

}  // namespace aeroel::grid
