// Reads a point cloud file, choosing the reader from the extension.
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "read/cloud_readers.hpp"
#include "read/file_extension.hpp"
#include "read/read_file_contents.hpp"

namespace geoskel {

PointCloud read_point_cloud(const std::string& path) {
  // The extension is checked first: it needs no file access and is the likelier mistake.
  const std::string extension = detail::lower_extension(path);
  const bool is_ply = extension == ".ply";
  const bool is_text =
      extension == ".xyz" || extension == ".txt" || extension == ".csv" || extension == ".pts";
  if (!is_ply && !is_text)
    throw Error(
        ErrorKind::kFormat,
        "unknown point cloud extension '" + extension + "' (expected .ply, .xyz, .txt, .csv, .pts)",
        path);

  const std::string data = detail::read_file_contents(path);
  if (data.empty()) throw Error(ErrorKind::kFormat, "empty file", path);
  PointCloud cloud =
      is_ply ? detail::parse_ply_cloud(data, path) : detail::parse_xyz_cloud(data, path);
  // The single readers may return an empty cloud (a valid file with no vertices); as the input
  // of the pipeline that is an error the user should hear about here, with the path.
  if (cloud.empty()) throw Error(ErrorKind::kBadGeometry, "no points", path);
  return cloud;
}

}  // namespace geoskel
