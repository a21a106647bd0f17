#include "connect/cuthill_mckee_ordering.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::connect {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

// How often the start is moved to the far end of its own search (George and Liu's
// pseudo-peripheral node): the level structure stops deepening after a step or two on a band.
constexpr int kPeripheralSteps = 4;

int degree(const Sparse& a, int k) { return a.outerIndexPtr()[k + 1] - a.outerIndexPtr()[k]; }

struct Levels {
  int count = 0;
  std::size_t last_begin = 0;  // where the last level starts in `order`
};

// Breadth-first from `start` over the unvisited (`visited` 0) unknowns, neighbours by
// increasing degree, appended to `order`.
Levels search(const Sparse& a, int start, std::vector<int>& order, std::vector<char>& visited) {
  order.push_back(start);
  visited[static_cast<std::size_t>(start)] = 1;
  std::vector<int> next;
  Levels out;
  for (std::size_t begin = order.size() - 1; begin < order.size(); ++out.count) {
    out.last_begin = begin;
    const std::size_t end = order.size();
    for (std::size_t i = begin; i < end; ++i) {
      next.clear();
      for (Sparse::InnerIterator it(a, order[i]); it; ++it) {
        const int k = static_cast<int>(it.row());
        if (!visited[static_cast<std::size_t>(k)]) {
          visited[static_cast<std::size_t>(k)] = 1;
          next.push_back(k);
        }
      }
      std::sort(next.begin(), next.end(), [&](int x, int y) {
        return degree(a, x) < degree(a, y) || (degree(a, x) == degree(a, y) && x < y);
      });
      order.insert(order.end(), next.begin(), next.end());
    }
    begin = end;
  }
  return out;
}

}  // namespace

Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> reverse_cuthill_mckee(const Sparse& pattern) {
  if (pattern.rows() != pattern.cols()) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("ordering: the matrix is {} x {}, not square", pattern.rows(), pattern.cols()));
  }
  std::optional<Sparse> compressed;  // degree() reads the outer index: a compressed copy where it is not
  if (!pattern.isCompressed()) compressed.emplace(pattern).makeCompressed();
  const Sparse& a = compressed ? *compressed : pattern;
  const int n = static_cast<int>(a.rows());
  std::vector<int> order;
  std::vector<char> visited(static_cast<std::size_t>(n), 0);
  order.reserve(static_cast<std::size_t>(n));
  for (int seed = 0; seed < n; ++seed) {
    if (visited[static_cast<std::size_t>(seed)]) continue;
    // The component's start: moved to the least connected unknown of its own search's last
    // level while that search deepens; the trial searches are undone.
    int start = seed;
    for (int step = 0, depth = -1; step < kPeripheralSteps; ++step) {
      const std::size_t first = order.size();
      const Levels levels = search(a, start, order, visited);
      int far = order[levels.last_begin];
      for (std::size_t i = levels.last_begin; i < order.size(); ++i) {
        if (degree(a, order[i]) < degree(a, far)) far = order[i];
      }
      for (std::size_t i = first; i < order.size(); ++i) visited[static_cast<std::size_t>(order[i])] = 0;
      order.resize(first);
      if (levels.count <= depth) break;
      depth = levels.count;
      start = far;
    }
    search(a, start, order, visited);
  }
  std::reverse(order.begin(), order.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> out(n);
  for (int i = 0; i < n; ++i) out.indices()[i] = order[static_cast<std::size_t>(i)];
  return out;
}

}  // namespace brep::connect
