// Tests for write_tube_mesh: each format's layout, deterministic bytes, refusals.

#include <gtest/gtest.h>

#include <cstring>

#include "geoskel/error.hpp"
#include "geoskel/tubes.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

/// A tetrahedron, outward-oriented.
TriangleMesh tetrahedron() {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.0 / 3.0}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  mesh.piece_first_triangle = {0};
  return mesh;
}

TEST(WriteTubeMesh, ObjListsVerticesThenOneBasedFaces) {
  const test::TempDir dir;
  write_tube_mesh(tetrahedron(), dir.file("t.obj"));
  const std::string text = test::read_bytes(dir.file("t.obj"));
  EXPECT_NE(text.find("\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0.3333333333333333\n"
                      "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.rfind("# geoskel ", 0), 0u);
}

TEST(WriteTubeMesh, PlyIsBinaryLittleEndianWithDoubles) {
  const test::TempDir dir;
  write_tube_mesh(tetrahedron(), dir.file("t.PLY"));
  const std::string bytes = test::read_bytes(dir.file("t.PLY"));
  const std::string end = "end_header\n";
  const std::size_t data = bytes.find(end) + end.size();
  EXPECT_NE(bytes.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_NE(bytes.find("element vertex 4\nproperty double x\nproperty double y\nproperty double "
                       "z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"),
            std::string::npos);
  ASSERT_EQ(bytes.size() - data, 4 * 24u + 4 * 13u);
  std::string expected;
  test::append_binary(expected, 1.0 / 3.0);
  EXPECT_EQ(bytes.substr(data + 3 * 24 + 16, 8), expected);
  EXPECT_EQ(bytes[data + 4 * 24], 3);
}

TEST(WriteTubeMesh, StlHasHeaderCountNormalsAndCorners) {
  const test::TempDir dir;
  write_tube_mesh(tetrahedron(), dir.file("t.stl"));
  const std::string bytes = test::read_bytes(dir.file("t.stl"));
  ASSERT_EQ(bytes.size(), 84u + 4 * 50u);
  EXPECT_NE(bytes.rfind("solid", 0), 0u);  // would read as ASCII STL
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, 4u);
  float normal[3];
  std::memcpy(normal, bytes.data() + 84, 12);  // first facet: z = 0, facing -z
  EXPECT_FLOAT_EQ(normal[2], -1.0f);
}

TEST(WriteTubeMesh, SameMeshSameBytesAndUnknownExtensionsRefused) {
  const test::TempDir dir;
  write_tube_mesh(tetrahedron(), dir.file("a.obj"));
  write_tube_mesh(tetrahedron(), dir.file("b.obj"));
  EXPECT_EQ(test::read_bytes(dir.file("a.obj")), test::read_bytes(dir.file("b.obj")));
  EXPECT_TRUE(is_tube_mesh_path("x.Stl"));
  EXPECT_FALSE(is_tube_mesh_path("x.swc"));
  try {
    write_tube_mesh(tetrahedron(), dir.file("t.vtk"));
    ADD_FAILURE() << "unknown extension accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadParams);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("t.vtk")));
}

}  // namespace
}  // namespace geoskel
