// Writes a skeleton file, choosing the format from the extension; both overloads share the
// formatters, the Result one adding the parameters the skeleton was extracted with.
#include <cmath>
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/write.hpp"
#include "read/file_extension.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel {
namespace {

// A skeleton that breaks its invariant would be written as a file no reader accepts (a
// dangling parent id) or as invalid JSON ("nan"): refuse it before touching the disk.
void check_skeleton(const Skeleton& skeleton, const std::string& path) {
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const SkeletonNode& node = skeleton.nodes[i];
    if (node.parent < -1 || (node.parent >= 0 && static_cast<std::size_t>(node.parent) >= i))
      throw Error(ErrorKind::kBadParams,
                  "skeleton node " + std::to_string(i) + " has parent " +
                      std::to_string(node.parent) + " (must be -1 or an earlier node)",
                  path);
    if (!is_finite(node.position) || !std::isfinite(node.radius))
      throw Error(ErrorKind::kBadGeometry,
                  "skeleton node " + std::to_string(i) + " has a non-finite position or radius",
                  path);
  }
}

void write_skeleton_file(const Skeleton& skeleton, const Result* report, const std::string& path) {
  using Formatter = std::string (*)(const Skeleton&, const Result*);
  const std::string extension = detail::lower_extension(path);
  Formatter format = nullptr;
  if (extension == ".swc") format = detail::format_swc;
  if (extension == ".json") format = detail::format_json;
  if (extension == ".ply") format = detail::format_skeleton_ply;
  if (extension == ".obj") format = detail::format_obj;
  if (format == nullptr)
    throw Error(ErrorKind::kBadParams,
                "unknown skeleton extension '" + extension + "' (expected .swc, .json, .ply, .obj)",
                path);
  check_skeleton(skeleton, path);
  write_file_atomically(path, format(skeleton, report));
}

}  // namespace

void write_skeleton(const Result& result, const std::string& path) {
  write_skeleton_file(result.skeleton, &result, path);
}

void write_skeleton(const Skeleton& skeleton, const std::string& path) {
  write_skeleton_file(skeleton, nullptr, path);
}

}  // namespace geoskel
