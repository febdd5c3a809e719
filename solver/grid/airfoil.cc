#include "solver/grid/airfoil.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aeroel::grid {

namespace {

// Natural cubic spline second derivatives of values y over knots s (Thomas algorithm).
std::vector<Vec2> natural_spline(const std::vector<double>& s, const std::vector<Vec2>& y) {
  const size_t n = s.size();
  std::vector<Vec2> m(n, Vec2::Zero());
  if (n < 3) return m;
  std::vector<double> diag(n, 1.0), upper(n, 0.0);
  std::vector<Vec2> rhs(n, Vec2::Zero());
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = s[i] - s[i - 1], h1 = s[i + 1] - s[i];
    const double lower = h0 / 6.0;
    diag[i] = (h0 + h1) / 3.0;
    upper[i] = h1 / 6.0;
    rhs[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
    // Eliminate the sub-diagonal against the previous row.
    const double f = lower / diag[i - 1];
    diag[i] -= f * upper[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  for (size_t i = n - 2; i >= 1; --i) m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
  return m;
}

}  // namespace

Airfoil::Airfoil(std::vector<Vec2> points) : points_(std::move(points)) {
  s_.assign(points_.size(), 0.0);
  for (size_t i = 1; i < points_.size(); ++i) s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
  second_ = natural_spline(s_, points_);
  // Leading edge: minimum x of the spline, refined by golden-section search around the
  // knot of minimum x.
  size_t i_min = 0;
  for (size_t i = 1; i < points_.size(); ++i)
    if (points_[i].x() < points_[i_min].x()) i_min = i;
  double lo = s_[i_min > 0 ? i_min - 1 : 0], hi = s_[std::min(i_min + 1, s_.size() - 1)];
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 100; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (point_at(a).x() < point_at(b).x()) {
      hi = b;
    } else {
      lo = a;
    }
  }
  s_le_ = 0.5 * (lo + hi);
}

Vec2 Airfoil::point_at(double s) const {
  s = std::clamp(s, 0.0, s_.back());
  const size_t i = std::min<size_t>(
      std::upper_bound(s_.begin(), s_.end(), s) - s_.begin(), s_.size() - 1);
  const size_t i0 = i - 1;
  const double h = s_[i] - s_[i0];
  const double a = (s_[i] - s) / h, b = (s - s_[i0]) / h;
  return a * points_[i0] + b * points_[i] +
         ((a * a * a - a) * second_[i0] + (b * b * b - b) * second_[i]) * (h * h / 6.0);
}

Airfoil naca4(const std::string& digits, int points_per_side) {
  const double m = (digits[0] - '0') / 100.0;
  const double p = (digits[1] - '0') / 10.0;
  const double t = std::stoi(digits.substr(2, 2)) / 100.0;
  auto surface = [&](double x, double side) {
    const double yt = 5.0 * t *
                      (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                       0.2843 * x * x * x - 0.1036 * x * x * x * x);
    double yc = 0.0, slope = 0.0;
    if (m > 0.0) {
      if (x < p) {
        yc = m / (p * p) * (2.0 * p * x - x * x);
        slope = 2.0 * m / (p * p) * (p - x);
      } else {
        yc = m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
        slope = 2.0 * m / ((1 - p) * (1 - p)) * (p - x);
      }
    }
    const double theta = std::atan(slope);
    return Vec2(x - side * yt * std::sin(theta), yc + side * yt * std::cos(theta));
  };
  std::vector<Vec2> pts;
  const int n = points_per_side - 1;
  for (int i = 0; i <= n; ++i) {  // upper: trailing edge to leading edge
    const double x = 0.5 * (1.0 + std::cos(std::numbers::pi * i / n));
    pts.push_back(surface(x, 1.0));
  }
  for (int i = 1; i <= n; ++i) {  // lower: leading edge to trailing edge
    const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * i / n));
    pts.push_back(surface(x, -1.0));
  }
  return Airfoil(std::move(pts));
}

}  // namespace aeroel::grid
