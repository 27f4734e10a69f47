#pragma once

// Generalized cylinders: the skeleton turned back into a solid, one tube per branch, as the
// paper means it ("a spin curve together with a set of cross sections").
//
// Every branch (see branches.hpp) becomes one closed triangle mesh: a ring of `sides` vertices
// at each of its nodes, of that node's radius, in a cross-section frame carried along the
// branch by parallel transport (rotation-minimizing: the rings never twist about the axis), and
// a hemispherical cap of the end node's radius at both ends. Each branch's piece is therefore a
// closed, consistently oriented 2-manifold (every edge in exactly two triangles, normals
// outward), watertight on its own. At a branch node the parent's end cap and each child's start
// cap are hemispheres of the same node radius around the same point, so the branches join
// without a gap; the pieces overlap there (and a child's first ring lies inside the parent):
// the mesh is the union of closed pieces, not one boolean union. Where a branch bends more
// sharply than its radius (curvature radius below the tube radius) the rings of a piece may
// intersect each other; the piece stays closed but is then self-intersecting.
//
// Cross sections are circles: a Skeleton carries one radius per node, not the sections' spread
// along two axes, so elliptical sections are not offered.
//
// Units are the skeleton's (the cloud's) units.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel {

/// A plain triangle mesh: triangles index into vertices (0-based), counter-clockwise seen
/// from outside.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Index of the first triangle of each closed piece (one per branch), in branch order.
  std::vector<std::uint32_t> piece_first_triangle;
};

/// Options of tube_mesh.
struct TubeOptions {
  /// Vertices per ring (the polygon approximating each circular section), >= 3.
  int sides = 16;
  /// Latitude bands of each hemispherical cap, >= 1 (1: a cone to the pole).
  int cap_bands = 4;
};

/// The tubes around every branch of `skeleton` (see the top of this file). Nodes whose radius
/// is not positive and finite take the median of those that are. A lone node becomes a sphere.
/// Consecutive nodes at the same position are merged. A skeleton with n branches and N nodes
/// gives about N x sides + n x 2 x (cap_bands - 1) x sides vertices and twice as many
/// triangles. Throws Error(kBadGeometry) when a position is not finite or no node has a usable
/// radius, Error(kBadParams) for options out of range. An empty skeleton gives an empty mesh.
TriangleMesh tube_mesh(const Skeleton& skeleton, const TubeOptions& options = {});

/// Area of a mesh's triangles, in squared units.
double mesh_area(const TriangleMesh& mesh);

/// Volume enclosed by a closed, outward-oriented mesh (divergence theorem), in cubed units.
/// For tube_mesh's output it is the sum of the pieces' volumes: overlaps at joints count twice.
double mesh_volume(const TriangleMesh& mesh);

/// Writes a mesh, the format chosen by the extension of `path` (case-insensitive):
///   .obj  text, "v x y z" then "f a b c" (1-based), round-trip numbers in the C locale
///   .ply  binary little-endian, vertex x y z as float64, face vertex_indices as uchar/int32
///   .stl  binary, float32 (the format has no other), facet normals from the vertices
/// Atomic (write_file_atomically); the bytes depend only on the mesh. Throws Error(kIo), or
/// Error(kBadParams) for an unknown extension.
void write_tube_mesh(const TriangleMesh& mesh, const std::string& path);

/// True for the extensions write_tube_mesh knows.
bool is_tube_mesh_path(const std::string& path);

}  // namespace geoskel
