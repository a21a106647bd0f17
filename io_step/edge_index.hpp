#pragma once
// A shell's edges numbered in the order TopExp::MapShapes gives them (the order EdgeIds keep),
// told apart as OCCT's IsSame does (the same edge under the same location). MapShapes hashes
// every use of every edge with TopLoc_Location::HashCode, which walks and reference-counts
// the whole location list each time: on OCCT's .brep samples, whose parts sit under
// locations, five times the cost of exploring the shell. Here an edge is looked up by its
// shape's address and only its locations are compared.

#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_TShape.hxx>

namespace brep::io {

class EdgeIndex {
 public:
  explicit EdgeIndex(const TopoDS_Shape& shell);
  int size() const { return static_cast<int>(edges_.size()); }
  const TopoDS_Edge& edge(int index) const { return edges_[static_cast<std::size_t>(index)]; }
  // The index of an edge of the shell (orientation aside); nullopt for an edge of another
  // shape. An edge of another shape whose shape this shell holds under one location only is
  // taken for that one. Safe from several threads.
  std::optional<int> find(const TopoDS_Edge& edge) const;

 private:
  std::vector<TopoDS_Edge> edges_;
  // Per edge shape, its indices under each location it is used under (one, but for a shell
  // holding the same face twice).
  std::unordered_map<const TopoDS_TShape*, std::vector<int>> by_shape_;
};

}  // namespace brep::io
