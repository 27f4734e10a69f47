// The point-cloud readers on an in-memory buffer: read_point_cloud reads the file once and hands
// the bytes here, the istream overloads in read.hpp read the stream and do the same.
#pragma once

#include <string>
#include <string_view>

#include "geoskel/point_cloud.hpp"

namespace geoskel::detail {

PointCloud parse_ply_cloud(std::string_view data, const std::string& path);
PointCloud parse_xyz_cloud(std::string_view data, const std::string& path);

}  // namespace geoskel::detail
