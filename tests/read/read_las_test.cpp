// Tests for the LAS reader: versions 1.2 to 1.4, point formats 0 to 10, scale and offset,
// records longer than their format, the 64-bit point count of 1.4, LAZ refused with advice,
// and headers that lie about offsets, lengths and counts.
#include <gtest/gtest.h>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::append_binary;
using test::catch_error;

struct LasSpec {
  unsigned minor = 2;
  unsigned format = 0;
  std::size_t record_length = 20;
  std::uint32_t legacy_count = 0;
  std::uint64_t count64 = 0;
  std::size_t vlr_bytes = 0;  ///< bytes between the header and the points
  std::vector<std::array<std::int32_t, 3>> points;
  double scale[3] = {0.01, 0.01, 0.001};
  double offset[3] = {1000, -2000, 0.5};
};

std::string make_las(const LasSpec& spec) {
  const std::size_t header_size = spec.minor >= 4 ? 375 : spec.minor == 3 ? 235 : 227;
  std::string out = "LASF";
  out.resize(24, '\0');
  out += static_cast<char>(1);
  out += static_cast<char>(spec.minor);
  out.resize(94, '\0');
  append_binary<std::uint16_t>(out, static_cast<std::uint16_t>(header_size));
  append_binary<std::uint32_t>(out, static_cast<std::uint32_t>(header_size + spec.vlr_bytes));
  append_binary<std::uint32_t>(out, 0);  // VLR count: the reader does not need it
  out += static_cast<char>(spec.format);
  append_binary<std::uint16_t>(out, static_cast<std::uint16_t>(spec.record_length));
  append_binary<std::uint32_t>(out, spec.legacy_count);
  out.resize(131, '\0');
  for (double s : spec.scale) append_binary<double>(out, s);
  for (double o : spec.offset) append_binary<double>(out, o);
  out.resize(header_size, '\0');
  if (spec.minor >= 4) {
    std::string count;
    append_binary<std::uint64_t>(count, spec.count64);
    out.replace(247, 8, count);
  }
  out.append(spec.vlr_bytes, 'v');
  for (const auto& p : spec.points) {
    std::string record;
    for (std::int32_t v : p) append_binary<std::int32_t>(record, v);
    record.resize(spec.record_length, 'r');
    out += record;
  }
  return out;
}

PointCloud parse(const std::string& data) {
  ReadOptions options;
  options.format = CloudFormat::kLas;
  return parse_point_cloud(data, options, "mem.las");
}

std::optional<Error> parse_error(const std::string& data) {
  return catch_error([&] { parse(data); });
}

LasSpec two_points(unsigned minor, unsigned format, std::size_t record_length) {
  LasSpec spec;
  spec.minor = minor;
  spec.format = format;
  spec.record_length = record_length;
  spec.points = {{{100, 200, 300}}, {{-5, 0, 2147483647}}};
  if (minor >= 4 && format >= 6)
    spec.count64 = 2;
  else
    spec.legacy_count = 2;
  return spec;
}

void expect_two(const PointCloud& cloud) {
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_DOUBLE_EQ(cloud.points[0].x, 100 * 0.01 + 1000);
  EXPECT_DOUBLE_EQ(cloud.points[0].y, 200 * 0.01 - 2000);
  EXPECT_DOUBLE_EQ(cloud.points[0].z, 300 * 0.001 + 0.5);
  EXPECT_DOUBLE_EQ(cloud.points[1].x, -5 * 0.01 + 1000);
  EXPECT_DOUBLE_EQ(cloud.points[1].z, 2147483647 * 0.001 + 0.5);
}

TEST(ReadLas, EveryPointFormatAndVersion) {
  const std::size_t lengths[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  for (unsigned format = 0; format <= 10; ++format) {
    for (unsigned minor = 2; minor <= 4; ++minor) {
      if (format >= 6 && minor < 4) continue;
      if (format >= 4 && minor < 3) continue;
      SCOPED_TRACE("1." + std::to_string(minor) + " format " + std::to_string(format));
      expect_two(parse(make_las(two_points(minor, format, lengths[format]))));
    }
  }
}

TEST(ReadLas, ExtraBytesAndVariableLengthRecords) {
  LasSpec spec = two_points(2, 1, 28 + 7);  // seven extra bytes a record
  spec.vlr_bytes = 54 + 100;
  expect_two(parse(make_las(spec)));
}

TEST(ReadLas, Las14LegacyCountUsedWhenTheLongOneIsZero) {
  LasSpec spec = two_points(4, 1, 28);
  spec.count64 = 0;
  expect_two(parse(make_las(spec)));
}

void expect_format_error(const std::string& data, const std::string& message) {
  const auto error = parse_error(data);
  ASSERT_TRUE(error) << message;
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->path(), "mem.las");
  EXPECT_EQ(error->message(), message);
}

TEST(ReadLas, LazIsRefusedWithAdvice) {
  LasSpec spec = two_points(2, 3, 34);
  spec.format = 3 | 0x80;
  expect_format_error(make_las(spec),
                      "LAZ-compressed point data (point format byte 131); geoskel reads "
                      "uncompressed LAS: decompress it first, e.g. 'laszip -i IN.laz -o "
                      "OUT.las' or 'pdal translate IN.laz OUT.las'");
}

TEST(ReadLas, BadHeaders) {
  expect_format_error("PLY not a las file", "not a LAS file (no 'LASF' signature)");
  expect_format_error("LASF" + std::string(100, '\0'),
                      "truncated: 104 bytes, shorter than a LAS header");
  LasSpec spec = two_points(2, 0, 20);
  spec.minor = 5;
  expect_format_error(make_las(spec), "unsupported LAS version 1.5 (expected 1.0 to 1.4)");
  spec = two_points(2, 11, 20);
  expect_format_error(make_las(spec), "unknown LAS point data format 11 (expected 0 to 10)");
  spec = two_points(4, 6, 29);
  expect_format_error(make_las(spec), "point record length 29 is shorter than format 6's 30 bytes");
  std::string data = make_las(two_points(2, 0, 20));
  data[96] = static_cast<char>(0xff);  // the point data offset beyond the file
  data[97] = static_cast<char>(0xff);
  expect_format_error(data,
                      "point data offset 65535 lies outside the file (header 227 bytes, file 267)");
}

TEST(ReadLas, LyingCountIsRefusedBeforeAllocating) {
  LasSpec spec = two_points(4, 6, 30);
  spec.count64 = std::uint64_t{1} << 40;
  expect_format_error(make_las(spec),
                      "truncated: the header claims 1099511627776 points of 30 bytes but only "
                      "60 bytes of point data follow");
  spec = two_points(2, 0, 20);
  spec.legacy_count = 3;
  expect_format_error(make_las(spec),
                      "truncated: the header claims 3 points of 20 bytes but only 40 bytes of "
                      "point data follow");
}

TEST(ReadLas, ZeroScaleIsBadGeometry) {
  LasSpec spec = two_points(2, 0, 20);
  spec.scale[1] = 0.0;
  const auto error = parse_error(make_las(spec));
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
}

TEST(ReadLas, ByExtensionLasAndLaz) {
  const test::TempDir dir;
  test::write_bytes(dir.file("a.LAS"), make_las(two_points(3, 1, 28)));
  expect_two(read_point_cloud(dir.file("a.LAS")));
  LasSpec spec = two_points(2, 1, 28);
  spec.format = 1 | 0x80;
  test::write_bytes(dir.file("b.laz"), make_las(spec));
  const auto error = catch_error([&] { read_point_cloud(dir.file("b.laz")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->path(), dir.file("b.laz"));
  EXPECT_NE(error->message().find("decompress it first"), std::string::npos);
}

}  // namespace
}  // namespace geoskel
