// Area and enclosed volume of a triangle mesh.

#include "geoskel/tubes.hpp"

namespace geoskel {

double mesh_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]];
    area += 0.5 * norm(cross(mesh.vertices[t[1]] - a, mesh.vertices[t[2]] - a));
  }
  return area;
}

double mesh_volume(const TriangleMesh& mesh) {
  // Signed tetrahedra against a point of the mesh (not the origin): the sum is the same for a
  // closed mesh, and far-off coordinates lose no precision to cancellation.
  if (mesh.vertices.empty()) return 0.0;
  const Vec3 origin = mesh.vertices.front();
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - origin;
    const Vec3 b = mesh.vertices[t[1]] - origin;
    const Vec3 c = mesh.vertices[t[2]] - origin;
    six_volume += dot(a, cross(b, c));
  }
  return six_volume / 6.0;
}

}  // namespace geoskel
