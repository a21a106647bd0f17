#include "connect/knot_continuity.hpp"

#include <algorithm>
#include <utility>

namespace brep::connect {

using geom::Direction;

Following following(const geom::NurbsSurface& s, Direction d, int c, int j) {
  const std::vector<double>& k = s.knots(d);
  const int p = s.degree(d);
  const double knot = k[static_cast<std::size_t>(c + 1)];
  const double h_r = k[static_cast<std::size_t>(c + p + 1)] - knot, h_l = knot - k[static_cast<std::size_t>(c)];
  auto weight = [&](int along) { return d == Direction::kU ? s.weight(along, j) : s.weight(j, along); };
  const double a0 = weight(c + 1) / weight(c) / h_r, b0 = weight(c - 1) / weight(c) / h_l;
  return {.next = a0 / (a0 + b0), .previous = b0 / (a0 + b0)};
}

std::vector<int> full_multiplicity_points(const geom::NurbsSurface& s, Direction d) {
  const std::vector<double>& k = s.knots(d);
  const int p = s.degree(d), n = s.count(d);
  std::vector<int> out;
  if (p < 2) return out;
  // Knot index r starts an interior knot run of multiplicity p: the point at it is r - 1.
  for (int r = p + 1; r + p <= n; ++r) {
    const std::size_t i = static_cast<std::size_t>(r);
    if (k[i - 1] < k[i] && k[i + static_cast<std::size_t>(p) - 1] == k[i] && k[i + static_cast<std::size_t>(p)] > k[i]) {
      out.push_back(r - 1);
    }
  }
  return out;
}

KnotContinuityMap knot_continuity_map(const geom::NurbsSurface& s) {
  const int cu = s.count_u(), cv = s.count_v();
  const std::vector<int> fu = full_multiplicity_points(s, Direction::kU);
  const std::vector<int> fv = full_multiplicity_points(s, Direction::kV);
  std::vector<int> row_index(static_cast<std::size_t>(cu), -1), column_index(static_cast<std::size_t>(cv), -1);
  KnotContinuityMap out;
  for (int i = 0; i < cu; ++i) {
    if (std::binary_search(fu.begin(), fu.end(), i)) continue;
    row_index[static_cast<std::size_t>(i)] = out.rows++;
  }
  for (int j = 0; j < cv; ++j) {
    if (std::binary_search(fv.begin(), fv.end(), j)) continue;
    column_index[static_cast<std::size_t>(j)] = out.columns++;
  }
  using Terms = std::vector<std::pair<int, double>>;
  // Point (i, j) of a free row in terms of free points: itself, or its v neighbours.
  auto in_row = [&](int i, int j) -> Terms {
    const int r = row_index[static_cast<std::size_t>(i)];
    if (column_index[static_cast<std::size_t>(j)] >= 0) return {{r * out.columns + column_index[static_cast<std::size_t>(j)], 1.0}};
    const Following f = following(s, Direction::kV, j, i);
    return {{r * out.columns + column_index[static_cast<std::size_t>(j) + 1], f.next},
            {r * out.columns + column_index[static_cast<std::size_t>(j) - 1], f.previous}};
  };
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < cu; ++i) {
    for (int j = 0; j < cv; ++j) {
      const int point = i * cv + j;
      if (row_index[static_cast<std::size_t>(i)] >= 0) {
        for (auto [k, share] : in_row(i, j)) t.emplace_back(point, k, share);
        continue;
      }
      const Following f = following(s, Direction::kU, i, j);
      for (auto [k, share] : in_row(i + 1, j)) t.emplace_back(point, k, f.next * share);
      for (auto [k, share] : in_row(i - 1, j)) t.emplace_back(point, k, f.previous * share);
    }
  }
  out.map = Eigen::SparseMatrix<double>(cu * cv, out.rows * out.columns);
  out.map.setFromTriplets(t.begin(), t.end());
  return out;
}

}  // namespace brep::connect
