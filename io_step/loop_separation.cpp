#include "io_step/loop_separation.hpp"

#include <algorithm>
#include <limits>

#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/knot_vector.hpp"

namespace brep::io {

namespace {

// Points per span at which one trim's distance to another is sampled.
constexpr int kGapSamples = 16;

// The ends of the curve's spans.
std::vector<double> breaks(const geom::NurbsCurve2& c) {
  std::vector<double> out{c.first_param()};
  for (double k : geom::interior_breaks(c.knots(), c.degree())) out.push_back(k);
  out.push_back(c.last_param());
  return out;
}

// How far the chord of [a, b] strays from the curve, by its middle.
double chord_sag(const geom::NurbsCurve2& c, double a, double b) {
  return (c.evaluate(0.5 * (a + b)) - 0.5 * (c.evaluate(a) + c.evaluate(b))).norm();
}

double largest_sag(const geom::NurbsCurve2& c) {
  const std::vector<double> t = breaks(c);
  double out = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) out = std::max(out, chord_sag(c, t[i], t[i + 1]));
  return out;
}

// The least distance from points of c (sampled on every span) to d.
double sampled_gap(const geom::NurbsCurve2& c, const geom::NurbsCurve2& d) {
  const std::vector<double> t = breaks(c);
  double out = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    for (int k = 0; k < kGapSamples; ++k) {
      const double s = t[i] + (t[i + 1] - t[i]) * (k + 0.5) / kGapSamples;
      out = std::min(out, geom::closest_point(d, c.evaluate(s)).distance);
    }
  }
  return out;
}

geom::NurbsCurve2 refined(geom::NurbsCurve2 c, double sag) {
  for (;;) {
    const std::vector<double> t = breaks(c);
    std::vector<double> mids;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      if (chord_sag(c, t[i], t[i + 1]) > sag) mids.push_back(0.5 * (t[i] + t[i + 1]));
    }
    if (mids.empty()) return c;
    if (static_cast<int>(t.size() - 1 + mids.size()) > kMaxSeparatingSpans) return c;
    c = geom::refine_knots(c, mids);
  }
}

}  // namespace

std::vector<std::vector<geom::NurbsCurve2>> separated_loops(const std::vector<std::vector<const geom::NurbsCurve2*>>& loops,
                                                            double touching) {
  struct Trim {
    std::size_t loop;
    const geom::NurbsCurve2* curve;
    geom::Box2 box;
    double sag;
    double gap = std::numeric_limits<double>::infinity();
  };
  std::vector<Trim> trims;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    for (const geom::NurbsCurve2* c : loops[i]) trims.push_back({i, c, geom::control_box(*c), largest_sag(*c)});
  }
  for (std::size_t a = 0; a < trims.size(); ++a) {
    for (std::size_t b = a + 1; b < trims.size(); ++b) {
      Trim &p = trims[a], &q = trims[b];
      if (p.loop == q.loop || !p.box.overlaps(q.box, std::max(p.sag, q.sag))) continue;
      const double gap = std::min(sampled_gap(*p.curve, *q.curve), sampled_gap(*q.curve, *p.curve));
      p.gap = std::min(p.gap, gap);
      q.gap = std::min(q.gap, gap);
    }
  }
  std::vector<std::vector<geom::NurbsCurve2>> out(loops.size());
  for (const Trim& t : trims) {
    const bool separate = t.gap > touching && t.sag > kChordSagPerGap * t.gap;
    out[t.loop].push_back(separate ? refined(*t.curve, kChordSagPerGap * t.gap) : *t.curve);
  }
  return out;
}

}  // namespace brep::io
