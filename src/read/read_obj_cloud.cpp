// Reads the vertices of an OBJ mesh ("v x y z [w] [r g b]" lines) as a point cloud; faces,
// normals, texture coordinates and every other line are ignored.
#include <string>

#include "read/cloud_readers.hpp"
#include "read/mesh_text.hpp"

namespace geoskel::detail {

PointCloud parse_obj_cloud(std::string_view data, const std::string& path) {
  PointCloud cloud;
  // "v 1 2 3\n" is the shortest vertex line.
  cloud.points.reserve(data.size() / 24);
  LineScanner lines(data);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view rest = trim(line);
    if (!rest.starts_with("v ") && !rest.starts_with("v\t")) continue;
    rest.remove_prefix(2);
    double xyz[3];
    parse_vertex_numbers(rest, xyz, 3, path, lines.line_number());
    cloud.points.push_back({xyz[0], xyz[1], xyz[2]});
  }
  return cloud;
}

}  // namespace geoskel::detail
