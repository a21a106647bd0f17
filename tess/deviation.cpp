#include "tess/deviation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace brep::tess {

namespace {

// The distance from p to the surface near (u, v): Gauss-Newton on |S - p|^2 kept in the domain.
double distance_near(const geom::NurbsSurface& s, const geom::Vec3& p, geom::Vec2 uv) {
  const geom::Vec2 lo(s.first_u(), s.first_v()), hi(s.last_u(), s.last_v());
  double best = (s.evaluate(uv.x(), uv.y()) - p).norm();
  for (int iteration = 0; iteration < 20; ++iteration) {
    const geom::SurfaceD1 d = s.evaluate_d1(uv.x(), uv.y());
    const geom::Vec3 r = d.point - p;
    best = std::min(best, r.norm());
    Eigen::Matrix2d a;
    a << d.du.dot(d.du), d.du.dot(d.dv), d.du.dot(d.dv), d.dv.dot(d.dv);
    const Eigen::Vector2d g(d.du.dot(r), d.dv.dot(r));
    // Levenberg damping keeps the step finite where a parameter direction degenerates (poles).
    a.diagonal().array() += 1e-12 * (a.trace() + 1e-300);
    const Eigen::Vector2d step = a.ldlt().solve(-g);
    if (!step.allFinite()) break;
    const geom::Vec2 next = (uv + step).cwiseMax(lo).cwiseMin(hi);
    if ((next - uv).norm() <= 1e-15 * (1.0 + uv.norm())) break;
    uv = next;
  }
  return std::min(best, (s.evaluate(uv.x(), uv.y()) - p).norm());
}

}  // namespace

Deviation deviation(const Mesh& mesh, const std::vector<const geom::NurbsSurface*>& faces) {
  Deviation out;
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int face = mesh.triangle_faces[t];
    if (face < 0 || face >= static_cast<int>(faces.size()) || faces[static_cast<std::size_t>(face)] == nullptr) continue;
    const geom::NurbsSurface& s = *faces[static_cast<std::size_t>(face)];
    geom::Vec3 x[3];
    geom::Vec2 uv[3];
    for (int i = 0; i < 3; ++i) {
      const FaceVertex& fv = mesh.face_vertices[static_cast<std::size_t>(mesh.triangle_corners[t][static_cast<std::size_t>(i)])];
      x[i] = mesh.positions[static_cast<std::size_t>(fv.position)];
      uv[i] = fv.uv;
    }
    auto measure = [&](const geom::Vec3& p, const geom::Vec2& start) {
      const double d = distance_near(s, p, start);
      sum += d;
      ++out.samples;
      if (d > out.max) {
        out.max = d;
        out.worst_triangle = static_cast<int>(t);
      }
    };
    measure((x[0] + x[1] + x[2]) / 3.0, (uv[0] + uv[1] + uv[2]) / 3.0);
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      measure(0.5 * (x[i] + x[j]), 0.5 * (uv[i] + uv[j]));
      measure((4.0 * x[i] + x[j] + x[k]) / 6.0, (4.0 * uv[i] + uv[j] + uv[k]) / 6.0);
    }
  }
  out.mean = out.samples > 0 ? sum / static_cast<double>(out.samples) : 0.0;
  return out;
}

std::vector<const geom::NurbsSurface*> face_surfaces(const Model& model) {
  std::vector<const geom::NurbsSurface*> out;
  for (const Solid& s : model.solids) {
    for (const TrimmedPatch& p : s.patches()) out.push_back(&p.surface);
  }
  for (const Solid& s : model.open_shells) {
    for (const TrimmedPatch& p : s.patches()) out.push_back(&p.surface);
  }
  return out;
}

}  // namespace brep::tess
