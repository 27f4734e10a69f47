#pragma once

#include <string>

#include "geoskel/point_cloud.hpp"
#include "geoskel/result.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Writes a skeleton, choosing the format from the extension of `path`:
///   .swc   seven columns "id type x y z radius parent", ids from 1, parent -1 at a root
///   .json  {"nodes":[{id,x,y,z,radius,level}], "edges":[[parent_id, child_id]], "params":{}}
///   .ply   ascii PLY, vertex (x, y, z, radius) and edge (vertex1, vertex2) elements
///   .obj   "v x y z" lines then "l parent child" lines (1-based)
/// The file is written to a temporary file beside `path` and renamed over it, so a failure
/// never leaves a partial file. Numbers are printed with enough digits to round-trip and in
/// the C locale, so the bytes depend only on the skeleton. Throws Error (kIo, kBadParams for
/// an unknown extension).
void write_skeleton(const Result& result, const std::string& path);

/// The same for a bare skeleton; the JSON "params" object is then empty.
void write_skeleton(const Skeleton& skeleton, const std::string& path);

/// Writes the input points with their labels as a binary little-endian PLY: x, y, z (float64),
/// distance (float64, geodesic distance to the source, -1 where unreachable), level (int32,
/// -1 below the first level), node (int32, skeleton node index, 0-based) and component (int32).
/// Atomic like write_skeleton.
void write_labels_ply(const PointCloud& cloud, const PointLabels& labels, const std::string& path);

/// Writes `contents` to `path` through a temporary file beside it and a rename.
/// Refuses (Error kIo) when `path` names an existing directory.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace geoskel
