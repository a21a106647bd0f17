#include "ssi/pair_search.hpp"

#include <algorithm>
#include <numbers>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/closest_point.hpp"

namespace brep::ssi {

namespace {

// Cones wider than this do not start the (costly) coincidence test: pieces that coincide
// reach it after a few splits anyway.
constexpr double kCoincidenceCone = 0.3;

double cone_width(const NormalCone& c) { return c.valid ? c.angle : 4.0; }

}  // namespace

bool piece_lies_on(const geom::BezierPatch& piece, const geom::BezierPatch& other, double tol) {
  const geom::NurbsSurface target = other.to_nurbs();
  for (int i = 0; i <= 2; ++i) {
    for (int j = 0; j <= 2; ++j) {
      // The centre first: it rejects most pairs with one projection.
      const int ii = (i + 1) % 3, jj = (j + 1) % 3;
      const double u = piece.u0() + 0.5 * ii * (piece.u1() - piece.u0());
      const double v = piece.v0() + 0.5 * jj * (piece.v1() - piece.v0());
      const geom::Vec3 p = piece.evaluate(u, v);
      if (geom::closest_point(target, p).distance > tol) return false;
    }
  }
  return true;
}

PairSearch search_pairs(const SurfacePair& surfaces, PieceTree& a, PieceTree& b) {
  const SsiOptions& o = surfaces.options();
  const double tol = surfaces.point_tolerance();
  PairSearch out;
  std::vector<PiecePair> stack;
  for (int ra : a.roots()) {
    for (int rb : b.roots()) stack.push_back({ra, rb});
  }
  while (!stack.empty()) {
    const PiecePair pair = stack.back();
    stack.pop_back();
    if (++out.examined > o.max_pairs) {
      const Piece& pa = a.piece(pair.a);
      const Piece& pb = b.piece(pair.b);
      throw Error(ErrorCode::kNotConverged,
                  fmt::format("ssi: more than {} piece pairs, near A [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] and "
                              "B [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}]",
                              o.max_pairs, pa.patch.u0(), pa.patch.u1(), pa.patch.v0(), pa.patch.v1(), pb.patch.u0(),
                              pb.patch.u1(), pb.patch.v0(), pb.patch.v1()));
    }
    const Piece& pa = a.piece(pair.a);
    const Piece& pb = b.piece(pair.b);
    if (!pa.box.overlaps(pb.box, tol)) continue;
    if (cones_separated(pa.cone, pb.cone)) {
      out.simple.push_back(pair);
      continue;
    }
    const double wa = cone_width(pa.cone), wb = cone_width(pb.cone);
    if (wa < kCoincidenceCone && wb < kCoincidenceCone) {
      // The smaller piece is the one that can lie wholly on the other.
      const bool a_smaller = pa.box.diagonal() <= pb.box.diagonal();
      if (a_smaller ? piece_lies_on(pa.patch, pb.patch, 10.0 * tol) : piece_lies_on(pb.patch, pa.patch, 10.0 * tol)) {
        out.coincident.push_back(pair);
        continue;
      }
    }
    const bool a_floor = pa.depth >= o.max_depth, b_floor = pb.depth >= o.max_depth;
    if ((wa < o.contact_cone && wb < o.contact_cone) || (a_floor && b_floor)) {
      out.contact.push_back(pair);
      continue;
    }
    bool split_a = wa > wb || (wa == wb && pa.box.diagonal() >= pb.box.diagonal());
    if (a_floor) split_a = false;
    if (b_floor) split_a = true;
    if (split_a) {
      for (int child : a.children(pair.a)) stack.push_back({child, pair.b});
    } else {
      for (int child : b.children(pair.b)) stack.push_back({pair.a, child});
    }
  }
  return out;
}

}  // namespace brep::ssi
