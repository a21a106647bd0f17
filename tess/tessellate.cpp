#include "tess/tessellate.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/bounds.hpp"
#include "tess/edge_polylines.hpp"
#include "tess/parallel_for_each.hpp"
#include "tess/patch_mesher.hpp"

namespace brep::tess {

namespace {

// Rounds of polyline refinement where trims cross in a domain before giving up.
constexpr int kMaxBoundaryRounds = 6;

geom::Box3 bounds_of(const Solid& solid) {
  geom::Box3 box;
  for (const TrimmedPatch& p : solid.patches()) box.extend(geom::tight_box(p.surface));
  return box;
}

// A patch's domain polygons, and for each polygon point the segment it starts.
struct DomainPolygons {
  std::vector<std::vector<BoundaryPoint>> loops;
  std::vector<std::vector<int>> segment_of;
};

DomainPolygons polygons_of(const Solid& solid, const SolidBoundary& boundary, int patch) {
  DomainPolygons out;
  const CsgTree2D& region = solid.patch(patch).region;
  for (int l = 0; l < region.size(); ++l) {
    std::vector<BoundaryPoint> loop;
    std::vector<int> segments;
    const TrimLoop& trim = region.loop(l);
    for (int s = 0; s < trim.size(); ++s) {
      const SegmentPolyline& poly =
          boundary.polylines[static_cast<std::size_t>(patch)][static_cast<std::size_t>(l)][static_cast<std::size_t>(s)];
      const geom::NurbsCurve2& curve = trim.segments()[static_cast<std::size_t>(s)].curve;
      for (std::size_t i = 0; i + 1 < poly.params.size(); ++i) {
        loop.push_back({curve.evaluate(poly.params[i]), poly.vertices[i]});
        segments.push_back(s);
      }
    }
    out.loops.push_back(std::move(loop));
    out.segment_of.push_back(std::move(segments));
  }
  return out;
}

// Two faces that both cut the same ear off a nearly straight stretch of their common polyline
// give two triangles on the same three vertices, facing opposite ways: a fold of no volume
// whose long side would be an edge of four triangles. Both go; the mesh stays closed.
void cancel_folds(Mesh& mesh) {
  std::vector<std::pair<std::array<int, 3>, std::size_t>> keyed;
  keyed.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::array<int, 3> key = mesh.triangles[t];
    std::sort(key.begin(), key.end());
    keyed.emplace_back(key, t);
  }
  std::sort(keyed.begin(), keyed.end());
  // The parity of a triangle's vertex order: opposite parities face opposite ways.
  auto parity = [&](std::size_t t) {
    const auto& v = mesh.triangles[t];
    const int first = static_cast<int>(std::min_element(v.begin(), v.end()) - v.begin());
    return v[static_cast<std::size_t>((first + 1) % 3)] < v[static_cast<std::size_t>((first + 2) % 3)];
  };
  std::vector<char> drop(mesh.triangles.size(), 0);
  for (std::size_t i = 0; i + 1 < keyed.size(); ++i) {
    if (keyed[i].first != keyed[i + 1].first) continue;
    const std::size_t a = keyed[i].second, b = keyed[i + 1].second;
    if (drop[a] || drop[b] || parity(a) == parity(b)) continue;
    drop[a] = drop[b] = 1;
    ++i;
  }
  std::size_t kept = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (drop[t]) continue;
    mesh.triangles[kept] = mesh.triangles[t];
    mesh.triangle_corners[kept] = mesh.triangle_corners[t];
    mesh.triangle_faces[kept] = mesh.triangle_faces[t];
    ++kept;
  }
  mesh.triangles.resize(kept);
  mesh.triangle_corners.resize(kept);
  mesh.triangle_faces.resize(kept);
}

Mesh assemble(const Solid& solid, const SolidBoundary& boundary, std::vector<PatchMesh>& patches) {
  Mesh mesh;
  mesh.positions = boundary.positions;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const bool reversed = solid.patches()[p].reversed;
    const int face = static_cast<int>(p);
    mesh.face_solids.push_back(0);
    std::vector<int> corner(patches[p].vertices.size());
    for (std::size_t k = 0; k < patches[p].vertices.size(); ++k) {
      const PatchMesh::Vertex& v = patches[p].vertices[k];
      int position = v.shared;
      if (position < 0) {
        position = mesh.vertex_count();
        mesh.positions.push_back(v.point);
      }
      corner[k] = static_cast<int>(mesh.face_vertices.size());
      mesh.face_vertices.push_back({position, face, v.uv, reversed ? geom::Vec3(-v.normal) : v.normal});
    }
    for (const auto& t : patches[p].triangles) {
      std::array<int, 3> c{corner[static_cast<std::size_t>(t[0])], corner[static_cast<std::size_t>(t[1])],
                           corner[static_cast<std::size_t>(t[2])]};
      if (reversed) std::swap(c[1], c[2]);
      std::array<int, 3> v{};
      for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = mesh.face_vertices[static_cast<std::size_t>(c[static_cast<std::size_t>(i)])].position;
      // Triangles against a pole have two corners on one vertex: nothing of the surface.
      if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
      mesh.triangles.push_back(v);
      mesh.triangle_corners.push_back(c);
      mesh.triangle_faces.push_back(face);
    }
  }
  cancel_folds(mesh);
  return mesh;
}

}  // namespace

double chord_tolerance_for(const Model& model, const TessOptions& options) {
  if (options.chord_tolerance > 0.0) return options.chord_tolerance;
  geom::Box3 box;
  for (const Solid& s : model.solids) box.extend(bounds_of(s));
  for (const Solid& s : model.open_shells) box.extend(bounds_of(s));
  const double diagonal = box.diagonal();
  return diagonal > 0.0 ? 1e-3 * diagonal : 1e-3;
}

Mesh tessellate(const Solid& solid, const TessOptions& options, TessStats* stats) {
  TessOptions resolved = options;
  if (!(resolved.chord_tolerance > 0.0)) {
    const double diagonal = bounds_of(solid).diagonal();
    resolved.chord_tolerance = diagonal > 0.0 ? 1e-3 * diagonal : 1e-3;
  }
  if (!(resolved.angle_tolerance > 0.0) || !(resolved.angle_tolerance < 3.0)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("angle tolerance {} rad is not in (0, 3)", resolved.angle_tolerance));
  }
  PolylineOptions polyline{resolved.chord_tolerance, resolved.angle_tolerance, {}, resolved.threads};
  const PatchMeshOptions patch_options{resolved.chord_tolerance, resolved.angle_tolerance, resolved.max_face_vertices};
  const std::size_t n = solid.patches().size();
  TessStats local;
  local.faces = static_cast<int>(n);
  local.chord_tolerance = resolved.chord_tolerance;
  for (int round = 0;; ++round) {
    const SolidBoundary boundary = discretize_boundary(solid, polyline);
    std::vector<DomainPolygons> polygons(n);
    std::vector<PatchMeshResult> results(n);
    parallel_for_each(n, resolved.threads, [&](std::size_t p) {
      polygons[p] = polygons_of(solid, boundary, static_cast<int>(p));
      results[p] = mesh_patch(solid.patches()[p], polygons[p].loops, boundary.positions, patch_options);
    });
    std::set<int> groups;
    for (std::size_t p = 0; p < n; ++p) {
      for (const auto& [loop, index] : results[p].conflicts) {
        const int segment = polygons[p].segment_of[static_cast<std::size_t>(loop)][static_cast<std::size_t>(index)];
        groups.insert(boundary.group_of.at(SegmentUse{static_cast<int>(p), loop, segment}));
      }
    }
    for (std::size_t p = 0; p < n; ++p) {
      if (results[p].mesh) continue;
      if (!results[p].conflicts.empty() && round + 1 < kMaxBoundaryRounds) continue;
      throw Error(ErrorCode::kNotConverged, fmt::format("face {} cannot be triangulated: {}", p, results[p].error));
    }
    if (!groups.empty()) {
      for (int g : groups) ++polyline.refine_level[g];
      ++local.boundary_retries;
      continue;
    }
    std::vector<PatchMesh> meshes;
    meshes.reserve(n);
    for (auto& r : results) {
      if (r.mesh->at_vertex_limit) ++local.faces_at_vertex_limit;
      meshes.push_back(std::move(*r.mesh));
    }
    if (stats) *stats = local;
    return assemble(solid, boundary, meshes);
  }
}

Mesh tessellate(const Model& model, const TessOptions& options, TessStats* stats) {
  TessOptions resolved = options;
  resolved.chord_tolerance = chord_tolerance_for(model, options);
  Mesh out;
  TessStats total;
  total.chord_tolerance = resolved.chord_tolerance;
  auto add = [&](const Solid& solid, int index) {
    TessStats s;
    Mesh m;
    try {
      m = tessellate(solid, resolved, &s);
    } catch (const Error& e) {
      throw Error(e.code(), index >= 0 ? fmt::format("solid {}: {}", index, e.what()) : fmt::format("open shell: {}", e.what()));
    }
    std::fill(m.face_solids.begin(), m.face_solids.end(), index);
    out.append(m);
    total.faces += s.faces;
    total.faces_at_vertex_limit += s.faces_at_vertex_limit;
    total.boundary_retries += s.boundary_retries;
  };
  for (std::size_t s = 0; s < model.solids.size(); ++s) add(model.solids[s], static_cast<int>(s));
  for (const Solid& shell : model.open_shells) add(shell, -1);
  if (stats) *stats = total;
  return out;
}

}  // namespace brep::tess
