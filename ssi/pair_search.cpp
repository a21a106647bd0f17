#include "ssi/pair_search.hpp"

#include <algorithm>
#include <numbers>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/closest_point.hpp"

namespace brep::ssi {

namespace {

// Cones wider than this do not start the (costly) coincidence test: pieces that coincide
// reach it after a few splits anyway.
constexpr double kCoincidenceCone = 0.3;

// Coincident regions are found as pieces down to this size (x L) along their borders.
constexpr double kRegionResolution = 1e-3;

constexpr int kAllSamples = (1 << 9) - 1;

double cone_width(const NormalCone& c) { return c.valid ? c.angle : 4.0; }

}  // namespace

int samples_on(const geom::BezierPatch& piece, const geom::NurbsSurface& target, double tol) {
  const auto on = [&](int i, int j) {
    const double u = piece.u0() + 0.5 * i * (piece.u1() - piece.u0());
    const double v = piece.v0() + 0.5 * j * (piece.v1() - piece.v0());
    return geom::closest_point(target, piece.evaluate(u, v)).distance <= tol;
  };
  // Every 2 x 2 block of the grid holds the centre: off the surface there, the piece neither
  // lies on it nor shares a region with it, whatever the other samples say. Most pieces of
  // nearly flat pairs are off, and each projection decomposes the whole target surface.
  if (!on(1, 1)) return 0;
  int samples = 1 << 4;
  for (int i = 0; i <= 2; ++i) {
    for (int j = 0; j <= 2; ++j) {
      if ((i != 1 || j != 1) && on(i, j)) samples |= 1 << (3 * i + j);
    }
  }
  return samples;
}

bool covers_block(int samples) {
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const int block = (1 << (3 * i + j)) | (1 << (3 * i + j + 1)) | (1 << (3 * (i + 1) + j)) | (1 << (3 * (i + 1) + j + 1));
      if ((samples & block) == block) return true;
    }
  }
  return false;
}

PairSearch search_pairs(const SurfacePair& surfaces, PieceTree& a, PieceTree& b, bool coplanar) {
  const SsiOptions& o = surfaces.options();
  const double tol = surfaces.point_tolerance();
  PairSearch out;
  // Whether a piece lies on the other surface, per piece index, computed once.
  std::unordered_map<int, int> on_b, on_a;
  std::unordered_map<int, bool> reported_a, reported_b;
  auto count_on = [&](std::unordered_map<int, int>& cache, int index, const geom::BezierPatch& piece,
                      const geom::NurbsSurface& other) {
    const auto it = cache.find(index);
    if (it != cache.end()) return it->second;
    return cache[index] = samples_on(piece, other, 10.0 * tol);
  };
  std::vector<PiecePair> stack;
  for (int ra : a.roots()) {
    for (int rb : b.roots()) stack.push_back({ra, rb});
  }
  while (!stack.empty()) {
    const PiecePair pair = stack.back();
    stack.pop_back();
    o.budget.check("ssi: pairing the surfaces' pieces");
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
    if (coplanar) {
      // Each piece on the other surface is part of a region; the others are split while
      // they are larger than the regions' resolution, the larger first.
      const bool a_on_b = count_on(on_b, pair.a, pa.patch, surfaces.b()) == kAllSamples;
      const bool b_on_a = count_on(on_a, pair.b, pb.patch, surfaces.a()) == kAllSamples;
      if (a_on_b && !std::exchange(reported_a[pair.a], true)) out.coincident_a.push_back(pair.a);
      if (b_on_a && !std::exchange(reported_b[pair.b], true)) out.coincident_b.push_back(pair.b);
      const double resolution = kRegionResolution * surfaces.size();
      const bool a_open = !a_on_b && pa.box.diagonal() > resolution && pa.depth < o.max_depth;
      const bool b_open = !b_on_a && pb.box.diagonal() > resolution && pb.depth < o.max_depth;
      if (!a_open && !b_open) continue;
      if (a_open && (!b_open || pa.box.diagonal() >= pb.box.diagonal())) {
        for (int child : a.children(pair.a)) stack.push_back({child, pair.b});
      } else {
        for (int child : b.children(pair.b)) stack.push_back({pair.a, child});
      }
      continue;
    }
    if (cones_separated(pa.cone, pb.cone)) {
      out.simple.push_back(pair);
      continue;
    }
    const double wa = cone_width(pa.cone), wb = cone_width(pb.cone);
    bool partly_coincident = false;
    if (wa < kCoincidenceCone && wb < kCoincidenceCone) {
      const int na = count_on(on_b, pair.a, pa.patch, surfaces.b());
      const int nb = count_on(on_a, pair.b, pb.patch, surfaces.a());
      const bool a_on_b = na == kAllSamples, b_on_a = nb == kAllSamples;
      partly_coincident = covers_block(na) || covers_block(nb);
      if (a_on_b || b_on_a) {
        // Nothing but coincidence between them: the part of one that lies on the other. The
        // other piece is split further to find its own coincident part, down to the
        // resolution of the regions.
        if (a_on_b && !std::exchange(reported_a[pair.a], true)) out.coincident_a.push_back(pair.a);
        if (b_on_a && !std::exchange(reported_b[pair.b], true)) out.coincident_b.push_back(pair.b);
        const double resolution = kRegionResolution * surfaces.size();
        if (a_on_b && covers_block(nb) && !b_on_a && pb.box.diagonal() > resolution && pb.depth < o.max_depth) {
          for (int child : b.children(pair.b)) stack.push_back({pair.a, child});
        } else if (b_on_a && covers_block(na) && !a_on_b && pa.box.diagonal() > resolution && pa.depth < o.max_depth) {
          for (int child : a.children(pair.a)) stack.push_back({child, pair.b});
        }
        continue;
      }
    }
    const bool a_floor = pa.depth >= o.max_depth, b_floor = pb.depth >= o.max_depth;
    // Pieces that partly coincide are split until each part is on the other surface or off
    // it (to the regions' resolution); others stop at the contact floor.
    const bool resolved = std::max(pa.box.diagonal(), pb.box.diagonal()) <= kRegionResolution * surfaces.size();
    const bool floor = partly_coincident ? resolved : (wa < o.contact_cone && wb < o.contact_cone);
    if (floor || (a_floor && b_floor)) {
      out.contact.push_back(pair);
      continue;
    }
    bool split_a = wa > wb || (wa == wb && pa.box.diagonal() >= pb.box.diagonal());
    if (partly_coincident) {
      // Down to the regions' resolution, the larger piece first: a piece below it is not
      // split again (a plane's corner on another plane's edge split one side to depth 40).
      const double resolution = kRegionResolution * surfaces.size();
      split_a = pb.box.diagonal() <= resolution || (pa.box.diagonal() > resolution && pa.box.diagonal() >= pb.box.diagonal());
    }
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
