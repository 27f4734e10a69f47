// Reads a cloud together with the per-point labels of `geoskel extract --labels`, so that the
// pictures of a finished run can be drawn again without running it.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "geoskel/view.hpp"
#include "read/cloud_readers.hpp"
#include "read/file_extension.hpp"
#include "read/ply_format.hpp"
#include "read/read_file_contents.hpp"
#include "write/format_number.hpp"

namespace geoskel {
namespace {

constexpr const char* kColumns[] = {"x", "y", "z", "distance", "level", "node"};

// A level or node as the file holds it (any PLY type, so a double here). Negative means none
// (PointValues: "< 0 where unknown", as write_labels_ply writes it), and so does NaN, as a
// non-finite distance means unreachable. Anything else must be a whole number that fits an
// int32: a fractional or huge value is not a label of geoskel's, and its cast would be
// undefined behaviour, so the file is refused, naming the vertex.
std::int32_t label_of(double value, const char* name, std::size_t vertex, const std::string& path) {
  if (std::isnan(value) || value < 0.0) return -1;
  if (value > static_cast<double>(std::numeric_limits<std::int32_t>::max()) ||
      value != std::floor(value)) {
    std::string number;
    detail::append_number(number, value);
    throw Error(ErrorKind::kFormat,
                std::string("vertex ") + std::to_string(vertex) + " has " + name + " " + number +
                    ", not a label (a whole number below 2^31, or negative for none)",
                path);
  }
  return static_cast<std::int32_t>(value);
}

// Builds the cloud and its values straight from the decoded rows.
class LabelSink : public detail::PlyRowSink {
 public:
  LabelSink(LabelledCloud& out, const std::string& path) : out_(out), path_(path) {}
  void reserve(std::size_t rows) override {
    out_.cloud.points.reserve(rows);
    out_.values.distance.reserve(rows);
    out_.values.level.reserve(rows);
    out_.values.node.reserve(rows);
  }
  void add_row(const double* v) override {
    out_.cloud.points.push_back({v[0], v[1], v[2]});
    out_.values.distance.push_back(std::isfinite(v[3]) ? v[3] : -1.0);
    const std::size_t vertex = out_.values.level.size();
    out_.values.level.push_back(label_of(v[4], "level", vertex, path_));
    out_.values.node.push_back(label_of(v[5], "node", vertex, path_));
  }

 private:
  LabelledCloud& out_;
  const std::string& path_;
};

/// The vertex element's property indices of kColumns, or an empty list when any is missing.
std::vector<std::size_t> label_columns(const detail::PlyElement& vertex) {
  std::vector<std::size_t> columns;
  for (const char* name : kColumns) {
    const std::ptrdiff_t p = vertex.find(name);
    if (p < 0 || vertex.properties[static_cast<std::size_t>(p)].is_list) return {};
    columns.push_back(static_cast<std::size_t>(p));
  }
  return columns;
}

}  // namespace

LabelledCloud read_labelled_cloud(const std::string& path) {
  LabelledCloud out;
  if (detail::lower_extension(path) != ".ply") {
    out.cloud = read_point_cloud(path);
    return out;
  }
  const std::string data = detail::read_file_contents(path);
  const detail::PlyHeader header = detail::parse_ply_header(data, path);
  const std::ptrdiff_t vertex = header.find("vertex");
  const std::vector<std::size_t> columns =
      vertex < 0 ? std::vector<std::size_t>{}
                 : label_columns(header.elements[static_cast<std::size_t>(vertex)]);
  if (columns.empty()) {
    out.cloud = read_point_cloud(path);
    return out;
  }
  std::vector<detail::PlyRequest> requests(header.elements.size());
  detail::PlyRequest& request = requests[static_cast<std::size_t>(vertex)];
  request.properties = columns;
  LabelSink sink(out, path);
  request.sink = &sink;
  detail::decode_ply_body(data, header, requests, path);
  for (const Vec3& p : out.cloud.points)
    if (!is_finite(p)) throw Error(ErrorKind::kBadGeometry, "non-finite coordinate", path);
  if (out.cloud.empty()) throw Error(ErrorKind::kBadGeometry, "no points", path);
  out.has_labels = true;
  return out;
}

}  // namespace geoskel
