// The skeleton readers on an in-memory buffer, one per format; read_skeleton picks one by
// extension.
#pragma once

#include <string>
#include <string_view>

#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

/// SWC: "id type x y z radius parent" lines, '#' comments; ids any distinct positive integers.
Skeleton parse_swc_skeleton(std::string_view data, const std::string& path);
/// geoskel's JSON: "nodes" (id, x, y, z, radius, level) and "edges" ([parent_id, child_id]).
Skeleton parse_json_skeleton(std::string_view data, const std::string& path);
/// OBJ: "v" and "l" lines; vertices at exactly the same position are merged.
Skeleton parse_obj_skeleton(std::string_view data, const std::string& path);
/// PLY: vertex (x, y, z, optional radius) and optional edge (vertex1, vertex2) elements.
Skeleton parse_ply_skeleton(std::string_view data, const std::string& path);

}  // namespace geoskel::detail
