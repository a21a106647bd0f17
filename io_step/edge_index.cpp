#include "io_step/edge_index.hpp"

#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

namespace brep::io {

EdgeIndex::EdgeIndex(const TopoDS_Shape& shell) {
  for (TopExp_Explorer e(shell, TopAbs_EDGE); e.More(); e.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
    if (find(edge)) continue;
    by_shape_[edge.TShape().get()].push_back(size());
    edges_.push_back(edge);
  }
}

std::optional<int> EdgeIndex::find(const TopoDS_Edge& edge) const {
  const auto it = by_shape_.find(edge.TShape().get());
  if (it == by_shape_.end()) return std::nullopt;
  for (int index : it->second) {
    if (edges_[static_cast<std::size_t>(index)].Location().IsEqual(edge.Location())) return index;
  }
  return std::nullopt;
}

}  // namespace brep::io
