// The point-cloud formats by name and extension: the one table the readers, the command line's
// --format option and the error messages take them from.
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "read/file_extension.hpp"

namespace geoskel {
namespace {

struct FormatName {
  const char* name;  ///< also the extension, with a dot in front
  CloudFormat format;
};

// Order is the order of the help text; aliases (txt, pts, laz) follow their main name.
constexpr FormatName kFormatNames[] = {
    {"ply", CloudFormat::kPly},  {"xyz", CloudFormat::kText}, {"txt", CloudFormat::kText},
    {"csv", CloudFormat::kText}, {"pts", CloudFormat::kText}, {"pcd", CloudFormat::kPcd},
    {"las", CloudFormat::kLas},  {"laz", CloudFormat::kLas},  {"obj", CloudFormat::kObj},
    {"off", CloudFormat::kOff},  {"stl", CloudFormat::kStl},
};

std::string lower(std::string text) {
  for (char& c : text)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return text;
}

CloudFormat find_format(const std::string& lower_name) {
  for (const FormatName& entry : kFormatNames)
    if (lower_name == entry.name) return entry.format;
  return CloudFormat::kAuto;
}

}  // namespace

CloudFormat parse_cloud_format(const std::string& name) {
  const CloudFormat format = find_format(lower(name));
  if (format == CloudFormat::kAuto)
    throw Error(ErrorKind::kBadParams, "unknown point cloud format '" + name + "' (expected " +
                                           cloud_format_names() + ")");
  return format;
}

CloudFormat cloud_format_of_path(const std::string& path) {
  const std::string extension = detail::lower_extension(path);
  if (extension.size() < 2) return CloudFormat::kAuto;
  return find_format(extension.substr(1));
}

std::string cloud_format_names() {
  std::string names;
  for (const FormatName& entry : kFormatNames) {
    if (!names.empty()) names += ", ";
    names += entry.name;
  }
  return names;
}

}  // namespace geoskel
