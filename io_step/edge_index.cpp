#include "io_step/edge_index.hpp"

#include <algorithm>

#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

namespace brep::io {

EdgeIndex::EdgeIndex(const TopoDS_Shape& shell) {
  for (TopExp_Explorer e(shell, TopAbs_EDGE); e.More(); e.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
    std::vector<int>& indices = by_shape_[edge.TShape().get()];
    const auto same = [&](int index) { return edges_[static_cast<std::size_t>(index)].Location().IsEqual(edge.Location()); };
    if (std::any_of(indices.begin(), indices.end(), same)) continue;
    indices.push_back(size());
    edges_.push_back(edge);
  }
}

std::optional<int> EdgeIndex::find(const TopoDS_Edge& edge) const {
  const auto it = by_shape_.find(edge.TShape().get());
  if (it == by_shape_.end()) return std::nullopt;
  // An edge of the shell under the only location its shape has there: comparing locations
  // (lists of reference-counted items, built anew by every explorer) would only confirm it.
  if (it->second.size() == 1) return it->second.front();
  for (int index : it->second) {
    if (edges_[static_cast<std::size_t>(index)].Location().IsEqual(edge.Location())) return index;
  }
  return std::nullopt;
}

}  // namespace brep::io
