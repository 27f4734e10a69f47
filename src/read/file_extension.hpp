// The lower-cased extension of a path ("/a/b.PLY" -> ".ply"), for choosing a reader or writer.
#pragma once

#include <filesystem>
#include <string>

namespace geoskel::detail {

inline std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return extension;
}

}  // namespace geoskel::detail
