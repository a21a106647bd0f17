#include "hss/rectilinear_boundaries.hpp"

#include <array>
#include <map>
#include <utility>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::hss {

namespace {

// One cell side: from vertex (x, y) one step in direction dir (0 +x, 1 +y, 2 -x, 3 -y).
struct UnitEdge {
  int x = 0, y = 0, dir = 0;
  int beyond = -1;
};

constexpr std::array<int, 4> kDx{1, 0, -1, 0};
constexpr std::array<int, 4> kDy{0, 1, 0, -1};

// The unit edges of one label's cells whose other side belongs to someone else, each oriented
// counter-clockwise around its cell.
std::vector<UnitEdge> unit_edges(int nx, int ny, const std::vector<int>& owner, int label) {
  auto at = [&](int a, int b) {
    return (a < 0 || b < 0 || a >= nx || b >= ny) ? -1 : owner[static_cast<std::size_t>(a * ny + b)];
  };
  std::vector<UnitEdge> out;
  for (int a = 0; a < nx; ++a) {
    for (int b = 0; b < ny; ++b) {
      if (at(a, b) != label) continue;
      if (at(a, b - 1) != label) out.push_back({a, b, 0, at(a, b - 1)});
      if (at(a + 1, b) != label) out.push_back({a + 1, b, 1, at(a + 1, b)});
      if (at(a, b + 1) != label) out.push_back({a + 1, b + 1, 2, at(a, b + 1)});
      if (at(a - 1, b) != label) out.push_back({a, b + 1, 3, at(a - 1, b)});
    }
  }
  return out;
}

// Unit edges chained into closed loops: at a vertex where two loops touch, the sharpest left
// turn keeps each loop around its own cells.
std::vector<std::vector<UnitEdge>> chain(const std::vector<UnitEdge>& edges) {
  std::map<std::pair<int, int>, std::vector<int>> starting;
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) starting[{edges[static_cast<std::size_t>(e)].x, edges[static_cast<std::size_t>(e)].y}].push_back(e);
  std::vector<bool> used(edges.size(), false);
  std::vector<std::vector<UnitEdge>> loops;
  for (int first = 0; first < static_cast<int>(edges.size()); ++first) {
    if (used[static_cast<std::size_t>(first)]) continue;
    std::vector<UnitEdge> loop;
    int current = first;
    used[static_cast<std::size_t>(first)] = true;
    // Every step uses an edge, so the chain ends within edges.size() steps.
    for (std::size_t step = 0; step <= edges.size(); ++step) {
      const UnitEdge& e = edges[static_cast<std::size_t>(current)];
      loop.push_back(e);
      const std::pair<int, int> end{e.x + kDx[static_cast<std::size_t>(e.dir)], e.y + kDy[static_cast<std::size_t>(e.dir)]};
      int next = -1;
      for (int turn : {1, 0, 3}) {  // left, straight, right
        for (int candidate : starting[end]) {
          const bool open = !used[static_cast<std::size_t>(candidate)] || candidate == first;
          if (open && edges[static_cast<std::size_t>(candidate)].dir == (e.dir + turn) % 4) {
            next = candidate;
            break;
          }
        }
        if (next >= 0) break;
      }
      if (next < 0) throw Error(ErrorCode::kInvalidArgument, "boundary_loops: a boundary does not close");
      if (next == first) break;
      used[static_cast<std::size_t>(next)] = true;
      current = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

// Consecutive unit edges in one direction with one label beyond become one run; the loop is
// rotated to start where a run starts.
BoundaryLoop runs_of(const std::vector<UnitEdge>& loop) {
  const std::size_t n = loop.size();
  auto same = [&](std::size_t a, std::size_t b) { return loop[a].dir == loop[b].dir && loop[a].beyond == loop[b].beyond; };
  std::size_t start = 0;
  while (start < n && same((start + n - 1) % n, start)) ++start;
  if (start == n) start = 0;
  BoundaryLoop runs;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    const UnitEdge& e = loop[i];
    if (k > 0 && same((i + n - 1) % n, i)) {
      runs.back().x1 += kDx[static_cast<std::size_t>(e.dir)];
      runs.back().y1 += kDy[static_cast<std::size_t>(e.dir)];
      continue;
    }
    runs.push_back({e.x, e.y, e.x + kDx[static_cast<std::size_t>(e.dir)], e.y + kDy[static_cast<std::size_t>(e.dir)], e.beyond});
  }
  return runs;
}

}  // namespace

std::vector<std::vector<BoundaryLoop>> boundary_loops(int nx, int ny, const std::vector<int>& owner, int labels) {
  if (nx < 0 || ny < 0 || owner.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("boundary_loops: {} labels for a {} x {} grid", owner.size(), nx, ny));
  }
  for (int label : owner) {
    if (label < 0 || label >= labels) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("boundary_loops: label {} outside [0, {})", label, labels));
    }
  }
  std::vector<std::vector<BoundaryLoop>> out(static_cast<std::size_t>(labels));
  for (int label = 0; label < labels; ++label) {
    for (const auto& loop : chain(unit_edges(nx, ny, owner, label))) out[static_cast<std::size_t>(label)].push_back(runs_of(loop));
  }
  return out;
}

}  // namespace brep::hss
