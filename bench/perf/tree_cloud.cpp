#include "tree_cloud.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "geoskel/write.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel::bench {
namespace {

static_assert(std::endian::native == std::endian::little, "the PLY writer assumes little endian");

std::string ply_header(std::size_t point_count, PlyScalar scalar) {
  const std::string type = scalar == PlyScalar::kFloat32 ? "float" : "double";
  return "ply\nformat binary_little_endian 1.0\ncomment geoskel benchmark tree\nelement vertex " +
         std::to_string(point_count) + "\nproperty " + type + " x\nproperty " + type +
         " y\nproperty " + type + " z\nend_header\n";
}

template <class Scalar>
void append_point(std::vector<char>& buffer, const Vec3& p) {
  const Scalar xyz[3] = {static_cast<Scalar>(p.x), static_cast<Scalar>(p.y),
                         static_cast<Scalar>(p.z)};
  const std::size_t at = buffer.size();
  buffer.resize(at + sizeof xyz);
  std::memcpy(buffer.data() + at, xyz, sizeof xyz);
}

/// Writes the vertex records in chunks, so that a 10M-point cloud needs no second copy.
template <class Scalar>
void write_body(std::ofstream& out, const PointCloud& cloud) {
  constexpr std::size_t kChunk = 65536;
  std::vector<char> buffer;
  buffer.reserve(kChunk * 3 * sizeof(Scalar));
  for (std::size_t first = 0; first < cloud.size(); first += kChunk) {
    buffer.clear();
    const std::size_t last = std::min(cloud.size(), first + kChunk);
    for (std::size_t i = first; i < last; ++i) append_point<Scalar>(buffer, cloud.points[i]);
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  }
}

}  // namespace

PointCloud make_tree_cloud(std::size_t point_count, std::uint64_t seed) {
  test::SampleOptions options;
  options.point_count = point_count;
  options.seed = seed;
  return test::sample_tube_surface(test::random_tree({}), options);
}

PointCloud make_planar_tree_cloud(std::size_t point_count, std::uint64_t seed) {
  const test::Centerline truth = test::random_tree({});
  test::SampleOptions options;
  options.point_count = point_count;
  options.seed = seed;
  options.slice_axis = {0, 1, 0};
  options.slice_spacing = test::planar_scan_spacing(truth, options, 10.0);
  return test::sample_tube_surface(truth, options);
}

void write_tree_truth(const std::string& path) {
  write_skeleton(test::to_skeleton(test::random_tree({})), path);
}

std::uint64_t write_binary_ply(const PointCloud& cloud, const std::string& path, PlyScalar scalar) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  const std::string header = ply_header(cloud.size(), scalar);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  if (scalar == PlyScalar::kFloat32) {
    write_body<float>(out, cloud);
  } else {
    write_body<double>(out, cloud);
  }
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
  const std::size_t record = scalar == PlyScalar::kFloat32 ? 12 : 24;
  return header.size() + cloud.size() * record;
}

}  // namespace geoskel::bench
