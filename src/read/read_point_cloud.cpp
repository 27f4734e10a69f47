// Reads a point cloud from a file, a stream or memory, choosing the reader from the format
// option or the extension.
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "read/cloud_readers.hpp"
#include "read/file_extension.hpp"
#include "read/read_file_contents.hpp"

namespace geoskel {
namespace {

PointCloud parse_with_format(std::string_view data, CloudFormat format, const ReadOptions& options,
                             const std::string& name, ReadInfo& info) {
  if (data.empty()) throw Error(ErrorKind::kFormat, "empty file", name);
  PointCloud cloud;
  switch (format) {
    case CloudFormat::kPly:
      cloud = detail::parse_ply_cloud(data, name);
      break;
    case CloudFormat::kText:
      cloud = detail::parse_xyz_cloud(data, name, options.columns);
      break;
    case CloudFormat::kPcd:
      cloud = detail::parse_pcd_cloud(data, name, info.dropped_invalid_points);
      break;
    case CloudFormat::kLas:
      cloud = detail::parse_las_cloud(data, name);
      break;
    case CloudFormat::kObj:
      cloud = detail::parse_obj_cloud(data, name);
      break;
    case CloudFormat::kOff:
      cloud = detail::parse_off_cloud(data, name);
      break;
    case CloudFormat::kStl:
      cloud = detail::parse_stl_cloud(data, name);
      break;
    case CloudFormat::kAuto:
      throw Error(ErrorKind::kBadParams, "no point cloud format given", name);
  }
  info.format = format;
  // The single readers may return an empty cloud (a valid file with no vertices); as the input
  // of the pipeline that is an error the user should hear about here, with the path.
  if (cloud.empty()) {
    if (info.dropped_invalid_points > 0)
      throw Error(ErrorKind::kBadGeometry,
                  "no points (all " + std::to_string(info.dropped_invalid_points) +
                      " have a NaN coordinate)",
                  name);
    throw Error(ErrorKind::kBadGeometry, "no points", name);
  }
  return cloud;
}

// ".ply, .xyz, ...": the format names as the extensions they also are.
std::string expected_extensions() {
  std::string list = "." + cloud_format_names();
  for (std::size_t at = list.find(", "); at != std::string::npos; at = list.find(", ", at + 3))
    list.insert(at + 2, ".");
  return list;
}

void check_text_only_options(CloudFormat format, const ReadOptions& options,
                             const std::string& name) {
  if (!options.columns.empty() && format != CloudFormat::kText)
    throw Error(ErrorKind::kBadParams, "column selection applies to text (xyz, csv) input only",
                name);
}

}  // namespace

PointCloud read_point_cloud(const std::string& path) { return read_point_cloud(path, {}); }

PointCloud read_point_cloud(const std::string& path, const ReadOptions& options, ReadInfo* info) {
  // The format is settled first: it needs no file access and is the likelier mistake.
  const CloudFormat format =
      options.format != CloudFormat::kAuto ? options.format : cloud_format_of_path(path);
  if (format == CloudFormat::kAuto)
    throw Error(ErrorKind::kFormat,
                "unknown point cloud extension '" + detail::lower_extension(path) + "' (expected " +
                    expected_extensions() + ")",
                path);
  check_text_only_options(format, options, path);
  const std::string data = detail::read_file_contents(path);
  ReadInfo found;
  PointCloud cloud = parse_with_format(data, format, options, path, found);
  if (info != nullptr) *info = found;
  return cloud;
}

PointCloud parse_point_cloud(std::string_view data, const ReadOptions& options,
                             const std::string& name, ReadInfo* info) {
  if (options.format == CloudFormat::kAuto)
    throw Error(ErrorKind::kBadParams,
                "the format of a stream must be given (one of " + cloud_format_names() + ")", name);
  check_text_only_options(options.format, options, name);
  ReadInfo found;
  PointCloud cloud = parse_with_format(data, options.format, options, name, found);
  if (info != nullptr) *info = found;
  return cloud;
}

PointCloud read_point_cloud(std::istream& in, const ReadOptions& options, const std::string& name,
                            ReadInfo* info) {
  if (options.format == CloudFormat::kAuto)
    throw Error(ErrorKind::kBadParams,
                "the format of a stream must be given (one of " + cloud_format_names() + ")", name);
  const std::string data = detail::read_stream_contents(in, name);
  return parse_point_cloud(data, options, name, info);
}

}  // namespace geoskel
