// Tests for the mesh-vertex readers (OBJ, OFF and its variants, STL ascii and binary): the
// vertices come out, faces are ignored, shared STL corners are one point, and counts that lie
// are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::append_binary;
using test::catch_error;

PointCloud parse(const std::string& data, CloudFormat format) {
  ReadOptions options;
  options.format = format;
  return parse_point_cloud(data, options, "mem");
}

std::optional<Error> parse_error(const std::string& data, CloudFormat format) {
  return catch_error([&] { parse(data, format); });
}

const std::vector<Vec3> kTriangle = {{0, 0, 0}, {1, 0, 0}, {0, 1.5, -2}};

void expect_points(const PointCloud& cloud, const std::vector<Vec3>& expected = kTriangle) {
  ASSERT_EQ(cloud.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(cloud.points[i], expected[i]) << i;
}

void expect_error(const std::string& data, CloudFormat format, ErrorKind kind,
                  const std::string& message, std::int64_t line = 0) {
  const auto error = parse_error(data, format);
  ASSERT_TRUE(error) << message;
  EXPECT_EQ(error->kind(), kind);
  EXPECT_EQ(error->message(), message);
  EXPECT_EQ(error->line(), line);
}

TEST(ReadObjCloud, VerticesOnlyOtherLinesIgnored) {
  expect_points(
      parse("# mesh\nmtllib m.mtl\no thing\nv 0 0 0\nvn 0 0 1\nvt 0.5 0.5\nv 1 0 0 1.0\n"
            "v\t0 1.5 -2 0.1 0.2 0.3\nf 1 2 3\nf 1/1/1 2/2/2 3/3/3\nl 1 2\n",
            CloudFormat::kObj));
}

TEST(ReadObjCloud, BadVertices) {
  expect_error("v 1 2\n", CloudFormat::kObj, ErrorKind::kFormat, "expected 3 vertex coordinates",
               1);
  expect_error("v 0 0 0\nv 1 x 2\n", CloudFormat::kObj, ErrorKind::kFormat, "not a number: 'x'", 2);
  expect_error("v 0 nan 0\n", CloudFormat::kObj, ErrorKind::kBadGeometry, "non-finite coordinate",
               1);
}

TEST(ReadOffCloud, PlainAndVariants) {
  const std::string body = "3 1 0\n0 0 0\n1 0 0\n0 1.5 -2\n3 0 1 2\n";
  expect_points(parse("OFF\n" + body, CloudFormat::kOff));
  expect_points(parse("# comment first\nOFF # trailing comment\n\n" + body, CloudFormat::kOff));
  expect_points(parse("OFF 3 1 0\n0 0 0\n1 0 0\n0 1.5 -2\n3 0 1 2\n", CloudFormat::kOff));
  expect_points(
      parse("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1.5 -2 0 0 255 255\n"
            "3 0 1 2\n",
            CloudFormat::kOff));
  expect_points(
      parse("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1.5 -2 0 0 1\n3 0 1 2\n", CloudFormat::kOff));
  expect_points(parse("STCNOFF\n" + body, CloudFormat::kOff));
  expect_points(parse("4OFF\n3 1 0\n0 0 0 1\n2 0 0 2\n0 3 -4 2\n3 0 1 2\n", CloudFormat::kOff));
}

TEST(ReadOffCloud, CountsCheckedAgainstTheFile) {
  expect_error("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1.5 -2\n3 0 1 2\n", CloudFormat::kOff,
               ErrorKind::kFormat, "truncated: 0 of 1 faces", 6);
  expect_error("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1.5 -2\n3 0 1 2\n", CloudFormat::kOff,
               ErrorKind::kFormat, "truncated: 1 of 2 faces", 6);
  expect_error("OFF\n2 0 0\n0 0 0\n", CloudFormat::kOff, ErrorKind::kFormat,
               "truncated: 1 of 2 vertices", 3);
  expect_error("OFF\n1000000000 0 0\n0 0 0\n", CloudFormat::kOff, ErrorKind::kFormat,
               "the header claims 1000000000 vertices, more than the file can hold", 2);
  expect_error("OFF\n-3 1 0\n", CloudFormat::kOff, ErrorKind::kFormat,
               "bad OFF counts line: expected the number of vertices", 2);
}

TEST(ReadOffCloud, WrongMagicAndUnsupportedVariants) {
  expect_error("ply\n3 1 0\n", CloudFormat::kOff, ErrorKind::kFormat,
               "not an OFF file (no 'OFF' keyword)", 1);
  expect_error("OFF BINARY\n", CloudFormat::kOff, ErrorKind::kFormat,
               "binary OFF is not supported; write it as ascii OFF", 1);
  expect_error("nOFF\n4\n", CloudFormat::kOff, ErrorKind::kFormat,
               "nOFF (vertices of any dimension) is not supported", 1);
  expect_error("OFF\n1 0 0\n0 inf 0\n", CloudFormat::kOff, ErrorKind::kBadGeometry,
               "non-finite coordinate", 3);
}

TEST(ReadOffCloud, HomogeneousCoordinatesMustDivideToFinitePoints) {
  // w = 1e-310 (subnormal, yet not 0): 1 / w overflows to inf, which must not pass as a point.
  expect_error("4OFF\n3 0 0\n0 0 0 1\n1 2 3 1e-310\n0 1 0 1\n", CloudFormat::kOff,
               ErrorKind::kBadGeometry, "non-finite coordinate after dividing by w = 1e-310", 4);
  expect_error("4OFF\n3 0 0\n0 0 0 1\n1e300 0 0 -1e-300\n0 1 0 1\n", CloudFormat::kOff,
               ErrorKind::kBadGeometry, "non-finite coordinate after dividing by w = -1e-300", 4);
  expect_error("4OFF\n3 0 0\n0 0 0 1\n0 1 0 1\n1 1 1 0\n", CloudFormat::kOff,
               ErrorKind::kBadGeometry, "vertex at infinity (w = 0)", 5);
  // A small w whose quotients are finite is an ordinary point.
  const PointCloud cloud = parse("4OFF\n1 0 0\n1e-300 2e-300 0 1e-300\n", CloudFormat::kOff);
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_DOUBLE_EQ(cloud.points[0].x, 1.0);
  EXPECT_DOUBLE_EQ(cloud.points[0].y, 2.0);
}

// Two triangles of a square sharing an edge: six corners, four distinct positions.
const std::vector<Vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

std::string binary_stl(const std::vector<std::array<Vec3, 3>>& triangles, std::string head = "") {
  head.resize(80, ' ');
  std::string out = head;
  append_binary<std::uint32_t>(out, static_cast<std::uint32_t>(triangles.size()));
  for (const auto& triangle : triangles) {
    for (int i = 0; i < 3; ++i) append_binary<float>(out, 0.0f);  // normal
    for (const Vec3& p : triangle)
      for (double v : {p.x, p.y, p.z}) append_binary<float>(out, static_cast<float>(v));
    append_binary<std::uint16_t>(out, 0);
  }
  return out;
}

const std::vector<std::array<Vec3, 3>> kSquareTriangles = {{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}},
                                                           {{{0, 0, 0}, {1, 1, 0}, {0, 1, -0.0}}}};

TEST(ReadStlCloud, BinarySharedCornersBecomeOnePoint) {
  expect_points(parse(binary_stl(kSquareTriangles), CloudFormat::kStl), kSquare);
  // A binary header that starts with "solid", as some exporters write.
  expect_points(
      parse(binary_stl(kSquareTriangles, "solid exported by a CAD tool"), CloudFormat::kStl),
      kSquare);
}

TEST(ReadStlCloud, Ascii) {
  const std::string ascii =
      "solid square\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
      "   vertex 1 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n"
      "   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 -0\n  endloop\n endfacet\nendsolid square\n";
  expect_points(parse(ascii, CloudFormat::kStl), kSquare);
}

TEST(ReadStlCloud, BadFiles) {
  std::string lying = binary_stl(kSquareTriangles);
  lying.resize(lying.size() - 10);
  expect_error(lying, CloudFormat::kStl, ErrorKind::kFormat,
               "binary STL claims 2 triangles (184 bytes) but the file has 174 bytes");
  expect_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n",
               CloudFormat::kStl, ErrorKind::kFormat, "expected 3 vertex coordinates", 5);
  expect_error("solid x\nvertex 0 0 0\nvertex 1 0 0\nendsolid\n", CloudFormat::kStl,
               ErrorKind::kFormat, "2 vertex lines do not make whole triangles");
  expect_error("tiny", CloudFormat::kStl, ErrorKind::kFormat,
               "not an STL file (shorter than a binary header and no 'solid' keyword)");
  std::vector<std::array<Vec3, 3>> bad = kSquareTriangles;
  bad[1][2].x = std::nan("");
  expect_error(binary_stl(bad), CloudFormat::kStl, ErrorKind::kBadGeometry,
               "triangle 1 has a non-finite corner");
}

TEST(ReadMeshClouds, ByExtension) {
  const test::TempDir dir;
  test::write_bytes(dir.file("m.obj"), "v 0 0 0\nv 1 0 0\nv 0 1.5 -2\nf 1 2 3\n");
  test::write_bytes(dir.file("m.OFF"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1.5 -2\n3 0 1 2\n");
  test::write_bytes(dir.file("m.stl"), binary_stl({{{{0, 0, 0}, {1, 0, 0}, {0, 1.5, -2}}}}));
  for (const std::string name : {"m.obj", "m.OFF", "m.stl"})
    expect_points(read_point_cloud(dir.file(name)));
}

}  // namespace
}  // namespace geoskel
