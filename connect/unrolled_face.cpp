#include "connect/unrolled_face.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/knot_continuity.hpp"

namespace brep::connect {

namespace {

using geom::NurbsSurface;
using geom::Vec4;

// Columns of the first copy of an unrolled surface: the copies share the seam column.
int copy_columns(const NurbsSurface& u) { return (u.count_u() + 1) / 2; }

}  // namespace

bool closed_in_u(const NurbsSurface& s, double tol) {
  geom::Vec3 lo = s.control_point(0, 0), hi = lo;
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) {
      lo = lo.cwiseMin(s.control_point(i, j));
      hi = hi.cwiseMax(s.control_point(i, j));
    }
  }
  const double reach = tol * (hi - lo).norm();
  for (int j = 0; j < s.count_v(); ++j) {
    if ((s.control_point(0, j) - s.control_point(s.count_u() - 1, j)).norm() > reach) return false;
    if (std::abs(s.weight(0, j) - s.weight(s.count_u() - 1, j)) > 1e-12 * s.weight(0, j)) return false;
  }
  return true;
}

NurbsSurface unrolled(const NurbsSurface& s, double tol) {
  if (!closed_in_u(s, tol)) {
    throw Error(ErrorCode::kInvalidArgument, "connection: the face does not close on itself in u (its first and last "
                                             "columns of control points differ), so no loop can run around it");
  }
  const int p = s.degree_u(), n = s.count_u();
  const double period = s.last_u() - s.first_u();
  const std::vector<double>& k = s.knots_u();
  // First copy's knots without its last one, then the second copy's interior and end shifted.
  std::vector<double> knots(k.begin(), k.end() - 1);
  for (std::size_t i = static_cast<std::size_t>(p) + 1; i < k.size(); ++i) knots.push_back(k[i] + period);
  std::vector<Vec4> points;
  for (int copy = 0; copy < 2; ++copy) {
    for (int i = copy == 0 ? 0 : 1; i < n; ++i) {
      for (int j = 0; j < s.count_v(); ++j) points.push_back(s.homogeneous_point(i, j));
    }
  }
  return NurbsSurface::from_homogeneous(p, s.degree_v(), std::move(knots), s.knots_v(), 2 * n - 1, s.count_v(),
                                        std::move(points));
}

BaseFace unrolled_face(const BaseFace& face, double tol) {
  const double range = face.surface.last_u() - face.surface.first_u();
  if (std::abs(face.period_u - range) > 1e-12 * range) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("connection: a face's period {} is not its u range {}",
                                                         face.period_u, range));
  }
  BaseFace out = face;
  out.surface = unrolled(face.surface, tol);
  double lo = face.polygon.front().x();
  for (const geom::Vec2& v : face.polygon) lo = std::min(lo, v.x());
  const double shift = -range * std::floor((lo - face.surface.first_u()) / range);
  for (geom::Vec2& v : out.polygon) v.x() += shift;
  // Held in both copies.
  for (const geom::NurbsCurve2& c : face.held) {
    std::vector<geom::Vec2> points = c.control_points();
    for (geom::Vec2& p : points) p.x() += range;
    out.held.emplace_back(c.degree(), c.knots(), std::move(points), c.weights());
  }
  return out;
}

NurbsSurface first_copy(const NurbsSurface& u) {
  const int n = copy_columns(u), p = u.degree_u();
  // The first n + p knots and the seam's once more: the knot vector of n columns.
  std::vector<double> knots(u.knots_u().begin(), u.knots_u().begin() + n + p);
  knots.push_back(knots.back());
  std::vector<Vec4> points(u.homogeneous_points().begin(), u.homogeneous_points().begin() + n * u.count_v());
  return NurbsSurface::from_homogeneous(p, u.degree_v(), std::move(knots), u.knots_v(), n, u.count_v(), std::move(points));
}

std::vector<double> twin_knots(const NurbsSurface& u, double period, const std::vector<double>& knots) {
  const double seam = u.first_u() + period;
  // Each knot taken into the first copy, once: the second copy's twin of a first-copy knot k is
  // k + period, and a knot asked for in both copies must not come back as two knots an ulp apart.
  std::vector<double> first;
  for (double k : knots) first.push_back(k < seam ? k : k - period);
  std::sort(first.begin(), first.end());
  std::vector<double> out;
  for (double k : first) {
    if (!out.empty() && k - out.back() <= 1e-12 * period) continue;
    out.push_back(k);
  }
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) out.push_back(out[i] + period);
  return out;
}

Eigen::SparseMatrix<double> unrolled_map(const NurbsSurface& u) {
  const int n = copy_columns(u), m = u.count_v();
  if (n < 4) throw Error(ErrorCode::kInvalidArgument, "connection: a closed face needs at least 4 columns of control points");
  const int seam_column = n - 1;
  // The first copy's points at its own knots of full multiplicity (a rational circle's quarter
  // points) follow their neighbours (knot_continuity_map); the unknowns are the rest of its
  // points less the seam's two columns (its first and last, never at such a knot).
  const KnotContinuityMap inner = knot_continuity_map(first_copy(u));
  const Eigen::SparseMatrix<double, Eigen::RowMajor> shares = inner.map;
  const int unknowns = (inner.rows - 2) * inner.columns;
  std::vector<Eigen::Triplet<double>> t;
  // Point (c, j) of the first copy, c in 1 .. n - 2, times `share`, into full row `row`.
  auto add = [&](int row, int c, int j, double share) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(shares, c * m + j); it; ++it) {
      t.emplace_back(row, static_cast<int>(it.col()) - inner.columns, share * it.value());
    }
  };
  for (int i = 0; i < u.count_u(); ++i) {
    const int physical = i < n ? i : i - seam_column;  // the first copy's column
    for (int j = 0; j < m; ++j) {
      const int row = i * m + j;
      if (physical != 0 && physical != seam_column) {
        add(row, physical, j, 1.0);
        continue;
      }
      // The seam, a knot of full multiplicity where the copies meet: C1 as the face is there.
      const Following f = following(u, geom::Direction::kU, seam_column, j);
      add(row, 1, j, f.next);
      add(row, n - 2, j, f.previous);
    }
  }
  Eigen::SparseMatrix<double> out(u.count_u() * m, unknowns);
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

}  // namespace brep::connect
