#include "read_off_vertices.hpp"

#include <fstream>
#include <sstream>

namespace geoskel::bench {
namespace {

/// The next line that is neither blank nor a comment.
bool next_line(std::istream& in, std::string& line) {
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') return true;
  }
  return false;
}

}  // namespace

std::optional<PointCloud> read_off_vertices(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !next_line(in, line) || line.find("OFF") == std::string::npos) return std::nullopt;
  // The counts may share the header's line ("OFF 8 6 0").
  std::istringstream header(line.substr(line.find("OFF") + 3));
  std::size_t vertices = 0;
  if (!(header >> vertices)) {
    if (!next_line(in, line)) return std::nullopt;
    std::istringstream counts(line);
    if (!(counts >> vertices)) return std::nullopt;
  }
  PointCloud cloud;
  cloud.points.reserve(vertices);
  for (std::size_t i = 0; i < vertices; ++i) {
    if (!next_line(in, line)) return std::nullopt;
    std::istringstream fields(line);
    Vec3 p;
    if (!(fields >> p.x >> p.y >> p.z)) return std::nullopt;
    cloud.points.push_back(p);
  }
  return cloud;
}

}  // namespace geoskel::bench
