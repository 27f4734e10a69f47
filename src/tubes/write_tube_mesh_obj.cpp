// Wavefront OBJ text: "v x y z" lines, then "f a b c" lines (1-based).

#include "geoskel/version.hpp"
#include "tubes/tube_mesh_formats.hpp"
#include "write/format_number.hpp"

namespace geoskel::detail {

std::string format_tube_mesh_obj(const TriangleMesh& mesh) {
  std::string out = "# geoskel ";
  out += kVersion;
  out += " tube mesh: " + std::to_string(mesh.vertices.size()) + " vertices, " +
         std::to_string(mesh.triangles.size()) + " triangles\n";
  out.reserve(out.size() + mesh.vertices.size() * 48 + mesh.triangles.size() * 24);
  for (const Vec3& v : mesh.vertices) {
    out += "v ";
    append_point(out, v);
    out += '\n';
  }
  for (const auto& t : mesh.triangles) {
    out += 'f';
    for (const std::uint32_t index : t) {
      out += ' ';
      append_number(out, std::uint64_t{index} + 1);
    }
    out += '\n';
  }
  return out;
}

}  // namespace geoskel::detail
