// Reads the triangle corners of an STL mesh, ascii ("solid ... facet ... vertex x y z ...") or
// binary (80-byte header, triangle count, 50 bytes a triangle), as a point cloud. A corner is
// shared by about six triangles and STL repeats it in each: every distinct position is kept
// once, in order of first appearance, compared exactly (after -0 becomes +0), so that a closed
// mesh gives each of its vertices once and no near-duplicate points are merged.
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>

#include "geoskel/error.hpp"
#include "read/binary_scalar.hpp"
#include "read/cloud_readers.hpp"
#include "read/mesh_text.hpp"

namespace geoskel::detail {
namespace {

constexpr std::size_t kBinaryHeader = 84;
constexpr std::size_t kTriangleBytes = 50;

struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    std::size_t seed = 0;
    for (double value : {p.x, p.y, p.z}) {
      std::uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      seed ^= std::hash<std::uint64_t>{}(bits) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
    }
    return seed;
  }
};

class DistinctPoints {
 public:
  explicit DistinctPoints(std::size_t expected) { seen_.reserve(expected); }

  void add(Vec3 p) {
    p = {p.x + 0.0, p.y + 0.0, p.z + 0.0};  // -0 + 0 is +0
    if (seen_.emplace(p, cloud.points.size()).second) cloud.points.push_back(p);
  }

  PointCloud cloud;

 private:
  std::unordered_map<Vec3, std::size_t, PositionHash> seen_;
};

PointCloud parse_binary_stl(std::string_view data, const std::string& path) {
  const std::uint64_t triangles = load_little_endian<std::uint32_t>(data.data() + 80);
  if (triangles * kTriangleBytes != data.size() - kBinaryHeader)
    throw Error(ErrorKind::kFormat,
                "binary STL claims " + std::to_string(triangles) + " triangles (" +
                    std::to_string(kBinaryHeader + triangles * kTriangleBytes) +
                    " bytes) but the file has " + std::to_string(data.size()) + " bytes",
                path);
  DistinctPoints points(static_cast<std::size_t>(triangles) / 2 + 3);
  const char* triangle = data.data() + kBinaryHeader;
  for (std::uint64_t t = 0; t < triangles; ++t, triangle += kTriangleBytes) {
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const char* xyz = triangle + 12 + 12 * corner;  // after the normal
      const Vec3 p{load_little_endian<float>(xyz), load_little_endian<float>(xyz + 4),
                   load_little_endian<float>(xyz + 8)};
      if (!is_finite(p))
        throw Error(ErrorKind::kBadGeometry,
                    "triangle " + std::to_string(t) + " has a non-finite corner", path);
      points.add(p);
    }
  }
  return std::move(points.cloud);
}

PointCloud parse_ascii_stl(std::string_view data, const std::string& path) {
  DistinctPoints points(data.size() / 200);
  LineScanner lines(data);
  std::string_view line;
  std::size_t corners = 0;
  while (lines.next(line)) {
    std::string_view rest = trim(line);
    if (next_word(rest) != "vertex") continue;
    double xyz[3];
    parse_vertex_numbers(rest, xyz, 3, path, lines.line_number());
    points.add({xyz[0], xyz[1], xyz[2]});
    ++corners;
  }
  if (corners % 3 != 0)
    throw Error(ErrorKind::kFormat,
                std::to_string(corners) + " vertex lines do not make whole triangles", path);
  return std::move(points.cloud);
}

// An ascii STL starts with "solid", but so do some binary ones (their 80-byte header is free
// text): a file whose size matches its binary triangle count is binary whatever it starts with.
bool looks_binary(std::string_view data) {
  if (data.size() < kBinaryHeader) return false;
  const std::uint64_t triangles = load_little_endian<std::uint32_t>(data.data() + 80);
  if (triangles * kTriangleBytes == data.size() - kBinaryHeader) return true;
  std::string_view start = data.substr(0, 80);
  while (!start.empty() && is_blank(start.front())) start.remove_prefix(1);
  return !start.starts_with("solid");
}

}  // namespace

PointCloud parse_stl_cloud(std::string_view data, const std::string& path) {
  if (looks_binary(data)) return parse_binary_stl(data, path);
  std::string_view start = data.substr(0, 80);
  while (!start.empty() && is_blank(start.front())) start.remove_prefix(1);
  if (!start.starts_with("solid"))
    throw Error(ErrorKind::kFormat,
                "not an STL file (shorter than a binary header and no 'solid' keyword)", path);
  return parse_ascii_stl(data, path);
}

}  // namespace geoskel::detail
