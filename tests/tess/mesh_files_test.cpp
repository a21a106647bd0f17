// Mesh files read back with the same triangles, shared vertices and normals; bad paths and
// extensions give clear errors and leave nothing behind.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/primitives.hpp"
#include "tess/mesh_files.hpp"
#include "tess/tessellate.hpp"
#include "tests/support/mesh_readers.hpp"

namespace brep::tess {
namespace {

namespace fs = std::filesystem;

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / fs::path("brep_mesh_files_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    Model model;
    model.solids.push_back(make_cylinder(1.0, 2.0, Placement{{5, 0, 0}}));
    TessOptions options;
    options.chord_tolerance = 0.01;
    mesh_ = tessellate(model, options);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
  Mesh mesh_;
};

TEST_F(MeshFiles, BinaryAndAsciiStlHoldEveryTriangle) {
  for (bool ascii : {false, true}) {
    const std::string file = path(ascii ? "a.stl" : "b.stl");
    write_mesh(file, mesh_, {ascii, "mm"});
    const test::ReadMesh read = test::read_stl(file);
    ASSERT_EQ(read.triangles.size(), mesh_.triangles.size());
    const double precision = ascii ? 1e-15 : 1e-6;  // binary STL is in floats
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      for (int i = 0; i < 3; ++i) {
        const geom::Vec3& p = mesh_.positions[static_cast<std::size_t>(mesh_.triangles[t][static_cast<std::size_t>(i)])];
        ASSERT_LE((read.positions[3 * t + static_cast<std::size_t>(i)] - p).norm(), precision * 10.0);
      }
      // Facet normals agree with the winding (outward).
      const geom::Vec3 a = read.positions[3 * t], b = read.positions[3 * t + 1], c = read.positions[3 * t + 2];
      EXPECT_GT((b - a).cross(c - a).dot(read.normals[t]), 0.0);
    }
  }
}

TEST_F(MeshFiles, ObjAndPlyKeepSharedVertices) {
  write_mesh(path("m.obj"), mesh_);
  write_mesh(path("m.ply"), mesh_);
  for (const test::ReadMesh& read : {test::read_obj(path("m.obj")), test::read_ply(path("m.ply"))}) {
    ASSERT_EQ(read.positions.size(), mesh_.positions.size());
    ASSERT_EQ(read.triangles, mesh_.triangles);
    for (std::size_t i = 0; i < read.positions.size(); ++i) ASSERT_EQ(read.positions[i], mesh_.positions[i]);
  }
  // OBJ's normals are the exact ones, one per face use of a vertex.
  const test::ReadMesh obj = test::read_obj(path("m.obj"));
  ASSERT_EQ(obj.normals.size(), mesh_.face_vertices.size());
  for (std::size_t i = 0; i < obj.normals.size(); ++i) EXPECT_LE((obj.normals[i] - mesh_.face_vertices[i].normal).norm(), 1e-8);
}

TEST_F(MeshFiles, GlbIsInMetresWithAVertexPerFaceUse) {
  write_mesh(path("m.glb"), mesh_, {false, "mm"});
  const test::ReadMesh read = test::read_glb(path("m.glb"));
  ASSERT_EQ(read.positions.size(), mesh_.face_vertices.size());
  ASSERT_EQ(read.triangles, mesh_.triangle_corners);
  for (std::size_t i = 0; i < read.positions.size(); ++i) {
    const geom::Vec3& p = mesh_.positions[static_cast<std::size_t>(mesh_.face_vertices[i].position)];
    ASSERT_LE((read.positions[i] - 1e-3 * p).norm(), 1e-8);
    ASSERT_LE((read.normals[i] - mesh_.face_vertices[i].normal).norm(), 1e-6);
  }
  EXPECT_THROW(write_mesh(path("n.glb"), mesh_, {false, "furlong"}), Error);
}

TEST_F(MeshFiles, BadTargetsAreErrorsThatLeaveNothingBehind) {
  EXPECT_FALSE(mesh_format_of("x.step").has_value());
  EXPECT_EQ(mesh_format_of("X.STL"), MeshFormat::kStlBinary);
  try {
    write_mesh(path("m.xyz"), mesh_);
    FAIL() << "no error for an unknown extension";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.xyz"), std::string::npos) << e.what();
  }
  const std::string missing = path("no/such/dir/m.stl");
  try {
    write_mesh(missing, mesh_);
    FAIL() << "no error for a missing directory";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  // An existing file survives a failed write untouched.
  const std::string keep = path("keep.stl");
  { std::ofstream(keep) << "old"; }
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(dir_.c_str(), W_OK) != 0) {  // root writes anyway: then there is nothing to test
    EXPECT_THROW(write_mesh(keep, mesh_), Error);
    std::ifstream in(keep);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "old");
  }
  fs::permissions(dir_, fs::perms::owner_all);
}

}  // namespace
}  // namespace brep::tess
