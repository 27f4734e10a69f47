// Reads a text point cloud: one point per line, fields separated by any mix of spaces, tabs,
// commas and semicolons; blank lines and '#' and '//' comments skipped; an optional header row
// of column names, which also chooses the x, y, z columns when it names them.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "read/cloud_readers.hpp"
#include "read/read_file_contents.hpp"
#include "read/text_scan.hpp"

namespace geoskel {
namespace detail {
namespace {

using Columns = std::array<std::size_t, 3>;

bool is_xyz_separator(char c) { return is_blank(c) || c == ',' || c == ';'; }

bool is_comment(std::string_view line) { return line.starts_with('#') || line.starts_with("//"); }

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::vector<std::string> split_names(std::string_view line) {
  std::vector<std::string> names;
  for (std::string_view field = next_field(line, is_xyz_separator); !field.empty();
       field = next_field(line, is_xyz_separator))
    names.push_back(lower(field));
  return names;
}

// A line of column names ("x,y,z", "X Y Z intensity") as exported by spreadsheets: recognised
// by a first field that is not a number.
bool is_name_row(std::string_view line) {
  double value = 0.0;
  return parse_number(next_field(line, is_xyz_separator), value) == NumberStatus::kNotANumber;
}

// The names of a comment line ("//X,Y,Z,R,G,B" from CloudCompare, "# x y z"), kept as a header
// only when they include x, y and z.
std::optional<std::vector<std::string>> names_in_comment(std::string_view line) {
  line.remove_prefix(line.starts_with("//") ? 2 : 1);
  std::vector<std::string> names = split_names(line);
  for (const char* wanted : {"x", "y", "z"}) {
    bool found = false;
    for (const std::string& name : names) found = found || name == wanted;
    if (!found) return std::nullopt;
  }
  return names;
}

std::optional<std::size_t> find_name(const std::vector<std::string>& names,
                                     const std::string& wanted) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == wanted) return i;
  return std::nullopt;
}

// The --columns value: three names or three 0-based indices.
struct ColumnSpec {
  std::vector<std::string> names;  ///< lower-cased; empty when indices are given
  Columns indices{0, 1, 2};
  bool given = false;
};

ColumnSpec parse_column_spec(const std::string& text, const std::string& path) {
  ColumnSpec spec;
  if (text.empty()) return spec;
  spec.given = true;
  std::vector<std::string_view> fields;
  std::string_view rest = text;
  for (std::string_view field = next_field(rest, [](char c) { return c == ',' || is_blank(c); });
       !field.empty(); field = next_field(rest, [](char c) { return c == ',' || is_blank(c); }))
    fields.push_back(field);
  if (fields.size() != 3)
    throw Error(ErrorKind::kBadParams,
                "columns must be three names or indices (x,y,z or 0,1,2), got '" + text + "'",
                path);
  std::size_t numeric = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    std::int64_t index = 0;
    if (parse_integer(fields[i], index) && index >= 0) {
      spec.indices[i] = static_cast<std::size_t>(index);
      ++numeric;
    } else {
      spec.names.push_back(lower(fields[i]));
    }
  }
  if (numeric != 0 && numeric != 3)
    throw Error(ErrorKind::kBadParams,
                "columns must be all names or all 0-based indices, got '" + text + "'", path);
  return spec;
}

Columns choose_columns(const ColumnSpec& spec,
                       const std::optional<std::vector<std::string>>& header,
                       const std::string& path) {
  if (spec.given && spec.names.empty()) return spec.indices;
  if (spec.given) {
    if (!header)
      throw Error(ErrorKind::kFormat, "columns are given by name but the file has no header row",
                  path);
    Columns columns{};
    for (std::size_t i = 0; i < 3; ++i) {
      const auto found = find_name(*header, spec.names[i]);
      if (!found)
        throw Error(ErrorKind::kFormat, "no column '" + spec.names[i] + "' in the header row",
                    path);
      columns[i] = *found;
    }
    return columns;
  }
  if (header) {
    const auto x = find_name(*header, "x"), y = find_name(*header, "y"),
               z = find_name(*header, "z");
    if (x && y && z) return {*x, *y, *z};
  }
  return {0, 1, 2};
}

class TextCloudParser {
 public:
  TextCloudParser(std::string_view data, const std::string& path, const std::string& columns)
      : data_(data), path_(path), spec_(parse_column_spec(columns, path)) {}

  PointCloud parse() {
    PointCloud cloud;
    // About 18 bytes a point is the shortest common layout ("1.23 4.56 7.89\n"); reserving from
    // it avoids most regrowth without ever reserving more than the file could hold.
    cloud.points.reserve(data_.size() / 18);
    LineScanner lines(data_);
    std::string_view line;
    std::optional<std::vector<std::string>> header;
    bool first_data_line = true;
    Columns columns{};
    std::size_t needed = 0;
    while (lines.next(line)) {
      line = trim(line);
      if (line.empty()) continue;
      if (is_comment(line)) {
        if (first_data_line)
          if (auto names = names_in_comment(line)) header = std::move(names);
        continue;
      }
      if (first_data_line) {
        first_data_line = false;
        const bool names_row = is_name_row(line);
        if (names_row) header = split_names(line);
        columns = choose_columns(spec_, header, path_);
        needed = std::max({columns[0], columns[1], columns[2]}) + 1;
        if (names_row) continue;
      }
      cloud.points.push_back(parse_point(line, columns, needed, lines.line_number()));
    }
    return cloud;
  }

 private:
  Vec3 parse_point(std::string_view line, const Columns& columns, std::size_t needed,
                   std::int64_t line_number) const {
    double xyz[3] = {0, 0, 0};
    for (std::size_t column = 0; column < needed; ++column) {
      const std::string_view field = next_field(line, is_xyz_separator);
      if (field.empty())
        throw Error(ErrorKind::kFormat,
                    needed == 3 ? std::string("expected at least 3 numbers (x y z)")
                                : "expected at least " + std::to_string(needed) + " columns",
                    path_, line_number);
      for (std::size_t axis = 0; axis < 3; ++axis)
        if (columns[axis] == column) xyz[axis] = parse_coordinate(field, line_number);
    }
    return {xyz[0], xyz[1], xyz[2]};
  }

  double parse_coordinate(std::string_view field, std::int64_t line_number) const {
    double value = 0.0;
    const NumberStatus status = parse_number(field, value);
    if (status == NumberStatus::kNotANumber)
      throw Error(ErrorKind::kFormat, "not a number: '" + std::string(quote_excerpt(field)) + "'",
                  path_, line_number);
    if (status == NumberStatus::kOutOfRange)
      throw Error(ErrorKind::kBadGeometry,
                  "coordinate out of range: '" + std::string(quote_excerpt(field)) + "'", path_,
                  line_number);
    if (!std::isfinite(value))
      throw Error(ErrorKind::kBadGeometry, "non-finite coordinate", path_, line_number);
    return value;
  }

  std::string_view data_;
  const std::string& path_;
  ColumnSpec spec_;
};

}  // namespace

PointCloud parse_xyz_cloud(std::string_view data, const std::string& path,
                           const std::string& columns) {
  return TextCloudParser(data, path, columns).parse();
}

}  // namespace detail

PointCloud read_xyz(std::istream& in, const std::string& path) {
  const std::string data = detail::read_stream_contents(in, path);
  return detail::parse_xyz_cloud(data, path);
}

}  // namespace geoskel
