// Tests for the PCD reader: ascii, binary and binary_compressed data; field types, COUNT > 1,
// padding fields; NaN points of organised clouds dropped and counted; and headers that lie.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::append_binary;
using test::catch_error;

PointCloud parse(const std::string& data, ReadInfo* info = nullptr) {
  ReadOptions options;
  options.format = CloudFormat::kPcd;
  return parse_point_cloud(data, options, "mem.pcd", info);
}

std::optional<Error> parse_error(const std::string& data) {
  return catch_error([&] { parse(data); });
}

std::string header(const std::string& fields, const std::string& sizes, const std::string& types,
                   const std::string& counts, std::uint64_t width, std::uint64_t height,
                   const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
         sizes + "\nTYPE " + types + "\nCOUNT " + counts + "\nWIDTH " + std::to_string(width) +
         "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(width * height) + "\nDATA " + data + "\n";
}

const std::vector<Vec3> kTwo = {{1, 2, 3}, {-4.5, 0.25, 6e3}};

void expect_points(const PointCloud& cloud, const std::vector<Vec3>& expected = kTwo) {
  ASSERT_EQ(cloud.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(cloud.points[i], expected[i]) << i;
}

TEST(ReadPcd, Ascii) {
  expect_points(
      parse(header("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "ascii") + "1 2 3\n-4.5 0.25 6e3\n"));
}

TEST(ReadPcd, AsciiWithOtherFieldsAndCounts) {
  // rgb before x, a 3-value normal between y and z.
  expect_points(
      parse(header("rgb x y normal z", "4 4 4 4 4", "U F F F F", "1 1 1 3 1", 2, 1, "ascii") +
            "7 1 2 0 0 1 3\n8 -4.5 0.25 1 0 0 6e3\n"));
}

TEST(ReadPcd, CountIsOptional) {
  expect_points(
      parse("VERSION .5\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 2\nHEIGHT 1\n"
            "POINTS 2\nDATA ascii\n1 2 3\r\n-4.5 0.25 6e3"));
}

std::string binary_points(bool doubles) {
  std::string body;
  for (const Vec3& p : kTwo) {
    append_binary<std::uint8_t>(body, 9);  // a leading one-byte field
    if (doubles) {
      for (double v : {p.x, p.y, p.z}) append_binary<double>(body, v);
    } else {
      for (double v : {p.x, p.y, p.z}) append_binary<float>(body, static_cast<float>(v));
    }
    append_binary<std::int16_t>(body, -3);
    append_binary<std::int16_t>(body, 4);  // a COUNT 2 field
  }
  return body;
}

TEST(ReadPcd, BinaryFloatAndDouble) {
  expect_points(
      parse(header("i x y z pair", "1 4 4 4 2", "U F F F I", "1 1 1 1 2", 2, 1, "binary") +
            binary_points(false)));
  expect_points(
      parse(header("i x y z pair", "1 8 8 8 2", "U F F F I", "1 1 1 1 2", 2, 1, "binary") +
            binary_points(true)));
}

TEST(ReadPcd, BinaryIntegerCoordinates) {
  std::string body;
  append_binary<std::int8_t>(body, -7);
  append_binary<std::uint16_t>(body, 65535);
  append_binary<std::int64_t>(body, -5000000000);
  const PointCloud cloud = parse(header("x y z", "1 2 8", "I U I", "1 1 1", 1, 1, "binary") + body);
  expect_points(cloud, {{-7, 65535, -5000000000.0}});
}

// LZF output made only of literal runs: valid input for any LZF decoder.
std::string lzf_literals(const std::string& raw) {
  std::string out;
  for (std::size_t at = 0; at < raw.size(); at += 32) {
    const std::size_t run = std::min<std::size_t>(32, raw.size() - at);
    out += static_cast<char>(run - 1);
    out += raw.substr(at, run);
  }
  return out;
}

std::string compressed_body(const std::string& field_major) {
  const std::string packed = lzf_literals(field_major);
  std::string body;
  append_binary<std::uint32_t>(body, static_cast<std::uint32_t>(packed.size()));
  append_binary<std::uint32_t>(body, static_cast<std::uint32_t>(field_major.size()));
  return body + packed;
}

TEST(ReadPcd, BinaryCompressedIsFieldMajor) {
  // Fields x y z intensity: all x, then all y, then all z, then all intensities.
  std::string raw;
  for (int axis = 0; axis < 3; ++axis)
    for (const Vec3& p : kTwo)
      append_binary<float>(raw, static_cast<float>(axis == 0 ? p.x : axis == 1 ? p.y : p.z));
  for (int i = 0; i < 2; ++i) append_binary<float>(raw, 100.0f);
  expect_points(
      parse(header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 2, 1, "binary_compressed") +
            compressed_body(raw)));
}

TEST(ReadPcd, OrganisedCloudDropsNaNPointsAndCountsThem) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::string body;
  for (const float v : {1.0f, 2.0f, 3.0f, nan, nan, nan, -4.5f, 0.25f, 6e3f, 5.0f, nan, 5.0f})
    append_binary<float>(body, v);
  ReadInfo info;
  const PointCloud cloud =
      parse(header("x y z", "4 4 4", "F F F", "1 1 1", 2, 2, "binary") + body, &info);
  expect_points(cloud);
  EXPECT_EQ(info.dropped_invalid_points, 2u);
  EXPECT_EQ(info.format, CloudFormat::kPcd);
  // Ascii writes them as "nan".
  info = {};
  expect_points(parse(header("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, "ascii") +
                          "1 2 3\nnan nan nan\n-4.5 0.25 6e3\n",
                      &info));
  EXPECT_EQ(info.dropped_invalid_points, 1u);
}

TEST(ReadPcd, AllNaNIsNoPoints) {
  const auto error =
      parse_error(header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii") + "nan nan nan\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
  EXPECT_EQ(error->message(), "no points (all 1 have a NaN coordinate)");
}

TEST(ReadPcd, InfinityIsBadGeometry) {
  const auto error =
      parse_error(header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii") + "inf 0 0\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
  EXPECT_EQ(error->message(), "point 0 has an infinite coordinate");
}

void expect_format_error(const std::string& data, const std::string& message) {
  const auto error = parse_error(data);
  ASSERT_TRUE(error) << message;
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->path(), "mem.pcd");
  EXPECT_EQ(error->message(), message);
}

TEST(ReadPcd, LyingAndBrokenHeaders) {
  expect_format_error("ply\nformat ascii 1.0\n", "not a PCD file (no VERSION or FIELDS header)");
  expect_format_error("VERSION 0.7\nFIELDS x y z\n", "PCD header has no DATA line");
  expect_format_error(header("x y", "4 4", "F F", "1 1", 1, 1, "ascii") + "1 2\n",
                      "PCD header has no 'z' field");
  expect_format_error(header("x y z", "4 4", "F F F", "1 1 1", 1, 1, "ascii"),
                      "SIZE has 2 entries for 3 fields");
  expect_format_error(header("x y z", "4 4 3", "F F F", "1 1 1", 1, 1, "ascii"),
                      "field 'z' has SIZE 3 (expected 1, 2, 4 or 8)");
  expect_format_error(header("x y z", "4 4 2", "F F F", "1 1 1", 1, 1, "ascii"),
                      "field 'z' is a float of 2 bytes (expected 4 or 8)");
  expect_format_error(header("x y z", "4 4 4", "F F D", "1 1 1", 1, 1, "ascii"),
                      "field 'z' has TYPE D (expected F, I or U)");
  expect_format_error(header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "zip"),
                      "unknown PCD DATA 'zip' (expected ascii, binary or binary_compressed)");
  expect_format_error(
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 2\nPOINTS 5\nDATA "
      "ascii\n",
      "WIDTH x HEIGHT (3 x 2) differs from POINTS (5)");
}

TEST(ReadPcd, TruncatedOrLyingData) {
  // A binary header claiming 10^12 points is refused before anything is allocated.
  expect_format_error(header("x y z", "4 4 4", "F F F", "1 1 1", 1000000, 1000000, "binary") +
                          std::string(24, '\0'),
                      "truncated: the header claims 1000000000000 points of 12 bytes but only "
                      "24 bytes of data follow");
  expect_format_error(
      header("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, "binary") + std::string(35, '\0'),
      "truncated: the header claims 3 points of 12 bytes but only 35 bytes of "
      "data follow");
  expect_format_error(header("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "ascii") + "1 2 3\n",
                      "truncated: the header claims 2 points, 1 lines found");
  expect_format_error(header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii") + "1 2 3\n4 5 6\n",
                      "more data lines than the header's 1 points");
  expect_format_error(header("x y z", "4 4 4", "F F F", "1 1 1", 4000000, 1, "ascii") + "1 2 3\n",
                      "truncated: the header claims 4000000 points but the data holds fewer lines");
  std::string raw(24, '\0');
  std::string body = compressed_body(raw);
  expect_format_error(header("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, "binary_compressed") + body,
                      "binary_compressed size 24 differs from 3 points of 12 bytes");
  // The claimed size cannot come out of so few compressed bytes.
  std::string lying;
  append_binary<std::uint32_t>(lying, 2);
  append_binary<std::uint32_t>(lying, 1200000000);
  lying += "ab";
  expect_format_error(
      header("x y z", "4 4 4", "F F F", "1 1 1", 100000000, 1, "binary_compressed") + lying,
      "binary_compressed data cannot expand 2 bytes to 1200000000");
  body[8] = 40;  // a literal run longer than the data
  expect_format_error(header("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "binary_compressed") + body,
                      "corrupt binary_compressed (LZF) data");
}

TEST(ReadPcd, ByExtension) {
  const test::TempDir dir;
  test::write_bytes(dir.file("a.PCD"), header("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "ascii") +
                                           "1 2 3\n-4.5 0.25 6e3\n");
  expect_points(read_point_cloud(dir.file("a.PCD")));
}

}  // namespace
}  // namespace geoskel
