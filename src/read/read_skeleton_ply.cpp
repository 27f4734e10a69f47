// Reads a skeleton from a PLY file: the vertex element's x, y, z and optional radius, and the
// optional edge element's vertex1, vertex2 (0-based vertex indices, either direction).
#include <cmath>

#include "geoskel/error.hpp"
#include "read/ply_format.hpp"
#include "read/skeleton_from_links.hpp"
#include "read/skeleton_readers.hpp"

namespace geoskel::detail {
namespace {

std::size_t scalar_property(const PlyElement& element, const char* name, const std::string& path) {
  const std::ptrdiff_t p = element.find(name);
  if (p < 0 || element.properties[static_cast<std::size_t>(p)].is_list)
    throw Error(ErrorKind::kFormat, element.name + " element has no scalar '" + name + "' property",
                path, element.header_line);
  return static_cast<std::size_t>(p);
}

}  // namespace

Skeleton parse_ply_skeleton(std::string_view data, const std::string& path) {
  const PlyHeader header = parse_ply_header(data, path);
  const std::ptrdiff_t vertex = header.find("vertex");
  if (vertex < 0) throw Error(ErrorKind::kFormat, "no 'vertex' element", path);
  const std::ptrdiff_t edge = header.find("edge");
  const PlyElement& vertices = header.elements[static_cast<std::size_t>(vertex)];

  std::vector<PlyRequest> requests(header.elements.size());
  PlyRequest& vertex_request = requests[static_cast<std::size_t>(vertex)];
  vertex_request.require_finite = true;
  for (const char* name : {"x", "y", "z"})
    vertex_request.properties.push_back(scalar_property(vertices, name, path));
  const bool has_radius = vertices.find("radius") >= 0;
  if (has_radius) vertex_request.properties.push_back(scalar_property(vertices, "radius", path));
  if (edge >= 0) {
    const PlyElement& edges = header.elements[static_cast<std::size_t>(edge)];
    for (const char* name : {"vertex1", "vertex2"})
      requests[static_cast<std::size_t>(edge)].properties.push_back(
          scalar_property(edges, name, path));
  }

  const std::vector<std::vector<double>> values = decode_ply_body(data, header, requests, path);
  const std::vector<double>& vertex_values = values[static_cast<std::size_t>(vertex)];
  const std::size_t width = has_radius ? 4 : 3;
  std::vector<SkeletonNode> nodes(vertex_values.size() / width);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double* row = &vertex_values[i * width];
    nodes[i].position = {row[0], row[1], row[2]};
    if (has_radius) nodes[i].radius = row[3];
  }

  std::vector<std::pair<std::size_t, std::size_t>> links;
  if (edge >= 0) {
    const std::vector<double>& edge_values = values[static_cast<std::size_t>(edge)];
    links.reserve(edge_values.size() / 2);
    for (std::size_t k = 0; k + 1 < edge_values.size(); k += 2) {
      std::size_t ends[2];
      for (int j = 0; j < 2; ++j) {
        const double index = edge_values[k + static_cast<std::size_t>(j)];
        if (!(index >= 0 && index < static_cast<double>(nodes.size())) ||
            index != std::floor(index))
          throw Error(ErrorKind::kFormat,
                      "edge " + std::to_string(k / 2) + " names a vertex outside 0.." +
                          std::to_string(nodes.size()) + " (exclusive)",
                      path);
        ends[j] = static_cast<std::size_t>(index);
      }
      links.emplace_back(ends[0], ends[1]);
    }
  }
  return skeleton_from_edges(std::move(nodes), links, path);
}

}  // namespace geoskel::detail
