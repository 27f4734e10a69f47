// Reads a PCL point cloud (.pcd, header versions 0.5 to 0.7): the x, y, z fields of DATA ascii,
// binary (point after point) or binary_compressed (LZF, field after field) data, in any of the
// types PCL writes (F 4/8, I and U 1/2/4/8). Other fields are skipped, COUNT > 1 included.
//
// An organised cloud (HEIGHT > 1, from a depth camera or a scanner grid) marks the cells without
// a return with NaN coordinates; they carry no point and are dropped and counted, where NaN in
// the other formats is bad input. Infinite coordinates are still bad input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "geoskel/error.hpp"
#include "read/binary_scalar.hpp"
#include "read/cloud_readers.hpp"
#include "read/decompress_lzf.hpp"
#include "read/text_scan.hpp"

namespace geoskel::detail {
namespace {

enum class PcdData { kAscii, kBinary, kBinaryCompressed };

struct PcdField {
  std::string name;
  ScalarKind kind = ScalarKind::kFloat;
  std::size_t size = 4;
  std::uint64_t count = 1;
  std::uint64_t offset = 0;  ///< bytes before it within a binary point
  std::uint64_t token = 0;   ///< values before it on an ascii line
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t points = 0;
  std::uint64_t point_size = 0;   ///< bytes of one binary point
  std::uint64_t token_count = 0;  ///< values on one ascii line
  PcdData data = PcdData::kAscii;
  std::size_t data_offset = 0;
  std::int64_t line_count = 0;
  std::size_t xyz[3] = {0, 0, 0};  ///< field index of x, y, z
};

// The most values one field may claim; far above any real descriptor (PCL's largest, the
// 352-value SHOT, included), low enough that sizes cannot overflow.
constexpr std::uint64_t kMaxFieldCount = std::uint64_t{1} << 24;

class PcdHeaderParser {
 public:
  PcdHeaderParser(std::string_view data, const std::string& path) : data_(data), path_(path) {}

  PcdHeader parse() {
    std::string_view line;
    bool has_width = false, has_height = false, has_points = false, has_size = false,
         has_type = false, has_count = false;
    std::uint64_t width = 0, height = 1;
    while (next_line(line)) {
      std::string_view rest = trim(line);
      if (rest.empty() || rest.starts_with('#')) continue;
      const std::string_view keyword = next_word(rest);
      if (keyword == "VERSION") {
        continue;
      } else if (keyword == "FIELDS" || keyword == "COLUMNS") {
        for (std::string_view name = next_word(rest); !name.empty(); name = next_word(rest))
          header_.fields.push_back({std::string(name)});
        if (header_.fields.empty()) fail("FIELDS line names no field");
      } else if (keyword == "SIZE") {
        parse_sizes(rest);
        has_size = true;
      } else if (keyword == "TYPE") {
        parse_types(rest);
        has_type = true;
      } else if (keyword == "COUNT") {
        parse_counts(rest);
        has_count = true;
      } else if (keyword == "WIDTH") {
        width = parse_count_value(rest, "WIDTH");
        has_width = true;
      } else if (keyword == "HEIGHT") {
        height = parse_count_value(rest, "HEIGHT");
        has_height = true;
      } else if (keyword == "POINTS") {
        header_.points = parse_count_value(rest, "POINTS");
        has_points = true;
      } else if (keyword == "VIEWPOINT") {
        continue;  // the sensor pose; points are read in the file's own frame
      } else if (keyword == "DATA") {
        parse_data(rest);
        header_.data_offset = pos_;
        header_.line_count = line_number_;
        finish(has_size, has_type, has_count, has_width, has_height, has_points, width, height);
        return std::move(header_);
      } else if (line_number_ == 1 && keyword != "VERSION") {
        throw Error(ErrorKind::kFormat, "not a PCD file (no VERSION or FIELDS header)", path_, 1);
      } else {
        fail("unknown PCD header line: '" + std::string(quote_excerpt(trim(line))) + "'");
      }
    }
    throw Error(ErrorKind::kFormat, "PCD header has no DATA line", path_, line_number_);
  }

 private:
  bool next_line(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = data_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? data_.size() : end;
    line = data_.substr(pos_, stop - pos_);
    pos_ = end == std::string_view::npos ? data_.size() : end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_number_;
    return true;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw Error(ErrorKind::kFormat, message, path_, line_number_);
  }

  std::vector<std::string_view> words_for_fields(std::string_view rest, const char* keyword) const {
    if (header_.fields.empty()) fail(std::string(keyword) + " line before FIELDS");
    std::vector<std::string_view> words;
    for (std::string_view word = next_word(rest); !word.empty(); word = next_word(rest))
      words.push_back(word);
    if (words.size() != header_.fields.size())
      fail(std::string(keyword) + " has " + std::to_string(words.size()) + " entries for " +
           std::to_string(header_.fields.size()) + " fields");
    return words;
  }

  std::uint64_t parse_count_value(std::string_view rest, const char* keyword) const {
    const std::string_view word = next_word(rest);
    std::uint64_t value = 0;
    const char* end = word.data() + word.size();
    const auto [ptr, ec] = std::from_chars(word.data(), end, value);
    if (word.empty() || ec != std::errc() || ptr != end || !trim(rest).empty())
      fail(std::string("bad ") + keyword + " line: expected one non-negative integer");
    return value;
  }

  void parse_sizes(std::string_view rest) {
    const auto words = words_for_fields(rest, "SIZE");
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (words[i] != "1" && words[i] != "2" && words[i] != "4" && words[i] != "8")
        fail("field '" + header_.fields[i].name + "' has SIZE " +
             std::string(quote_excerpt(words[i])) + " (expected 1, 2, 4 or 8)");
      header_.fields[i].size = static_cast<std::size_t>(words[i][0] - '0');
    }
  }

  void parse_types(std::string_view rest) {
    const auto words = words_for_fields(rest, "TYPE");
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (words[i] == "F") {
        header_.fields[i].kind = ScalarKind::kFloat;
      } else if (words[i] == "I") {
        header_.fields[i].kind = ScalarKind::kSigned;
      } else if (words[i] == "U") {
        header_.fields[i].kind = ScalarKind::kUnsigned;
      } else {
        fail("field '" + header_.fields[i].name + "' has TYPE " +
             std::string(quote_excerpt(words[i])) + " (expected F, I or U)");
      }
    }
  }

  void parse_counts(std::string_view rest) {
    const auto words = words_for_fields(rest, "COUNT");
    for (std::size_t i = 0; i < words.size(); ++i) {
      std::uint64_t count = 0;
      const char* end = words[i].data() + words[i].size();
      const auto [ptr, ec] = std::from_chars(words[i].data(), end, count);
      if (ec != std::errc() || ptr != end || count == 0 || count > kMaxFieldCount)
        fail("field '" + header_.fields[i].name + "' has COUNT " +
             std::string(quote_excerpt(words[i])) + " (expected 1 to " +
             std::to_string(kMaxFieldCount) + ")");
      header_.fields[i].count = count;
    }
  }

  void parse_data(std::string_view rest) {
    const std::string_view kind = next_word(rest);
    if (kind == "ascii") {
      header_.data = PcdData::kAscii;
    } else if (kind == "binary") {
      header_.data = PcdData::kBinary;
    } else if (kind == "binary_compressed") {
      header_.data = PcdData::kBinaryCompressed;
    } else {
      fail("unknown PCD DATA '" + std::string(quote_excerpt(kind)) +
           "' (expected ascii, binary or binary_compressed)");
    }
  }

  void finish(bool has_size, bool has_type, bool has_count, bool has_width, bool has_height,
              bool has_points, std::uint64_t width, std::uint64_t height) {
    if (header_.fields.empty()) fail("PCD header has no FIELDS line");
    if (!has_size) fail("PCD header has no SIZE line");
    if (!has_type) fail("PCD header has no TYPE line");
    if (!has_width) fail("PCD header has no WIDTH line");
    (void)has_count;   // COUNT is optional: one value per field
    (void)has_height;  // HEIGHT is optional in version 0.5: one row
    if (height != 0 && width > std::numeric_limits<std::uint64_t>::max() / height)
      fail("WIDTH x HEIGHT overflows");
    if (!has_points) header_.points = width * height;
    if (width * height != header_.points)
      fail("WIDTH x HEIGHT (" + std::to_string(width) + " x " + std::to_string(height) +
           ") differs from POINTS (" + std::to_string(header_.points) + ")");
    for (PcdField& field : header_.fields) {
      if (field.kind == ScalarKind::kFloat && field.size != 4 && field.size != 8)
        fail("field '" + field.name + "' is a float of " + std::to_string(field.size) +
             " bytes (expected 4 or 8)");
      field.offset = header_.point_size;
      field.token = header_.token_count;
      header_.point_size += field.size * field.count;
      header_.token_count += field.count;
    }
    const char* names[3] = {"x", "y", "z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      bool found = false;
      for (std::size_t f = 0; f < header_.fields.size() && !found; ++f) {
        if (header_.fields[f].name != names[axis]) continue;
        header_.xyz[axis] = f;
        found = true;
      }
      if (!found) fail(std::string("PCD header has no '") + names[axis] + "' field");
    }
  }

  std::string_view data_;
  const std::string& path_;
  std::size_t pos_ = 0;
  std::int64_t line_number_ = 0;
  PcdHeader header_;
};

// Adds one point unless a coordinate is NaN (no return); refuses infinities.
class PointCollector {
 public:
  PointCollector(PointCloud& cloud, std::size_t& dropped, const std::string& path)
      : cloud_(cloud), dropped_(dropped), path_(path) {}

  void add(double x, double y, double z, std::uint64_t index) {
    if (std::isnan(x) || std::isnan(y) || std::isnan(z)) {
      ++dropped_;
      return;
    }
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Error(ErrorKind::kBadGeometry,
                  "point " + std::to_string(index) + " has an infinite coordinate", path_);
    cloud_.points.push_back({x, y, z});
  }

 private:
  PointCloud& cloud_;
  std::size_t& dropped_;
  const std::string& path_;
};

[[noreturn]] void fail_truncated(const PcdHeader& header, std::uint64_t present,
                                 const std::string& path) {
  throw Error(ErrorKind::kFormat,
              "truncated: the header claims " + std::to_string(header.points) + " points of " +
                  std::to_string(header.point_size) + " bytes but only " + std::to_string(present) +
                  " bytes of data follow",
              path);
}

void decode_binary(std::string_view body, const PcdHeader& header, PointCollector& collect,
                   const std::string& path) {
  if (header.points > body.size() / header.point_size) fail_truncated(header, body.size(), path);
  const PcdField& fx = header.fields[header.xyz[0]];
  const PcdField& fy = header.fields[header.xyz[1]];
  const PcdField& fz = header.fields[header.xyz[2]];
  const char* point = body.data();
  for (std::uint64_t i = 0; i < header.points; ++i, point += header.point_size)
    collect.add(load_scalar(fx.kind, fx.size, point + fx.offset),
                load_scalar(fy.kind, fy.size, point + fy.offset),
                load_scalar(fz.kind, fz.size, point + fz.offset), i);
}

void decode_compressed(std::string_view body, const PcdHeader& header, PointCollector& collect,
                       const std::string& path) {
  if (body.size() < 8)
    throw Error(ErrorKind::kFormat, "truncated: binary_compressed data has no size words", path);
  const std::uint64_t compressed = load_little_endian<std::uint32_t>(body.data());
  const std::uint64_t uncompressed = load_little_endian<std::uint32_t>(body.data() + 4);
  body.remove_prefix(8);
  if (compressed > body.size())
    throw Error(ErrorKind::kFormat,
                "truncated: " + std::to_string(compressed) + " compressed bytes claimed, " +
                    std::to_string(body.size()) + " present",
                path);
  if (header.points > std::numeric_limits<std::uint32_t>::max() / header.point_size ||
      header.points * header.point_size != uncompressed)
    throw Error(ErrorKind::kFormat,
                "binary_compressed size " + std::to_string(uncompressed) + " differs from " +
                    std::to_string(header.points) + " points of " +
                    std::to_string(header.point_size) + " bytes",
                path);
  // LZF expands at most 264 bytes out of 3 in: a larger claim is a lie, refused before the
  // buffer it asks for is allocated.
  if (uncompressed > 88 * compressed + 32)
    throw Error(ErrorKind::kFormat,
                "binary_compressed data cannot expand " + std::to_string(compressed) +
                    " bytes to " + std::to_string(uncompressed),
                path);
  std::string fields(static_cast<std::size_t>(uncompressed), '\0');
  if (!decompress_lzf(body.substr(0, compressed), fields.data(), fields.size()))
    throw Error(ErrorKind::kFormat, "corrupt binary_compressed (LZF) data", path);
  // Decompressed, the data is field-major: every point's first field, then the second...
  const char* column[3];
  std::uint64_t stride[3];
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const PcdField& field = header.fields[header.xyz[axis]];
    column[axis] = fields.data() + header.points * field.offset;
    stride[axis] = field.size * field.count;
  }
  const PcdField& fx = header.fields[header.xyz[0]];
  const PcdField& fy = header.fields[header.xyz[1]];
  const PcdField& fz = header.fields[header.xyz[2]];
  for (std::uint64_t i = 0; i < header.points; ++i)
    collect.add(load_scalar(fx.kind, fx.size, column[0] + i * stride[0]),
                load_scalar(fy.kind, fy.size, column[1] + i * stride[1]),
                load_scalar(fz.kind, fz.size, column[2] + i * stride[2]), i);
}

void decode_ascii(std::string_view body, const PcdHeader& header, PointCollector& collect,
                  const std::string& path) {
  // A line holds token_count values, each at least one character and a separator.
  if (header.points > 0 && header.points - 1 > body.size() / (2 * header.token_count))
    throw Error(ErrorKind::kFormat,
                "truncated: the header claims " + std::to_string(header.points) +
                    " points but the data holds fewer lines",
                path);
  std::uint64_t wanted[3];
  for (std::size_t axis = 0; axis < 3; ++axis) wanted[axis] = header.fields[header.xyz[axis]].token;
  const std::uint64_t needed = std::max({wanted[0], wanted[1], wanted[2]}) + 1;
  LineScanner lines(body, header.line_count + 1);
  std::string_view line;
  std::uint64_t index = 0;
  while (lines.next(line)) {
    line = trim(line);
    if (line.empty()) continue;
    if (index == header.points)
      throw Error(ErrorKind::kFormat,
                  "more data lines than the header's " + std::to_string(header.points) + " points",
                  path, lines.line_number());
    double xyz[3] = {0, 0, 0};
    for (std::uint64_t token = 0; token < needed; ++token) {
      const std::string_view field = next_word(line);
      if (field.empty())
        throw Error(ErrorKind::kFormat,
                    "expected " + std::to_string(header.token_count) + " values", path,
                    lines.line_number());
      for (std::size_t axis = 0; axis < 3; ++axis) {
        if (wanted[axis] != token) continue;
        if (parse_number(field, xyz[axis]) != NumberStatus::kOk)
          throw Error(ErrorKind::kFormat,
                      "not a number: '" + std::string(quote_excerpt(field)) + "'", path,
                      lines.line_number());
      }
    }
    collect.add(xyz[0], xyz[1], xyz[2], index++);
  }
  if (index != header.points)
    throw Error(ErrorKind::kFormat,
                "truncated: the header claims " + std::to_string(header.points) + " points, " +
                    std::to_string(index) + " lines found",
                path);
}

}  // namespace

PointCloud parse_pcd_cloud(std::string_view data, const std::string& path, std::size_t& dropped) {
  const PcdHeader header = PcdHeaderParser(data, path).parse();
  const std::string_view body = data.substr(header.data_offset);
  PointCloud cloud;
  dropped = 0;
  PointCollector collect(cloud, dropped, path);
  switch (header.data) {
    case PcdData::kBinary:
      if (header.points <= body.size() / header.point_size)
        cloud.points.reserve(static_cast<std::size_t>(header.points));
      decode_binary(body, header, collect, path);
      break;
    case PcdData::kBinaryCompressed:
      decode_compressed(body, header, collect, path);
      break;
    case PcdData::kAscii:
      decode_ascii(body, header, collect, path);
      break;
  }
  return cloud;
}

}  // namespace geoskel::detail
