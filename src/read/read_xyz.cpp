// Reads a text point cloud: x y z per line, separated by any mix of spaces, tabs, commas and
// semicolons; extra columns ignored; blank lines, '#' and '//' comments and one leading header
// line of column names skipped.
#include <cmath>
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "read/cloud_readers.hpp"
#include "read/read_file_contents.hpp"
#include "read/text_scan.hpp"

namespace geoskel {
namespace detail {
namespace {

bool is_xyz_separator(char c) { return is_blank(c) || c == ',' || c == ';'; }

bool is_comment(std::string_view line) { return line.starts_with('#') || line.starts_with("//"); }

// A line of column names ("x,y,z", "X Y Z intensity") as exported by spreadsheets and
// CloudCompare: recognised by a first field that is not a number.
bool is_header(std::string_view line) {
  double value = 0.0;
  return parse_number(next_field(line, is_xyz_separator), value) == NumberStatus::kNotANumber;
}

}  // namespace

PointCloud parse_xyz_cloud(std::string_view data, const std::string& path) {
  PointCloud cloud;
  // About 18 bytes a point is the shortest common layout ("1.23 4.56 7.89\n"); reserving from
  // it avoids most regrowth without ever reserving more than the file could hold.
  cloud.points.reserve(data.size() / 18);
  LineScanner lines(data);
  std::string_view line;
  bool first_data_line = true;
  while (lines.next(line)) {
    line = trim(line);
    if (line.empty() || is_comment(line)) continue;
    if (first_data_line) {
      first_data_line = false;
      if (is_header(line)) continue;
    }
    double xyz[3];
    for (double& value : xyz) {
      const std::string_view field = next_field(line, is_xyz_separator);
      if (field.empty())
        throw Error(ErrorKind::kFormat, "expected at least 3 numbers (x y z)", path,
                    lines.line_number());
      const NumberStatus status = parse_number(field, value);
      if (status == NumberStatus::kNotANumber)
        throw Error(ErrorKind::kFormat, "not a number: '" + std::string(quote_excerpt(field)) + "'",
                    path, lines.line_number());
      if (status == NumberStatus::kOutOfRange)
        throw Error(ErrorKind::kBadGeometry,
                    "coordinate out of range: '" + std::string(quote_excerpt(field)) + "'", path,
                    lines.line_number());
      if (!std::isfinite(value))
        throw Error(ErrorKind::kBadGeometry, "non-finite coordinate", path, lines.line_number());
    }
    cloud.points.push_back({xyz[0], xyz[1], xyz[2]});
  }
  return cloud;
}

}  // namespace detail

PointCloud read_xyz(std::istream& in, const std::string& path) {
  const std::string data = detail::read_stream_contents(in, path);
  return detail::parse_xyz_cloud(data, path);
}

}  // namespace geoskel
