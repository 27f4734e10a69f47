#pragma once

#include <istream>
#include <string>

#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Reads a point cloud, choosing the format from the file extension (case-insensitive):
///   .ply        PLY ascii, binary_little_endian or binary_big_endian; the vertex element's
///               x, y, z in any numeric type; other properties and elements skipped.
///   .xyz .txt .csv .pts  text, x y z per line separated by spaces, tabs or commas; extra
///               columns ignored; blank lines and lines starting with '#' skipped.
/// Throws Error (kIo, kFormat, kBadGeometry for NaN/infinite coordinates) naming the path.
PointCloud read_point_cloud(const std::string& path);

/// The same readers on an open binary stream; `path` only names the source in errors.
PointCloud read_ply(std::istream& in, const std::string& path);
PointCloud read_xyz(std::istream& in, const std::string& path);

/// Reads a skeleton or a reference centerline: .swc, .json (geoskel's own), .obj (v and l
/// lines; polylines that share a vertex position are merged into one tree), .ply (vertex and
/// edge elements). Edges are turned into parent links by a traversal from the first vertex of
/// each connected piece. Throws Error like read_point_cloud.
Skeleton read_skeleton(const std::string& path);

}  // namespace geoskel
