// Binary little-endian PLY: vertex x y z as float64 (georeferenced coordinates keep their
// precision), face vertex_indices as a uchar-counted int32 list.

#include "geoskel/version.hpp"
#include "tubes/tube_mesh_formats.hpp"

namespace geoskel::detail {

std::string format_tube_mesh_ply(const TriangleMesh& mesh) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment geoskel ";
  out += kVersion;
  out += " tube mesh\nelement vertex " + std::to_string(mesh.vertices.size()) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
         std::to_string(mesh.triangles.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + mesh.vertices.size() * 24 + mesh.triangles.size() * 13);
  for (const Vec3& v : mesh.vertices) {
    append_little_endian(out, v.x);
    append_little_endian(out, v.y);
    append_little_endian(out, v.z);
  }
  for (const auto& t : mesh.triangles) {
    append_little_endian(out, std::uint8_t{3});
    for (const std::uint32_t index : t) append_little_endian(out, static_cast<std::int32_t>(index));
  }
  return out;
}

}  // namespace geoskel::detail
