// Writes a tube mesh in the format its path's extension names.

#include <algorithm>
#include <filesystem>

#include "geoskel/error.hpp"
#include "geoskel/write.hpp"
#include "tubes/tube_mesh_formats.hpp"

namespace geoskel {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

bool is_tube_mesh_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".ply" || ext == ".stl";
}

void write_tube_mesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  std::string bytes;
  if (ext == ".obj") {
    bytes = detail::format_tube_mesh_obj(mesh);
  } else if (ext == ".ply") {
    bytes = detail::format_tube_mesh_ply(mesh);
  } else if (ext == ".stl") {
    bytes = detail::format_tube_mesh_stl(mesh);
  } else {
    throw Error(ErrorKind::kBadParams, "unknown tube mesh extension (expected .obj, .ply or .stl)",
                path);
  }
  write_file_atomically(path, bytes);
}

}  // namespace geoskel
