#include "ssi/coplanar_planes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace brep::ssi {

namespace {

using geom::Vec2;
using geom::Vec3;

// The net's corners in order around the quadrilateral, or nullopt for another kind of net.
std::optional<std::array<Vec3, 4>> corners(const geom::NurbsSurface& s) {
  if (s.degree_u() != 1 || s.degree_v() != 1 || s.count_u() != 2 || s.count_v() != 2) return std::nullopt;
  return std::array<Vec3, 4>{s.control_point(0, 0), s.control_point(1, 0), s.control_point(1, 1), s.control_point(0, 1)};
}

// The unit normal of the quadrilateral's plane, when all four corners lie within `distance` of it.
std::optional<Vec3> plane_normal(const std::array<Vec3, 4>& q, double distance) {
  const Vec3 n = (q[2] - q[0]).cross(q[3] - q[1]);
  if (!(n.norm() > 0.0)) return std::nullopt;
  const Vec3 unit = n.normalized();
  const Vec3 centre = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  for (const Vec3& p : q) {
    if (std::abs((p - centre).dot(unit)) > distance) return std::nullopt;
  }
  return unit;
}

bool within(const std::array<Vec3, 4>& q, const Vec3& origin, const Vec3& normal, double distance) {
  for (const Vec3& p : q) {
    if (std::abs((p - origin).dot(normal)) > distance) return false;
  }
  return true;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross(p[k], p[(k + 1) % p.size()]);
  return 0.5 * a;
}

// `subject` clipped to the convex, counter-clockwise `clip` (Sutherland-Hodgman).
std::vector<Vec2> clipped(std::vector<Vec2> subject, const std::vector<Vec2>& clip) {
  for (std::size_t k = 0; k < clip.size() && !subject.empty(); ++k) {
    const Vec2 a = clip[k], b = clip[(k + 1) % clip.size()];
    const auto inside = [&](const Vec2& p) { return cross(b - a, p - a) >= 0.0; };
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Vec2 p = subject[i], q = subject[(i + 1) % subject.size()];
      const bool pin = inside(p), qin = inside(q);
      if (pin) out.push_back(p);
      if (pin != qin) {
        const double t = cross(b - a, a - p) / cross(b - a, q - p);
        out.push_back(p + t * (q - p));
      }
    }
    subject = std::move(out);
  }
  return subject;
}

}  // namespace

std::optional<CoplanarPlanes> coplanar_planes(const geom::NurbsSurface& a, const geom::NurbsSurface& b,
                                              double distance) {
  const std::optional<std::array<Vec3, 4>> qa = corners(a), qb = corners(b);
  if (!qa || !qb) return std::nullopt;
  const std::optional<Vec3> na = plane_normal(*qa, distance), nb = plane_normal(*qb, distance);
  if (!na || !nb) return std::nullopt;
  if (!within(*qb, (*qa)[0], *na, distance) || !within(*qa, (*qb)[0], *nb, distance)) return std::nullopt;
  // In a frame of A's plane, both quadrilaterals counter-clockwise.
  const Vec3 e1 = ((*qa)[1] - (*qa)[0]).normalized(), e2 = na->cross(e1);
  const auto flat = [&](const std::array<Vec3, 4>& q) {
    std::vector<Vec2> p;
    for (const Vec3& x : q) p.emplace_back((x - (*qa)[0]).dot(e1), (x - (*qa)[0]).dot(e2));
    if (signed_area(p) < 0.0) std::reverse(p.begin(), p.end());
    return p;
  };
  const std::vector<Vec2> common = clipped(flat(*qa), flat(*qb));
  CoplanarPlanes out;
  out.common_area = common.size() >= 3 ? std::abs(signed_area(common)) : 0.0;
  return out;
}

}  // namespace brep::ssi
