#include "render/trim_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace brep::render {

TrimGrid::TrimGrid(const CsgTree2D& region, const geom::Box2& domain, double tol, int cells)
    : exact_(region), region_(&region), box_(domain), n_(std::max(1, cells)), tol_(tol),
      cells_(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_), Cell::kOut) {
  const geom::Vec2 size = box_.extent().cwiseMax(geom::Vec2::Constant(1e-300));
  auto cell_of = [&](const geom::Vec2& p) {
    const geom::Vec2 f = (p - box_.min).cwiseQuotient(size) * n_;
    return std::array<int, 2>{std::clamp(static_cast<int>(std::floor(f.x())), 0, n_ - 1),
                              std::clamp(static_cast<int>(std::floor(f.y())), 0, n_ - 1)};
  };
  // Cells a trim passes through, by dense samples, dilated by one cell so that the curve
  // between samples is covered too.
  std::vector<char> near(cells_.size(), 0);
  for (const CsgNode& node : region.nodes()) {
    const std::vector<geom::Vec2> samples = node.loop.sample_points(48);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto a = cell_of(samples[k]);
      const auto b = cell_of(samples[(k + 1) % samples.size()]);
      for (int i = std::min(a[0], b[0]) - 1; i <= std::max(a[0], b[0]) + 1; ++i) {
        for (int j = std::min(a[1], b[1]) - 1; j <= std::max(a[1], b[1]) + 1; ++j) {
          if (i >= 0 && j >= 0 && i < n_ && j < n_) near[static_cast<std::size_t>(j * n_ + i)] = 1;
        }
      }
    }
  }
  // One exact classification per connected run of cells away from the trims.
  std::vector<char> done(cells_.size(), 0);
  std::vector<int> stack;
  for (int start = 0; start < n_ * n_; ++start) {
    const auto s = static_cast<std::size_t>(start);
    if (done[s]) continue;
    if (near[s]) {
      cells_[s] = Cell::kNearTrim;
      done[s] = 1;
      continue;
    }
    const geom::Vec2 centre = box_.min + size.cwiseProduct(geom::Vec2((start % n_ + 0.5) / n_, (start / n_ + 0.5) / n_));
    const Cell state = exact_contains(centre) ? Cell::kIn : Cell::kOut;
    stack = {start};
    done[s] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      cells_[static_cast<std::size_t>(c)] = state;
      const int i = c % n_, j = c / n_;
      for (const auto [di, dj] : {std::array<int, 2>{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= n_ || b >= n_) continue;
        const auto k = static_cast<std::size_t>(b * n_ + a);
        if (done[k] || near[k]) continue;
        done[k] = 1;
        stack.push_back(b * n_ + a);
      }
    }
  }
}

bool TrimGrid::outside(const geom::Box2& rect) const {
  if (region_ == nullptr) return false;
  const geom::Vec2 size = box_.extent().cwiseMax(geom::Vec2::Constant(1e-300));
  const geom::Vec2 lo = (rect.min - box_.min).cwiseQuotient(size) * n_;
  const geom::Vec2 hi = (rect.max - box_.min).cwiseQuotient(size) * n_;
  // Parts beyond the grid are outside the region's box, so outside the region.
  const int i0 = std::max(0, static_cast<int>(std::floor(lo.x()))), i1 = std::min(n_ - 1, static_cast<int>(std::floor(hi.x())));
  const int j0 = std::max(0, static_cast<int>(std::floor(lo.y()))), j1 = std::min(n_ - 1, static_cast<int>(std::floor(hi.y())));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      if (cells_[static_cast<std::size_t>(j * n_ + i)] != Cell::kOut) return false;
    }
  }
  return true;
}

bool TrimGrid::contains(const geom::Vec2& uv) const {
  if (region_ == nullptr) return true;
  const geom::Vec2 size = box_.extent().cwiseMax(geom::Vec2::Constant(1e-300));
  const geom::Vec2 f = (uv - box_.min).cwiseQuotient(size) * n_;
  if (f.x() < 0.0 || f.y() < 0.0 || f.x() >= n_ || f.y() >= n_) return exact_contains(uv);
  const Cell c = cells_[static_cast<std::size_t>(static_cast<int>(f.y()) * n_ + static_cast<int>(f.x()))];
  if (c == Cell::kNearTrim) return exact_contains(uv);
  return c == Cell::kIn;
}

}  // namespace brep::render
