#include "ssi/piece_tree.hpp"

#include <algorithm>

#include "geom/splitting.hpp"

namespace brep::ssi {

PieceTree::PieceTree(const geom::NurbsSurface& surface) {
  for (geom::BezierPatch& patch : geom::bezier_patches(surface)) {
    NormalNumerator normals(patch);
    roots_.push_back(add(std::move(patch), std::move(normals), 0));
  }
}

int PieceTree::add(geom::BezierPatch patch, NormalNumerator normals, int depth) {
  const NormalCone cone = normals.cone();
  const geom::Box3 box = patch.control_box();
  pieces_.push_back(Piece{std::move(patch), std::move(normals), cone, box, depth, {-1, -1}});
  return static_cast<int>(pieces_.size()) - 1;
}

std::array<int, 2> PieceTree::children(int i) {
  if (pieces_[static_cast<std::size_t>(i)].children[0] >= 0) return pieces_[static_cast<std::size_t>(i)].children;
  const Piece& p = pieces_[static_cast<std::size_t>(i)];
  const geom::Direction d =
      extent(p.patch, geom::Direction::kU) >= extent(p.patch, geom::Direction::kV) ? geom::Direction::kU
                                                                                     : geom::Direction::kV;
  const double mid = d == geom::Direction::kU ? 0.5 * (p.patch.u0() + p.patch.u1()) : 0.5 * (p.patch.v0() + p.patch.v1());
  auto [pa, pb] = p.patch.split(d, mid);
  auto [na, nb] = p.normals.split(d, 0.5);
  const int depth = p.depth + 1;
  // add() may reallocate pieces_: p is not used past this point.
  const int a = add(std::move(pa), std::move(na), depth);
  const int b = add(std::move(pb), std::move(nb), depth);
  pieces_[static_cast<std::size_t>(i)].children = {a, b};
  return {a, b};
}

double extent(const geom::BezierPatch& patch, geom::Direction d) {
  double longest = 0.0;
  const int p = patch.degree_u(), q = patch.degree_v();
  if (d == geom::Direction::kU) {
    for (int j = 0; j <= q; ++j) longest = std::max(longest, (patch.control_point(p, j) - patch.control_point(0, j)).norm());
  } else {
    for (int i = 0; i <= p; ++i) longest = std::max(longest, (patch.control_point(i, q) - patch.control_point(i, 0)).norm());
  }
  return longest;
}

}  // namespace brep::ssi
