// Writes a skeleton file, choosing the format from the extension (or a format name, for
// standard output); both overloads share the formatters, the Result one adding the parameters
// the skeleton was extracted with.
#include <cmath>
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/write.hpp"
#include "read/file_extension.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel {
namespace {

using Formatter = std::string (*)(const Skeleton&, const Result*);

struct SkeletonFormat {
  const char* name;  ///< also the extension, without its dot
  Formatter format;
};

// The one table of skeleton formats: extensions, --format-out names and messages.
constexpr SkeletonFormat kSkeletonFormats[] = {
    {"swc", detail::format_swc},          {"json", detail::format_json},
    {"ply", detail::format_skeleton_ply}, {"obj", detail::format_obj},
    {"vtk", detail::format_vtk_legacy},   {"vtp", detail::format_vtp},
    {"csv", detail::format_cylinder_csv},
};

std::string lower(std::string text) {
  for (char& c : text)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return text;
}

Formatter find_formatter(const std::string& name) {
  const std::string wanted = lower(name);
  for (const SkeletonFormat& entry : kSkeletonFormats)
    if (wanted == entry.name) return entry.format;
  return nullptr;
}

std::string expected_extensions() {
  std::string list;
  for (const SkeletonFormat& entry : kSkeletonFormats) {
    if (!list.empty()) list += ", ";
    list += '.';
    list += entry.name;
  }
  return list;
}

std::string format_by_name(const Skeleton& skeleton, const Result* report,
                           const std::string& name) {
  const Formatter format = find_formatter(name);
  if (format == nullptr)
    throw Error(ErrorKind::kBadParams, "unknown skeleton format '" + name + "' (expected " +
                                           skeleton_format_names() + ")");
  detail::check_skeleton(skeleton, "");
  return format(skeleton, report);
}

void write_skeleton_file(const Skeleton& skeleton, const Result* report, const std::string& path) {
  const std::string extension = detail::lower_extension(path);
  const Formatter format = extension.empty() ? nullptr : find_formatter(extension.substr(1));
  if (format == nullptr)
    throw Error(
        ErrorKind::kBadParams,
        "unknown skeleton extension '" + extension + "' (expected " + expected_extensions() + ")",
        path);
  detail::check_skeleton(skeleton, path);
  write_file_atomically(path, format(skeleton, report));
}

}  // namespace

namespace detail {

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
  for (const auto& [a, b] : skeleton.loop_edges) {
    const auto count = static_cast<std::int64_t>(skeleton.size());
    if (a < 0 || b < 0 || a >= count || b >= count || a == b)
      throw Error(ErrorKind::kBadParams,
                  "skeleton loop edge " + std::to_string(a) + "-" + std::to_string(b) +
                      " does not join two distinct nodes",
                  path);
  }
}

}  // namespace detail

std::string skeleton_format_names() {
  std::string list;
  for (const SkeletonFormat& entry : kSkeletonFormats) {
    if (!list.empty()) list += ", ";
    list += entry.name;
  }
  return list;
}

bool is_skeleton_format(const std::string& name) { return find_formatter(name) != nullptr; }

std::string format_skeleton(const Result& result, const std::string& name) {
  return format_by_name(result.skeleton, &result, name);
}

std::string format_skeleton(const Skeleton& skeleton, const std::string& name) {
  return format_by_name(skeleton, nullptr, name);
}

void write_skeleton(const Result& result, const std::string& path) {
  write_skeleton_file(result.skeleton, &result, path);
}

void write_skeleton(const Skeleton& skeleton, const std::string& path) {
  write_skeleton_file(skeleton, nullptr, path);
}

}  // namespace geoskel
