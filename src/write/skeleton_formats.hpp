// The text of each skeleton format, shared by both write_skeleton overloads: `report` is the
// Result the skeleton came from (for the parameters it records), or nullptr for a bare skeleton.
#pragma once

#include <string>

#include "geoskel/result.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

std::string format_swc(const Skeleton& skeleton, const Result* report);
std::string format_json(const Skeleton& skeleton, const Result* report);
std::string format_skeleton_ply(const Skeleton& skeleton, const Result* report);
std::string format_obj(const Skeleton& skeleton, const Result* report);
std::string format_vtk_legacy(const Skeleton& skeleton, const Result* report);
std::string format_vtp(const Skeleton& skeleton, const Result* report);
std::string format_cylinder_csv(const Skeleton& skeleton, const Result* report);

/// Refuses (Error kBadParams / kBadGeometry naming `path`) a skeleton whose parents are not
/// earlier nodes or whose values are not finite: no format could be read back.
void check_skeleton(const Skeleton& skeleton, const std::string& path);

/// "neighbor_count=8 max_neighbor_count=24 ... place_branch_nodes=true": the parameters on one
/// line, for the comment headers of the text formats.
std::string describe_params(const Params& params);

}  // namespace geoskel::detail
