#include "geom/coordinate_crossings.hpp"

#include <algorithm>
#include <cmath>

#include "geom/bounds.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

namespace {

void crossings(const NurbsCurve2& piece, int axis, double value, double tol, int depth, std::vector<double>& out) {
  const Box2 box = control_box(piece);
  if (value < box.min[axis] || value > box.max[axis]) return;
  const double a = piece.first_param(), b = piece.last_param();
  if (box.max[axis] - box.min[axis] <= 0.0) return;  // runs along the line
  constexpr int kMaxDepth = 50;
  // Monotone in the coordinate (control polygon monotone): one root at most; Newton from the
  // bracket's linear estimate, kept inside the bracket.
  bool increasing = true, decreasing = true;
  for (int i = 1; i < piece.size(); ++i) {
    const double d = piece.control_point(i)[axis] - piece.control_point(i - 1)[axis];
    increasing &= d >= 0.0;
    decreasing &= d <= 0.0;
  }
  if ((increasing || decreasing) || depth >= kMaxDepth || b - a <= tol) {
    const double fa = piece.evaluate(a)[axis] - value;
    const double fb = piece.evaluate(b)[axis] - value;
    if (fa * fb > 0.0) return;
    double lo = a, hi = b, flo = fa;
    double t = fa == fb ? 0.5 * (a + b) : a + (b - a) * fa / (fa - fb);
    for (int iter = 0; iter < 60; ++iter) {
      Vec2 d[2];
      piece.derivatives(t, 1, d);
      const double f = d[0][axis] - value;
      if (f == 0.0) break;
      (f * flo > 0.0 ? lo : hi) = t;
      if (f * flo > 0.0) flo = f;
      double next = d[1][axis] != 0.0 ? t - f / d[1][axis] : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
      if (std::abs(next - t) <= 1e-3 * tol) {
        t = next;
        break;
      }
      t = next;
    }
    out.push_back(t);
    return;
  }
  const auto [left, right] = split(piece, 0.5 * (a + b));
  crossings(left, axis, value, tol, depth + 1, out);
  crossings(right, axis, value, tol, depth + 1, out);
}

}  // namespace

std::vector<double> coordinate_crossings(const NurbsCurve2& c, int axis, double value, double parametric_tolerance) {
  std::vector<double> out;
  for (const auto& piece : bezier_segments(c)) crossings(piece, axis, value, parametric_tolerance, 0, out);
  std::sort(out.begin(), out.end());
  std::vector<double> distinct;
  for (double t : out) {
    if (distinct.empty() || t - distinct.back() > parametric_tolerance) distinct.push_back(t);
  }
  return distinct;
}

}  // namespace brep::geom
