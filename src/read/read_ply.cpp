// Reads the x, y, z properties of a PLY file's vertex element as a point cloud; every other
// property and element is skipped.
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "read/cloud_readers.hpp"
#include "read/ply_format.hpp"
#include "read/read_file_contents.hpp"

namespace geoskel {
namespace detail {
namespace {

// Builds the cloud straight from the decoded x, y, z rows.
class PointSink : public PlyRowSink {
 public:
  void reserve(std::size_t rows) override { cloud.points.reserve(rows); }
  void add_row(const double* xyz) override { cloud.points.push_back({xyz[0], xyz[1], xyz[2]}); }

  PointCloud cloud;
};

}  // namespace

PointCloud parse_ply_cloud(std::string_view data, const std::string& path) {
  const PlyHeader header = parse_ply_header(data, path);
  const std::ptrdiff_t vertex = header.find("vertex");
  if (vertex < 0) throw Error(ErrorKind::kFormat, "no 'vertex' element", path);
  const PlyElement& element = header.elements[static_cast<std::size_t>(vertex)];

  std::vector<PlyRequest> requests(header.elements.size());
  PlyRequest& request = requests[static_cast<std::size_t>(vertex)];
  request.require_finite = true;
  for (const char* name : {"x", "y", "z"}) {
    const std::ptrdiff_t p = element.find(name);
    if (p < 0 || element.properties[static_cast<std::size_t>(p)].is_list)
      throw Error(ErrorKind::kFormat,
                  std::string("vertex element has no scalar '") + name + "' property", path,
                  element.header_line);
    request.properties.push_back(static_cast<std::size_t>(p));
  }

  PointSink sink;
  request.sink = &sink;
  decode_ply_body(data, header, requests, path);
  return std::move(sink.cloud);
}

}  // namespace detail

PointCloud read_ply(std::istream& in, const std::string& path) {
  const std::string data = detail::read_stream_contents(in, path);
  return detail::parse_ply_cloud(data, path);
}

}  // namespace geoskel
