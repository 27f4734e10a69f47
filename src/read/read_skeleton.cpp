// Reads a skeleton or reference centerline file, choosing the reader from the extension.
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "read/file_extension.hpp"
#include "read/read_file_contents.hpp"
#include "read/skeleton_readers.hpp"

namespace geoskel {

Skeleton read_skeleton(const std::string& path) {
  using Parser = Skeleton (*)(std::string_view, const std::string&);
  const std::string extension = detail::lower_extension(path);
  Parser parse = nullptr;
  if (extension == ".swc") parse = detail::parse_swc_skeleton;
  if (extension == ".json") parse = detail::parse_json_skeleton;
  if (extension == ".obj") parse = detail::parse_obj_skeleton;
  if (extension == ".ply") parse = detail::parse_ply_skeleton;
  if (parse == nullptr)
    throw Error(ErrorKind::kFormat,
                "unknown skeleton extension '" + extension + "' (expected .swc, .json, .obj, .ply)",
                path);
  const std::string data = detail::read_file_contents(path);
  if (data.empty()) throw Error(ErrorKind::kFormat, "empty file", path);
  return parse(data, path);
}

}  // namespace geoskel
