// Reads the vertices of an OFF mesh as a point cloud: the "OFF" keyword (with the ST, C, N and
// 4 prefixes of the variants: COFF, NOFF, CNOFF, STOFF, 4OFF...), the counts line "vertices
// faces edges", then one vertex per line (x y z, or x y z w for 4OFF, extra columns such as
// colours and normals ignored). Faces are not read, but the file must hold as many further
// lines as the header says, so that a file whose counts lie is refused. Binary OFF and nOFF
// (any dimension) are refused.
#include <charconv>
#include <cmath>
#include <string>

#include "geoskel/error.hpp"
#include "read/cloud_readers.hpp"
#include "read/mesh_text.hpp"

namespace geoskel::detail {
namespace {

struct OffKeyword {
  bool valid = false;
  bool homogeneous = false;  ///< 4OFF: x y z w
  bool dimension = false;    ///< nOFF
};

OffKeyword parse_off_keyword(std::string_view word) {
  OffKeyword keyword;
  if (!word.ends_with("OFF")) return keyword;
  std::string_view prefix = word.substr(0, word.size() - 3);
  if (prefix.starts_with("ST")) prefix.remove_prefix(2);
  if (prefix.starts_with('C')) prefix.remove_prefix(1);
  if (prefix.starts_with('N')) prefix.remove_prefix(1);
  if (prefix.starts_with('4')) {
    keyword.homogeneous = true;
    prefix.remove_prefix(1);
  }
  if (prefix.starts_with('n')) {
    keyword.dimension = true;
    prefix.remove_prefix(1);
  }
  keyword.valid = prefix.empty();
  return keyword;
}

bool is_skippable(std::string_view line) { return line.empty() || line.starts_with('#'); }

// The next line that is neither blank nor a comment, with comments after '#' cut off.
bool next_content_line(LineScanner& lines, std::string_view& line) {
  while (lines.next(line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (!is_skippable(line)) return true;
  }
  return false;
}

std::uint64_t parse_count(std::string_view word, const char* what, const std::string& path,
                          std::int64_t line) {
  std::int64_t value = 0;
  if (!parse_integer(word, value) || value < 0)
    throw Error(ErrorKind::kFormat,
                std::string("bad OFF counts line: expected the number of ") + what, path, line);
  return static_cast<std::uint64_t>(value);
}

// 4OFF's x y z w as the point x/w y/w z/w. A w of 0 is a point at infinity, and a tiny one
// (1e-310) overflows the division: neither is a point of a cloud.
void divide_by_w(double* values, const std::string& path, std::int64_t line) {
  const double w = values[3];
  if (w == 0.0) throw Error(ErrorKind::kBadGeometry, "vertex at infinity (w = 0)", path, line);
  for (std::size_t axis = 0; axis < 3; ++axis) values[axis] /= w;
  if (!std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2])) {
    char number[32];
    char* end = std::to_chars(number, number + sizeof number, w).ptr;
    throw Error(ErrorKind::kBadGeometry,
                "non-finite coordinate after dividing by w = " +
                    std::string(number, static_cast<std::size_t>(end - number)),
                path, line);
  }
}

}  // namespace

PointCloud parse_off_cloud(std::string_view data, const std::string& path) {
  LineScanner lines(data);
  std::string_view line;
  if (!next_content_line(lines, line))
    throw Error(ErrorKind::kFormat, "not an OFF file (no 'OFF' keyword)", path, 1);
  std::string_view rest = line;
  const OffKeyword keyword = parse_off_keyword(next_word(rest));
  if (!keyword.valid)
    throw Error(ErrorKind::kFormat, "not an OFF file (no 'OFF' keyword)", path,
                lines.line_number());
  if (keyword.dimension)
    throw Error(ErrorKind::kFormat, "nOFF (vertices of any dimension) is not supported", path,
                lines.line_number());
  if (next_word(rest) == "BINARY")
    throw Error(ErrorKind::kFormat, "binary OFF is not supported; write it as ascii OFF", path,
                lines.line_number());
  // The counts may follow the keyword on the same line.
  rest = trim(line.substr(line.find("OFF") + 3));
  if (rest.empty()) {
    if (!next_content_line(lines, line))
      throw Error(ErrorKind::kFormat, "truncated: no counts line", path, lines.line_number());
    rest = line;
  }
  const std::int64_t counts_line = lines.line_number();
  const std::uint64_t vertices = parse_count(next_word(rest), "vertices", path, counts_line);
  const std::uint64_t faces = parse_count(next_word(rest), "faces", path, counts_line);
  // A vertex line is at least "0 0 0\n": a count the bytes cannot hold is refused before the
  // points are allocated.
  if (vertices > data.size() / 6)
    throw Error(
        ErrorKind::kFormat,
        "the header claims " + std::to_string(vertices) + " vertices, more than the file can hold",
        path, counts_line);

  PointCloud cloud;
  cloud.points.reserve(static_cast<std::size_t>(vertices));
  const std::size_t width = keyword.homogeneous ? 4 : 3;
  for (std::uint64_t i = 0; i < vertices; ++i) {
    if (!next_content_line(lines, line))
      throw Error(
          ErrorKind::kFormat,
          "truncated: " + std::to_string(i) + " of " + std::to_string(vertices) + " vertices", path,
          lines.line_number());
    double values[4] = {0, 0, 0, 1};
    parse_vertex_numbers(line, values, width, path, lines.line_number());
    if (keyword.homogeneous) divide_by_w(values, path, lines.line_number());
    cloud.points.push_back({values[0], values[1], values[2]});
  }
  for (std::uint64_t i = 0; i < faces; ++i)
    if (!next_content_line(lines, line))
      throw Error(ErrorKind::kFormat,
                  "truncated: " + std::to_string(i) + " of " + std::to_string(faces) + " faces",
                  path, lines.line_number());
  return cloud;
}

}  // namespace geoskel::detail
