// Reads an ASPRS LAS file (versions 1.0 to 1.4, point data record formats 0 to 10): every
// point's X, Y, Z, stored as 32-bit integers, scaled and offset into coordinates by the
// header's factors. The record length is taken from the header (records may carry extra
// bytes); every format starts with X, Y, Z. LAZ (compressed) files are refused with a message
// to decompress them first: Debian has no LASzip library to read them with.
#include <cmath>
#include <cstdint>
#include <string>

#include "geoskel/error.hpp"
#include "read/binary_scalar.hpp"
#include "read/cloud_readers.hpp"

namespace geoskel::detail {
namespace {

// Offsets in the public header block (LAS 1.4 specification, table 3).
constexpr std::size_t kVersionMajor = 24;
constexpr std::size_t kVersionMinor = 25;
constexpr std::size_t kHeaderSize = 94;
constexpr std::size_t kPointDataOffset = 96;
constexpr std::size_t kPointFormat = 104;
constexpr std::size_t kRecordLength = 105;
constexpr std::size_t kLegacyPointCount = 107;
constexpr std::size_t kScale = 131;
constexpr std::size_t kOffset = 155;
constexpr std::size_t kPointCount64 = 247;
constexpr std::size_t kMinimumHeaderSize = 227;  ///< LAS 1.0 to 1.2
constexpr std::size_t kHeaderSize14 = 375;

// The smallest record of each point data format, 0 to 10.
constexpr std::size_t kMinimumRecordLength[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

struct LasHeader {
  unsigned minor = 0;
  unsigned format = 0;
  std::uint64_t point_data_offset = 0;
  std::uint64_t record_length = 0;
  std::uint64_t points = 0;
  double scale[3] = {1, 1, 1};
  double offset[3] = {0, 0, 0};
};

[[noreturn]] void fail(const std::string& message, const std::string& path) {
  throw Error(ErrorKind::kFormat, message, path);
}

std::string laz_advice() {
  return "decompress it first, e.g. 'laszip -i IN.laz -o OUT.las' or 'pdal translate IN.laz "
         "OUT.las'";
}

LasHeader parse_las_header(std::string_view data, const std::string& path) {
  if (data.size() < 4 || data.substr(0, 4) != "LASF") {
    fail("not a LAS file (no 'LASF' signature)", path);
  }
  if (data.size() < kMinimumHeaderSize)
    fail("truncated: " + std::to_string(data.size()) + " bytes, shorter than a LAS header", path);
  const char* bytes = data.data();
  LasHeader header;
  const unsigned major = static_cast<unsigned char>(bytes[kVersionMajor]);
  header.minor = static_cast<unsigned char>(bytes[kVersionMinor]);
  if (major != 1 || header.minor > 4)
    fail("unsupported LAS version " + std::to_string(major) + "." + std::to_string(header.minor) +
             " (expected 1.0 to 1.4)",
         path);
  const std::uint64_t header_size = load_little_endian<std::uint16_t>(bytes + kHeaderSize);
  header.point_data_offset = load_little_endian<std::uint32_t>(bytes + kPointDataOffset);
  const unsigned format_byte = static_cast<unsigned char>(bytes[kPointFormat]);
  header.record_length = load_little_endian<std::uint16_t>(bytes + kRecordLength);
  // LASzip marks compressed data by setting the top bits of the point format.
  if ((format_byte & 0xc0) != 0)
    fail("LAZ-compressed point data (point format byte " + std::to_string(format_byte) +
             "); geoskel reads uncompressed LAS: " + laz_advice(),
         path);
  header.format = format_byte;
  if (header.format > 10)
    fail("unknown LAS point data format " + std::to_string(header.format) + " (expected 0 to 10)",
         path);
  if (header_size < kMinimumHeaderSize || header_size > data.size())
    fail("bad LAS header size " + std::to_string(header_size), path);
  if (header.point_data_offset < header_size || header.point_data_offset > data.size())
    fail("point data offset " + std::to_string(header.point_data_offset) +
             " lies outside the file (header " + std::to_string(header_size) + " bytes, file " +
             std::to_string(data.size()) + ")",
         path);
  if (header.record_length < kMinimumRecordLength[header.format])
    fail("point record length " + std::to_string(header.record_length) +
             " is shorter than format " + std::to_string(header.format) + "'s " +
             std::to_string(kMinimumRecordLength[header.format]) + " bytes",
         path);
  header.points = load_little_endian<std::uint32_t>(bytes + kLegacyPointCount);
  // LAS 1.4 keeps a 64-bit count; the legacy 32-bit one is 0 for formats 6 to 10 and for more
  // than 2^32 - 1 points.
  if (header.minor >= 4 && header_size >= kHeaderSize14) {
    const std::uint64_t count64 = load_little_endian<std::uint64_t>(bytes + kPointCount64);
    if (count64 != 0) header.points = count64;
  }
  for (std::size_t axis = 0; axis < 3; ++axis) {
    header.scale[axis] = load_little_endian<double>(bytes + kScale + 8 * axis);
    header.offset[axis] = load_little_endian<double>(bytes + kOffset + 8 * axis);
    if (!std::isfinite(header.scale[axis]) || header.scale[axis] == 0.0 ||
        !std::isfinite(header.offset[axis]))
      throw Error(ErrorKind::kBadGeometry, "LAS scale or offset is zero or not finite", path);
  }
  const std::uint64_t available = data.size() - header.point_data_offset;
  if (header.points > available / header.record_length)
    fail("truncated: the header claims " + std::to_string(header.points) + " points of " +
             std::to_string(header.record_length) + " bytes but only " + std::to_string(available) +
             " bytes of point data follow",
         path);
  return header;
}

}  // namespace

PointCloud parse_las_cloud(std::string_view data, const std::string& path) {
  const LasHeader header = parse_las_header(data, path);
  PointCloud cloud;
  cloud.points.resize(static_cast<std::size_t>(header.points));
  const char* record = data.data() + header.point_data_offset;
  for (Vec3& point : cloud.points) {
    point = {static_cast<double>(load_little_endian<std::int32_t>(record)) * header.scale[0] +
                 header.offset[0],
             static_cast<double>(load_little_endian<std::int32_t>(record + 4)) * header.scale[1] +
                 header.offset[1],
             static_cast<double>(load_little_endian<std::int32_t>(record + 8)) * header.scale[2] +
                 header.offset[2]};
    record += header.record_length;
  }
  for (const Vec3& point : cloud.points)
    if (!is_finite(point))
      throw Error(ErrorKind::kBadGeometry, "a point's scaled coordinate overflows", path);
  return cloud;
}

}  // namespace geoskel::detail
