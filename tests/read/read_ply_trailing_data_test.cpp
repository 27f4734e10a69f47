// A PLY body that holds more than its header declares is refused, in ascii and binary alike,
// by every reader that decodes PLY bodies (clouds, skeletons); trailing whitespace is not data.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::append_binary;
using test::catch_error;

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

std::string header(const std::string& format, int vertices, const std::string& more = "") {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) + "\n" +
         kXyz + more + "end_header\n";
}

std::string binary_vertices(int count) {
  std::string out;
  for (int i = 0; i < 3 * count; ++i) append_binary<float>(out, static_cast<float>(i));
  return out;
}

PointCloud parse(const std::string& bytes) {
  std::istringstream in(bytes);
  return read_ply(in, "mem.ply");
}

TEST(ReadPlyTrailingData, AsciiLinesBeyondTheCountAreRefusedWithTheirLine) {
  // Five vertex lines under a header that declares three: lines 11 and 12 would be lost.
  const auto error =
      catch_error([] { parse(header("ascii", 3) + "0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 0\n"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->path(), "mem.ply");
  EXPECT_EQ(error->line(), 11);
  EXPECT_EQ(error->message(),
            "more data after the 3 vertices the header declares (a count too small, or trailing "
            "data)");
}

TEST(ReadPlyTrailingData, BinaryBytesBeyondTheCountAreRefused) {
  const auto error =
      catch_error([] { parse(header("binary_little_endian", 3) + binary_vertices(5)); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->message(),
            "more 24 bytes after the 3 vertices the header declares (a count too small, or "
            "trailing data)");
}

TEST(ReadPlyTrailingData, TheLastElementIsNamed) {
  const auto error = catch_error([] {
    parse(header("ascii", 1, "element face 1\nproperty list uchar int vertex_indices\n") +
          "0 0 0\n3 0 0 0\n3 0 0 0\n");
  });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(),
            "more data after the 1 face the header declares (a count too small, or trailing "
            "data)");
}

TEST(ReadPlyTrailingData, TrailingWhitespaceIsNotData) {
  EXPECT_EQ(parse(header("ascii", 2) + "0 0 0\n1 2 3\n\n  \r\n\t\n").size(), 2u);
  EXPECT_EQ(parse(header("binary_little_endian", 2) + binary_vertices(2) + "\n").size(), 2u);
  EXPECT_EQ(parse(header("binary_big_endian", 2) + binary_vertices(2) + "\r\n ").size(), 2u);
}

TEST(ReadPlyTrailingData, SkeletonFilesAreCheckedToo) {
  test::TempDir dir;
  const std::string path = dir.file("skeleton.ply");
  test::write_bytes(
      path, header("ascii", 2, "element edge 1\nproperty int vertex1\nproperty int vertex2\n") +
                "0 0 0\n1 0 0\n0 1\n1 0\n");
  const auto error = catch_error([&] { read_skeleton(path); });
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("after the 1 edge the header declares"), std::string::npos)
      << error->what();
}

}  // namespace
}  // namespace geoskel
