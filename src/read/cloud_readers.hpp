// The point-cloud readers on an in-memory buffer: read_point_cloud reads the file (or stream)
// once and hands the bytes to the reader of its format.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "geoskel/point_cloud.hpp"

namespace geoskel::detail {

PointCloud parse_ply_cloud(std::string_view data, const std::string& path);
/// `columns` as in ReadOptions::columns.
PointCloud parse_xyz_cloud(std::string_view data, const std::string& path,
                           const std::string& columns = {});
/// `dropped` receives the number of points left out for a NaN coordinate.
PointCloud parse_pcd_cloud(std::string_view data, const std::string& path, std::size_t& dropped);
PointCloud parse_las_cloud(std::string_view data, const std::string& path);
PointCloud parse_obj_cloud(std::string_view data, const std::string& path);
PointCloud parse_off_cloud(std::string_view data, const std::string& path);
PointCloud parse_stl_cloud(std::string_view data, const std::string& path);

}  // namespace geoskel::detail
