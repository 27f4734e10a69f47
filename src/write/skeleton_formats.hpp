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

/// "neighbor_count=8 max_neighbor_count=24 ... place_branch_nodes=true": the parameters on one
/// line, for the comment headers of the text formats.
std::string describe_params(const Params& params);

}  // namespace geoskel::detail
