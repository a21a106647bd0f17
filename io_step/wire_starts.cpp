#include "io_step/wire_starts.hpp"

#include <array>

#include "geom/bounding_box.hpp"
#include "geom/knot_vector.hpp"

namespace brep::io {

namespace {

using geom::Vec2;

// Where a first edge may be cut, as fractions of its trim: never its middle, which is where
// the uncut edge was probed.
constexpr std::array<double, 6> kCutFractions{1.0 / 3.0, 2.0 / 3.0, 0.2, 0.8, 3.0 / 7.0, 4.0 / 7.0};

double param_at(const geom::NurbsCurve2& c, double fraction) {
  return c.first_param() + fraction * (c.last_param() - c.first_param());
}

// The points of a wire near which OCCT's classifier answers ON: trim ends, knots of full
// multiplicity, cuts.
std::vector<Vec2> breaks(const WireTrims& w) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < w.trims.size(); ++k) {
    const geom::NurbsCurve2& c = *w.trims[k];
    out.push_back(c.evaluate(c.first_param()));
    out.push_back(c.evaluate(c.last_param()));
    for (const double u : geom::interior_breaks(c.knots(), c.degree())) {
      if (geom::multiplicity(c.knots(), u) >= c.degree()) out.push_back(c.evaluate(u));
    }
    for (const double f : w.cuts[k]) out.push_back(c.evaluate(param_at(c, f)));
  }
  return out;
}

// The fraction of trim k that the edge (or its first piece) running it first spans.
double first_piece(const WireTrims& w, std::size_t k) { return w.cuts[k].empty() ? 1.0 : w.cuts[k].front(); }

class Prober {
 public:
  Prober(const geom::NurbsSurface& surface, double linear) : surface_(surface), linear_(linear) {}

  // The middle of trim k's first piece (spanning `span` of it), unless OCCT skips it as tiny.
  std::optional<Vec2> middle(const geom::NurbsCurve2& c, double span) const {
    const Vec2 start = c.evaluate(c.first_param()), mid = c.evaluate(param_at(c, 0.5 * span));
    if ((surface_.evaluate(start.x(), start.y()) - surface_.evaluate(mid.x(), mid.y())).norm() < linear_) return std::nullopt;
    return mid;
  }

  // BRepCheck's point of the wire started at trim `first`, whose first piece spans `span` of it.
  std::optional<Vec2> probe(const WireTrims& w, std::size_t first, double span) const {
    const std::size_t n = w.trims.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = (first + i) % n;
      if (const auto p = middle(*w.trims[k], i == 0 ? span : first_piece(w, k))) return p;
    }
    return std::nullopt;
  }

 private:
  const geom::NurbsSurface& surface_;
  double linear_;
};

bool far_from_all(const Vec2& p, const std::vector<Vec2>& points, double clearance) {
  for (const Vec2& q : points) {
    if ((p - q).norm() <= clearance) return false;
  }
  return true;
}

}  // namespace

std::vector<WireStart> wire_starts(const geom::NurbsSurface& surface, const std::vector<WireTrims>& wires, double linear,
                                   double clearance) {
  const std::size_t n = wires.size();
  std::vector<WireStart> out(n);
  if (n < 2) return out;
  const Prober prober(surface, linear);
  std::vector<std::vector<Vec2>> blind(n);
  std::vector<geom::Box2> boxes(n);  // of each wire's breaks, grown by the clearance
  std::vector<std::optional<Vec2>> probes(n);
  for (std::size_t w = 0; w < n; ++w) {
    blind[w] = breaks(wires[w]);
    for (const Vec2& b : blind[w]) boxes[w].extend(b);
    boxes[w] = boxes[w].inflated(clearance);
    probes[w] = prober.probe(wires[w], 0, first_piece(wires[w], 0));
  }
  const auto clear = [&](std::size_t w, const Vec2& p) {
    for (std::size_t o = 0; o < n; ++o) {
      if (o != w && boxes[o].contains(p) && !far_from_all(p, blind[o], clearance)) return false;
    }
    return true;
  };
  const auto clear_of_probes = [&](std::size_t w, const Vec2& p) {
    for (std::size_t o = 0; o < n; ++o) {
      if (o != w && probes[o] && (p - *probes[o]).norm() <= clearance) return false;
    }
    return true;
  };
  for (std::size_t w = 0; w < n; ++w) {
    const WireTrims& wire = wires[w];
    if (!probes[w] || clear(w, *probes[w])) continue;
    bool placed = false;
    for (std::size_t k = 1; k < wire.trims.size() && !placed; ++k) {
      const std::optional<Vec2> p = prober.probe(wire, k, first_piece(wire, k));
      if (p && clear(w, *p)) out[w].first = k, probes[w] = p, placed = true;
    }
    for (std::size_t k = 0; k < wire.trims.size() && !placed; ++k) {
      if (!wire.cuts[k].empty()) continue;
      const geom::NurbsCurve2& c = *wire.trims[k];
      for (const double f : kCutFractions) {
        const std::optional<Vec2> p = prober.middle(c, f);
        const Vec2 cut = c.evaluate(param_at(c, f));
        if (!p || !clear(w, *p) || !clear_of_probes(w, cut)) continue;
        out[w] = {k, f};
        probes[w] = p;
        blind[w].push_back(cut);
        boxes[w].extend(geom::Box2{cut, cut}.inflated(clearance));
        placed = true;
        break;
      }
    }
  }
  return out;
}

}  // namespace brep::io
