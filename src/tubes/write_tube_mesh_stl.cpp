// Binary STL: an 80-byte header, the triangle count, then per triangle its unit normal and
// three corners as float32 and a zero attribute word.

#include "geoskel/version.hpp"
#include "tubes/tube_mesh_formats.hpp"

namespace geoskel::detail {
namespace {

void append_float_point(std::string& out, Vec3 p) {
  append_little_endian(out, static_cast<float>(p.x));
  append_little_endian(out, static_cast<float>(p.y));
  append_little_endian(out, static_cast<float>(p.z));
}

}  // namespace

std::string format_tube_mesh_stl(const TriangleMesh& mesh) {
  // The header must not begin with "solid", or readers take the file for ASCII STL.
  std::string header = std::string("geoskel ") + kVersion + " tube mesh";
  header.resize(80, ' ');
  std::string out = header;
  out.reserve(84 + mesh.triangles.size() * 50);
  append_little_endian(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]];
    const Vec3 b = mesh.vertices[t[1]];
    const Vec3 c = mesh.vertices[t[2]];
    const Vec3 n = cross(b - a, c - a);
    const double length = norm(n);
    append_float_point(out, length > 0.0 ? n / length : Vec3{});
    append_float_point(out, a);
    append_float_point(out, b);
    append_float_point(out, c);
    append_little_endian(out, std::uint16_t{0});
  }
  return out;
}

}  // namespace geoskel::detail
