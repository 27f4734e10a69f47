// Tests for read_ply: the three encodings, every property type, skipped properties and
// elements (lists included, before and after the vertex element), and every error.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::append_binary;
using test::catch_error;

std::string header(const std::string& format, const std::string& declarations) {
  return "ply\nformat " + format + " 1.0\n" + declarations + "end_header\n";
}

PointCloud parse(const std::string& bytes) {
  std::istringstream in(bytes);
  return read_ply(in, "mem.ply");
}

std::optional<Error> parse_error(const std::string& bytes) {
  return catch_error([&] { parse(bytes); });
}

const std::vector<Vec3> kPoints = {{1.5, -2.25, 3.0}, {0.0, 4.0, -5.5}, {1e-3, 2e6, -7.125}};

void expect_points(const PointCloud& cloud, const std::vector<Vec3>& expected = kPoints) {
  ASSERT_EQ(cloud.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(cloud.points[i], expected[i]) << "point " << i;
  }
}

TEST(ReadPly, AsciiWithCommentsAndObjInfo) {
  const std::string bytes = header("ascii",
                                   "comment made by hand\nobj_info scanner 7\nelement vertex 3\n"
                                   "property float x\nproperty float y\nproperty float z\n") +
                            "1.5 -2.25 3\n0 4 -5.5\n0.001 2e6 -7.125\n";
  expect_points(parse(bytes));
}

TEST(ReadPly, AsciiSkipsOtherPropertiesAndElements) {
  const std::string bytes =
      header("ascii",
             "element face 2\nproperty list uchar int vertex_indices\nproperty uchar flag\n"
             "element vertex 3\nproperty uchar red\nproperty double x\nproperty float nx\n"
             "property double y\nproperty double z\nproperty float ny\n"
             "element edge 1\nproperty int vertex1\nproperty int vertex2\n") +
      "3 0 1 2 7\n4 0 1 2 2 9\n"
      "255 1.5 0.1 -2.25 3 0.2\n\n0 0 0 4 -5.5 0\n12 0.001 1 2e6 -7.125 1\n"
      "0 1\n";
  expect_points(parse(bytes));
}

TEST(ReadPly, AsciiAcceptsCrLfLineEndings) {
  const std::string bytes =
      "ply\r\nformat ascii 1.0\r\ncomment crlf\r\nelement vertex 3\r\nproperty float x\r\n"
      "property float y\r\nproperty float z\r\nend_header\r\n1.5 -2.25 3\r\n0 4 -5.5\r\n"
      "0.001 2e6 -7.125\r\n";
  expect_points(parse(bytes));
}

TEST(ReadPly, AsciiLastLineWithoutNewline) {
  const std::string bytes =
      header("ascii", "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n") +
      "1 2 3";
  expect_points(parse(bytes), {{1, 2, 3}});
}

std::string binary_cloud(bool big_endian, bool use_double) {
  const std::string type = use_double ? "double" : "float";
  std::string bytes = header(big_endian ? "binary_big_endian" : "binary_little_endian",
                             "element vertex 3\nproperty " + type + " x\nproperty " + type +
                                 " y\nproperty " + type + " z\n");
  for (const Vec3& p : kPoints) {
    for (double v : {p.x, p.y, p.z}) {
      if (use_double)
        append_binary(bytes, v, big_endian);
      else
        append_binary(bytes, static_cast<float>(v), big_endian);
    }
  }
  return bytes;
}

std::vector<Vec3> as_float(const std::vector<Vec3>& points) {
  std::vector<Vec3> out;
  for (const Vec3& p : points)
    out.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  return out;
}

TEST(ReadPly, BinaryLittleEndianFloat) {
  expect_points(parse(binary_cloud(false, false)), as_float(kPoints));
}
TEST(ReadPly, BinaryLittleEndianDouble) { expect_points(parse(binary_cloud(false, true))); }
TEST(ReadPly, BinaryBigEndianFloat) {
  expect_points(parse(binary_cloud(true, false)), as_float(kPoints));
}
TEST(ReadPly, BinaryBigEndianDouble) { expect_points(parse(binary_cloud(true, true))); }

// Every scalar type, under both names, as coordinates and as skipped properties.
TEST(ReadPly, BinaryAllScalarTypes) {
  for (const bool big : {false, true}) {
    std::string bytes = header(big ? "binary_big_endian" : "binary_little_endian",
                               "element vertex 2\nproperty char a\nproperty int16 x\n"
                               "property uint b\nproperty uint32 y\nproperty int8 c\n"
                               "property ushort d\nproperty float64 z\nproperty uint16 e\n"
                               "property int32 f\nproperty uchar g\nproperty float32 h\n");
    for (int i = 0; i < 2; ++i) {
      append_binary<std::int8_t>(bytes, -1, big);
      append_binary<std::int16_t>(bytes, static_cast<std::int16_t>(-300 - i), big);
      append_binary<std::uint32_t>(bytes, 7, big);
      append_binary<std::uint32_t>(bytes, 4000000000u + static_cast<std::uint32_t>(i), big);
      append_binary<std::int8_t>(bytes, 3, big);
      append_binary<std::uint16_t>(bytes, 65535, big);
      append_binary<double>(bytes, 0.1 * i, big);
      append_binary<std::uint16_t>(bytes, 1, big);
      append_binary<std::int32_t>(bytes, -5, big);
      append_binary<std::uint8_t>(bytes, 200, big);
      append_binary<float>(bytes, 2.5f, big);
    }
    expect_points(parse(bytes), {{-300, 4000000000.0, 0.0}, {-301, 4000000001.0, 0.1}});
  }
}

TEST(ReadPly, BinarySignedAndUnsignedBytesAsCoordinates) {
  std::string bytes = header("binary_little_endian",
                             "element vertex 1\nproperty char x\nproperty uchar y\n"
                             "property short z\n");
  append_binary<std::int8_t>(bytes, -128);
  append_binary<std::uint8_t>(bytes, 255);
  append_binary<std::int16_t>(bytes, -32768);
  expect_points(parse(bytes), {{-128, 255, -32768}});
}

// Faces with lists of different lengths before the vertices force a record-by-record walk.
TEST(ReadPly, BinarySkipsListElementsBeforeAndAfterVertices) {
  for (const bool big : {false, true}) {
    std::string bytes =
        header(big ? "binary_big_endian" : "binary_little_endian",
               "element face 2\nproperty uchar flag\nproperty list uchar int vertex_indices\n"
               "property list ushort float weights\n"
               "element vertex 3\nproperty float nx\nproperty double x\nproperty double y\n"
               "property uchar red\nproperty double z\nproperty list uint8 int32 tags\n"
               "element face2 1\nproperty list uchar int vertex_indices\n");
    append_binary<std::uint8_t>(bytes, 1, big);
    append_binary<std::uint8_t>(bytes, 3, big);
    for (int k : {0, 1, 2}) append_binary<std::int32_t>(bytes, k, big);
    append_binary<std::uint16_t>(bytes, 0, big);
    append_binary<std::uint8_t>(bytes, 2, big);
    append_binary<std::uint8_t>(bytes, 4, big);
    for (int k : {0, 1, 2, 3}) append_binary<std::int32_t>(bytes, k, big);
    append_binary<std::uint16_t>(bytes, 2, big);
    append_binary<float>(bytes, 0.5f, big);
    append_binary<float>(bytes, 0.25f, big);
    int tags = 0;
    for (const Vec3& p : kPoints) {
      append_binary<float>(bytes, 1.0f, big);
      append_binary<double>(bytes, p.x, big);
      append_binary<double>(bytes, p.y, big);
      append_binary<std::uint8_t>(bytes, 9, big);
      append_binary<double>(bytes, p.z, big);
      append_binary<std::uint8_t>(bytes, static_cast<std::uint8_t>(tags), big);
      for (int k = 0; k < tags; ++k) append_binary<std::int32_t>(bytes, k, big);
      ++tags;
    }
    append_binary<std::uint8_t>(bytes, 3, big);
    for (int k : {0, 1, 2}) append_binary<std::int32_t>(bytes, k, big);
    expect_points(parse(bytes));
  }
}

// The TreePointCloud files: float x y z, then an empty face element with extra properties.
TEST(ReadPly, BinaryWithEmptyFaceElementAfterVertices) {
  std::string bytes = header("binary_little_endian",
                             "comment author: someone\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 0\n"
                             "property uchar intensity\nproperty list uchar int vertex_indices\n");
  for (const Vec3& p : kPoints)
    for (double v : {p.x, p.y, p.z}) append_binary(bytes, static_cast<float>(v));
  expect_points(parse(bytes), as_float(kPoints));
}

TEST(ReadPly, BinaryHeaderWithCrLf) {
  std::string bytes =
      "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 1\r\nproperty double x\r\n"
      "property double y\r\nproperty double z\r\nend_header\r\n";
  // The first data byte is '\r' and the second '\n' on purpose: they must not be taken for
  // part of the header's line ending.
  const std::uint64_t bits = 0x3FF0000000000A0DULL;
  double x = 0.0;
  std::memcpy(&x, &bits, sizeof x);
  append_binary<double>(bytes, x);
  append_binary<double>(bytes, 2.0);
  append_binary<double>(bytes, 3.0);
  expect_points(parse(bytes), {{x, 2.0, 3.0}});
}

TEST(ReadPly, ZeroVerticesGiveAnEmptyCloud) {
  const std::string bytes =
      header("binary_little_endian",
             "element vertex 0\nproperty float x\nproperty float y\nproperty float z\n");
  EXPECT_TRUE(parse(bytes).empty());
}

TEST(ReadPly, RejectsMissingMagic) {
  const auto error = parse_error("hello\nformat ascii 1.0\nend_header\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_NE(error->message().find("not a PLY"), std::string::npos);
  EXPECT_EQ(error->path(), "mem.ply");
}

TEST(ReadPly, RejectsBadHeaderLines) {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::vector<std::pair<std::string, std::int64_t>> cases = {
      {"ply\nformat ascii 1.0\nelement vertex 1\nbogus line\n" + xyz + "end_header\n", 4},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", 4},
      {"ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n", 3},
      {"ply\nformat ebcdic 1.0\nelement vertex 1\n" + xyz + "end_header\n", 2},
      {"ply\nformat ascii 2.0\nelement vertex 1\n" + xyz + "end_header\n", 2},
      {"ply\nformat ascii 1.0\nelement vertex many\n" + xyz + "end_header\n", 3},
      {"ply\nformat ascii 1.0\nelement vertex -1\n" + xyz + "end_header\n", 3},
      {"ply\nformat ascii 1.0\nelement face 1\nproperty list float int v\nend_header\n", 4},
      {"ply\nelement vertex 1\n" + xyz + "end_header\n", 6},
  };
  for (const auto& [bytes, line] : cases) {
    const auto error = parse_error(bytes);
    ASSERT_TRUE(error) << bytes;
    EXPECT_EQ(error->kind(), ErrorKind::kFormat) << bytes;
    EXPECT_EQ(error->line(), line) << error->what();
  }
}

TEST(ReadPly, RejectsMissingEndHeader) {
  const auto error = parse_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("end_header"), std::string::npos);
}

TEST(ReadPly, RejectsMissingVertexElementOrCoordinate) {
  auto error = parse_error(header("ascii", "element face 0\nproperty uchar a\n"));
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_NE(error->message().find("vertex"), std::string::npos);

  error = parse_error(header("ascii", "element vertex 1\nproperty float x\nproperty float z\n") +
                      "1 2\n");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("'y'"), std::string::npos) << error->what();

  error = parse_error(header("ascii",
                             "element vertex 1\nproperty float x\nproperty list uchar float y\n"
                             "property float z\n") +
                      "1 1 2 3\n");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("'y'"), std::string::npos) << error->what();
}

TEST(ReadPly, RejectsTruncatedBinary) {
  std::string bytes = binary_cloud(false, true);
  bytes.resize(bytes.size() - 1);
  const auto error = parse_error(bytes);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->message(), "file ends after 2 of 3 vertices");
}

TEST(ReadPly, RejectsTruncatedBinaryListElement) {
  std::string bytes = header("binary_little_endian",
                             "element vertex 1\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 2\n"
                             "property list uchar int vertex_indices\n");
  for (int k = 0; k < 3; ++k) append_binary<float>(bytes, 1.0f);
  append_binary<std::uint8_t>(bytes, 3);
  for (int k : {0, 1, 2}) append_binary<std::int32_t>(bytes, k);
  append_binary<std::uint8_t>(bytes, 3);
  append_binary<std::int32_t>(bytes, 0);
  const auto error = parse_error(bytes);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "file ends after 1 of 2 faces");
}

// A fixed-size element after a list element is checked when reached, not read past the end.
TEST(ReadPly, RejectsTruncatedBinaryAfterListElement) {
  std::string bytes = header("binary_little_endian",
                             "element face 1\nproperty list uchar int vertex_indices\n"
                             "element vertex 5\nproperty float x\nproperty float y\n"
                             "property float z\nelement edge 1000000000000\nproperty int a\n");
  append_binary<std::uint8_t>(bytes, 1);
  append_binary<std::int32_t>(bytes, 0);
  for (int k = 0; k < 6; ++k) append_binary<float>(bytes, 1.0f);
  auto error = parse_error(bytes);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "file ends after 2 of 5 vertices");
  for (int k = 0; k < 9; ++k) append_binary<float>(bytes, 1.0f);
  error = parse_error(bytes);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "file ends after 0 of 1000000000000 edges");
}

TEST(ReadPly, RejectsNegativeListLength) {
  std::string bytes = header("binary_little_endian",
                             "element face 1\nproperty list int int vertex_indices\n"
                             "element vertex 0\nproperty float x\nproperty float y\n"
                             "property float z\n");
  append_binary<std::int32_t>(bytes, -2);
  append_binary<std::int32_t>(bytes, 0);
  const auto error = parse_error(bytes);
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("negative"), std::string::npos) << error->what();
}

TEST(ReadPly, RejectsTruncatedAscii) {
  const auto error = parse_error(
      header("ascii", "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n") +
      "1 2 3\n4 5 6\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "file ends after 2 of 3 vertices");
}

// A corrupt or hostile count must fail from the header alone, before any allocation.
TEST(ReadPly, RejectsHugeVertexCountQuickly) {
  for (const std::string format : {"binary_little_endian", "binary_big_endian", "ascii"}) {
    std::string bytes = header(format,
                               "element vertex 1000000000000\nproperty float x\n"
                               "property float y\nproperty float z\n");
    bytes += format == "ascii" ? "1 2 3\n" : std::string(12, '\0');
    const auto start = std::chrono::steady_clock::now();
    const auto error = parse_error(bytes);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(error) << format;
    EXPECT_EQ(error->kind(), ErrorKind::kFormat);
    EXPECT_NE(error->message().find("1000000000000 vertices"), std::string::npos) << error->what();
    EXPECT_LT(seconds, 0.5) << format;
  }
}

TEST(ReadPly, RejectsHugeCountInAnotherElement) {
  std::string bytes =
      header("binary_little_endian",
             "element face 4000000000\nproperty list uchar int vertex_indices\n"
             "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n");
  bytes += std::string(100, '\0');
  const auto error = parse_error(bytes);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "file ends after 100 of 4000000000 faces");
}

TEST(ReadPly, RejectsNonNumericAsciiWithLineNumber) {
  const auto error = parse_error(
      header("ascii", "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n") +
      "1 2 3\n4 five 6\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->line(), 9);
  EXPECT_EQ(error->message(), "not a number: 'five'");
}

TEST(ReadPly, RejectsWrongNumberOfAsciiValues) {
  const std::string declarations =
      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  auto error = parse_error(header("ascii", declarations) + "1 2\n");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("too few"), std::string::npos);
  error = parse_error(header("ascii", declarations) + "1 2 3 4\n");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("too many"), std::string::npos);
}

TEST(ReadPly, RejectsNonFiniteCoordinates) {
  auto error = parse_error(
      header("ascii", "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n") +
      "1 2 3\n4 nan 6\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
  EXPECT_EQ(error->message(), "vertex 1 has a non-finite coordinate");
  EXPECT_EQ(error->line(), 9);

  std::string bytes = header("binary_little_endian",
                             "element vertex 18\nproperty float x\nproperty float y\n"
                             "property float z\n");
  for (int i = 0; i < 18; ++i) {
    append_binary<float>(bytes, 1.0f);
    append_binary<float>(bytes, i == 17 ? std::numeric_limits<float>::infinity() : 2.0f);
    append_binary<float>(bytes, 3.0f);
  }
  error = parse_error(bytes);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
  EXPECT_EQ(error->message(), "vertex 17 has a non-finite coordinate");
}

TEST(ReadPly, NonFiniteValuesInSkippedPropertiesAreFine) {
  const std::string bytes =
      header("ascii",
             "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
             "property float quality\n") +
      "1 2 3 nan\n";
  expect_points(parse(bytes), {{1, 2, 3}});
}

// Corrupted files (bytes flipped, truncated anywhere) must give an Error, never a crash or a
// hang; run under the sanitizers this also checks that no read goes past the buffer.
TEST(ReadPly, MutatedInputsOnlyThrowError) {
  std::vector<std::string> seeds = {binary_cloud(false, false), binary_cloud(true, true)};
  seeds.push_back(header("ascii",
                         "element face 2\nproperty list uchar int vertex_indices\n"
                         "element vertex 3\nproperty float x\nproperty float y\n"
                         "property float z\n") +
                  "3 0 1 2\n2 0 1\n1.5 -2.25 3\n0 4 -5.5\n0.001 2e6 -7.125\n");
  std::string listed = header("binary_little_endian",
                              "element face 2\nproperty list uchar int vertex_indices\n"
                              "element vertex 2\nproperty double x\nproperty double y\n"
                              "property double z\n");
  for (int f = 0; f < 2; ++f) {
    append_binary<std::uint8_t>(listed, 2);
    append_binary<std::int32_t>(listed, 0);
    append_binary<std::int32_t>(listed, 1);
  }
  for (int k = 0; k < 6; ++k) append_binary<double>(listed, k);
  seeds.push_back(listed);

  std::mt19937 random(12345);
  for (const std::string& seed : seeds) {
    for (std::size_t cut = 0; cut <= seed.size(); ++cut) {
      try {
        parse(seed.substr(0, cut));
      } catch (const Error&) {
      }
    }
    for (int trial = 0; trial < 2000; ++trial) {
      std::string bytes = seed;
      const int flips = 1 + static_cast<int>(random() % 4);
      for (int k = 0; k < flips; ++k)
        bytes[random() % bytes.size()] = static_cast<char>(random() % 256);
      try {
        parse(bytes);
      } catch (const Error&) {
      }
    }
  }
}

TEST(ReadPly, ReadsTreePointCloudFiles) {
  const std::string small = test::shared_data("trees/tree_small_0_res_100.ply");
  if (small.empty()) GTEST_SKIP() << "shared data not found (GEOSKEL_SHARED_DATA_DIR)";
  std::ifstream in(small, std::ios::binary);
  const PointCloud cloud = read_ply(in, small);
  EXPECT_EQ(cloud.size(), 2196u);
  for (const Vec3& p : cloud.points) ASSERT_TRUE(is_finite(p));

  // Every PLY of the set loads with its documented count.
  const std::vector<std::pair<std::string, std::size_t>> counts = {
      {"trees/tree_medium_0_res_100.ply", 2054},
      {"trees/tree_large_0_res_100.ply", 2793},
      {"trees/tree_small_0_res_150.ply", 4919},
      {"trees/tree_large_0_res_50.ply", 677}};
  for (const auto& [name, count] : counts) {
    const std::string path = test::shared_data(name);
    if (path.empty()) continue;
    std::ifstream file(path, std::ios::binary);
    EXPECT_EQ(read_ply(file, path).size(), count) << name;
  }
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(small).parent_path())) {
    if (entry.path().extension() != ".ply") continue;
    std::ifstream file(entry.path(), std::ios::binary);
    EXPECT_FALSE(read_ply(file, entry.path().string()).empty()) << entry.path();
  }
}

}  // namespace
}  // namespace geoskel
