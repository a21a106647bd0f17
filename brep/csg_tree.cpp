#include "brep/csg_tree.hpp"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep {

namespace {

// What nesting asks of each loop, computed once per loop rather than once per pair.
struct NestingView {
  geom::Box2 box;
  std::vector<geom::BezierPolygon2> pieces;
  std::vector<geom::Vec2> samples;  // spread along the loop, at most kMaxSamples
};

NestingView nesting_view(const TrimLoop& loop) {
  constexpr int kSamplesPerPiece = 5;
  // Loops that do not cross lie wholly on one side: a few dozen samples spread along the inner
  // loop decide, and catch crossings all the same where they are not tiny.
  constexpr std::size_t kMaxSamples = 64;
  NestingView view{loop.bounds(), loop.bezier_pieces(), {}};
  const std::vector<geom::Vec2> samples = loop.sample_points(kSamplesPerPiece);
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / kMaxSamples);
  for (std::size_t k = 0; k < samples.size(); k += stride) view.samples.push_back(samples[k]);
  return view;
}

// Whether loop `inner` lies inside loop `outer`: +1 inside, -1 outside, judged by sample
// points of `inner` clear of `outer` (loops may touch at points). Throws when samples fall on
// both sides: the loops cross.
int side(const NestingView& outer, const NestingView& inner, int outer_index, int inner_index, double tol) {
  bool in = false, out = false;
  for (const geom::Vec2& p : inner.samples) {
    const auto w = outer.box.contains(p, tol) ? TrimLoop::winding_number(outer.pieces, p, tol) : std::optional<int>(0);
    if (!w) continue;
    (*w != 0 ? in : out) = true;
    if (in && out) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("trim loops {} and {} cross each other", outer_index, inner_index));
    }
  }
  if (!in && !out) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("trim loops {} and {} coincide within the tolerance {}", outer_index, inner_index, tol));
  }
  return in ? 1 : -1;
}

}  // namespace

std::vector<CsgNode> CsgTree2D::nest(std::vector<TrimLoop> loops, double tol) {
  const int n = static_cast<int>(loops.size());
  // inside[i][j]: loop i lies inside loop j.
  std::vector<std::vector<bool>> inside(static_cast<std::size_t>(n), std::vector<bool>(static_cast<std::size_t>(n), false));
  std::vector<geom::Box2> boxes;
  for (int i = 0; i < n; ++i) {
    if (loops[static_cast<std::size_t>(i)].size() == 0) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("trim loop {} has no segments", i));
    }
    boxes.push_back(loops[static_cast<std::size_t>(i)].bounds());
  }
  // Pieces and samples only for loops whose boxes overlap another's (most faces have one
  // loop, most holes lie apart).
  std::vector<std::optional<NestingView>> views(static_cast<std::size_t>(n));
  const auto view = [&](int i) -> const NestingView& {
    std::optional<NestingView>& v = views[static_cast<std::size_t>(i)];
    if (!v) v = nesting_view(loops[static_cast<std::size_t>(i)]);
    return *v;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      // Boxes that do not overlap cannot nest.
      if (!boxes[static_cast<std::size_t>(j)].overlaps(boxes[static_cast<std::size_t>(i)], tol)) continue;
      inside[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = side(view(j), view(i), j, i, tol) > 0;
    }
  }
  std::vector<CsgNode> nodes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    CsgNode& node = nodes[static_cast<std::size_t>(i)];
    node.loop = std::move(loops[static_cast<std::size_t>(i)]);
    for (int j = 0; j < n; ++j) node.depth += inside[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] ? 1 : 0;
  }
  // The parent is the enclosing loop one level up.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (inside[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] &&
          nodes[static_cast<std::size_t>(j)].depth == nodes[static_cast<std::size_t>(i)].depth - 1) {
        nodes[static_cast<std::size_t>(i)].parent = j;
      }
    }
    if (nodes[static_cast<std::size_t>(i)].parent >= 0) {
      nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(i)].parent)].children.push_back(i);
    }
  }
  return nodes;
}

CsgTree2D CsgTree2D::from_handedness(std::vector<TrimLoop> loops, double tol) {
  std::vector<bool> ccw;
  for (const TrimLoop& l : loops) ccw.push_back(l.counter_clockwise());
  CsgTree2D tree;
  tree.nodes_ = nest(std::move(loops), tol);
  for (std::size_t i = 0; i < tree.nodes_.size(); ++i) {
    const CsgNode& node = tree.nodes_[i];
    if (ccw[i] != node.island()) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("trim loop {} is {} but lies inside {} other loop(s): under the handedness rule it "
                              "would be {}",
                              i, ccw[i] ? "counter-clockwise (an island)" : "clockwise (a lake)", node.depth,
                              node.island() ? "an island (counter-clockwise)" : "a lake (clockwise)"));
    }
  }
  return tree;
}

CsgTree2D CsgTree2D::from_odd_winding(std::vector<TrimLoop> loops, double tol) {
  CsgTree2D tree;
  tree.nodes_ = nest(std::move(loops), tol);
  for (CsgNode& node : tree.nodes_) {
    if (node.loop.counter_clockwise() != node.island()) node.loop = node.loop.reversed();
  }
  return tree;
}

Containment CsgTree2D::classify(const geom::Vec2& uv, double tol) const { return RegionClassifier(*this).classify(uv, tol); }

RegionClassifier::RegionClassifier(const CsgTree2D& region) {
  for (const CsgNode& node : region.nodes()) loops_.push_back({node.loop.bounds(), node.loop.bezier_pieces()});
}

// A point is in the region when an odd number of loops winds around it (islands and lakes
// alternate with the nesting), on it when it is within tol of a loop.
Containment RegionClassifier::classify(const geom::Vec2& uv, double tol) const {
  int enclosing = 0;
  for (const Loop& loop : loops_) {
    if (!loop.box.contains(uv, tol)) continue;
    const auto w = TrimLoop::winding_number(loop.pieces, uv, tol);
    if (!w) return Containment::kOn;
    if (*w != 0) ++enclosing;
  }
  return enclosing % 2 == 1 ? Containment::kIn : Containment::kOut;
}

double CsgTree2D::area() const {
  double sum = 0.0;
  for (const CsgNode& node : nodes_) sum += node.loop.signed_area();
  return sum;
}

}  // namespace brep
