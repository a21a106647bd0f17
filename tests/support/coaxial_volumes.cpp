#include "tests/support/coaxial_volumes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "geom/gauss_legendre.hpp"

namespace brep::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

double span_area(const std::optional<RadialSpan>& s) { return s ? kPi * (s->outer * s->outer - s->inner * s->inner) : 0.0; }

double common_area(const std::optional<RadialSpan>& a, const std::optional<RadialSpan>& b) {
  if (!a || !b) return 0.0;
  const double lo = std::max(a->inner, b->inner), hi = std::min(a->outer, b->outer);
  return hi > lo ? kPi * (hi * hi - lo * lo) : 0.0;
}

// The engine's 10-point Gauss-Legendre rule on [a, b] (a rule checked by its own tests; the
// adaptive integrator under test is not used for the reference).
template <class F>
double gauss(const F& f, double a, double b) {
  const geom::QuadratureRule rule = geom::gauss_legendre(10);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * f(a + (b - a) * rule.nodes[i]);
  return sum * (b - a);
}

// Halving until the halves agree with the whole; sections with square-root ends (a torus's
// top) or kinks (where one section's radius overtakes the other's) need some 40 levels there.
template <class F>
double adaptive(const F& f, double a, double b, double whole, double tolerance, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss(f, a, m), right = gauss(f, m, b);
  if (depth <= 0 || std::abs(left + right - whole) <= tolerance) return left + right;
  return adaptive(f, a, m, left, 0.5 * tolerance, depth - 1) + adaptive(f, m, b, right, 0.5 * tolerance, depth - 1);
}

constexpr int kMaxDepth = 50;

// Where the integrand has a kink: a section starts or ends, or a radius of one section passes
// a radius of the other (the intersection's outer radius switches from one solid's to the
// other's). Found as sign changes on a fine grid, then bisected to rounding, so that the
// quadrature sees smooth pieces only and needs no deep descent at each kink.
std::vector<double> kinks(const CrossSection& a, const CrossSection& b, double z0, double z1) {
  constexpr int kGrid = 4000;
  constexpr int kBisections = 60;
  const auto signs = [&](double z) {
    const std::optional<RadialSpan> sa = a(z), sb = b(z);
    std::array<int, 6> out{sa ? 1 : 0, sb ? 1 : 0, 0, 0, 0, 0};
    if (sa && sb) {
      const double ra[2] = {sa->inner, sa->outer}, rb[2] = {sb->inner, sb->outer};
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) out[static_cast<std::size_t>(2 + 2 * i + j)] = ra[i] > rb[j] ? 1 : -1;
      }
    }
    return out;
  };
  std::vector<double> out;
  double prev_z = z0;
  std::array<int, 6> prev = signs(z0);
  for (int k = 1; k <= kGrid; ++k) {
    const double z = z0 + (z1 - z0) * k / kGrid;
    const std::array<int, 6> now = signs(z);
    if (now != prev) {
      double lo = prev_z, hi = z;
      for (int i = 0; i < kBisections; ++i) {
        const double mid = 0.5 * (lo + hi);
        (signs(mid) == prev ? lo : hi) = mid;
      }
      out.push_back(0.5 * (lo + hi));
    }
    prev = now;
    prev_z = z;
  }
  return out;
}

}  // namespace

double coaxial_volume(CoaxialOperation op, const CrossSection& a, const CrossSection& b, double z0, double z1,
                      std::vector<double> breaks, double tolerance) {
  const auto area = [&](double z) {
    const std::optional<RadialSpan> sa = a(z), sb = b(z);
    switch (op) {
      case CoaxialOperation::kUnion: return span_area(sa) + span_area(sb) - common_area(sa, sb);
      case CoaxialOperation::kIntersection: return common_area(sa, sb);
      case CoaxialOperation::kDifference: return span_area(sa) - common_area(sa, sb);
    }
    return 0.0;
  };
  const std::vector<double> found = kinks(a, b, z0, z1);
  breaks.insert(breaks.end(), found.begin(), found.end());
  breaks.push_back(z0);
  breaks.push_back(z1);
  std::sort(breaks.begin(), breaks.end());
  double volume = 0.0;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double lo = std::max(z0, breaks[k]), hi = std::min(z1, breaks[k + 1]);
    if (hi <= lo) continue;
    const double share = tolerance * (hi - lo) / (z1 - z0);
    volume += adaptive(area, lo, hi, gauss(area, lo, hi), share, kMaxDepth);
  }
  return volume;
}

CrossSection sphere_section(double radius, double centre_z) {
  return [=](double z) -> std::optional<RadialSpan> {
    const double d = z - centre_z, s = radius * radius - d * d;
    if (!(s > 0.0)) return std::nullopt;
    return RadialSpan{0.0, std::sqrt(s)};
  };
}

CrossSection cylinder_section(double radius, double z0, double z1) {
  return [=](double z) -> std::optional<RadialSpan> {
    if (z < z0 || z > z1) return std::nullopt;
    return RadialSpan{0.0, radius};
  };
}

CrossSection cone_section(double r0, double r1, double z0, double z1) {
  return [=](double z) -> std::optional<RadialSpan> {
    if (z < std::min(z0, z1) || z > std::max(z0, z1)) return std::nullopt;
    return RadialSpan{0.0, r0 + (r1 - r0) * (z - z0) / (z1 - z0)};
  };
}

CrossSection torus_section(double major, double minor, double centre_z) {
  return [=](double z) -> std::optional<RadialSpan> {
    const double d = z - centre_z, s = minor * minor - d * d;
    if (!(s > 0.0)) return std::nullopt;
    const double half = std::sqrt(s);
    return RadialSpan{major - half, major + half};
  };
}

}  // namespace brep::test
