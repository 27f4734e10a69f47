// Writes the input points with their per-point labels as a binary little-endian PLY, for
// viewers that colour a cloud by a property (the paper's Figures 4 and 6).
#include <bit>
#include <cstring>
#include <limits>
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/version.hpp"
#include "geoskel/write.hpp"

namespace geoskel {
namespace {

// Record layout: x y z distance as float64, level node component as int32, fit_distance as
// float32 (NaN when the fit was not computed).
constexpr std::size_t kRecordSize = 4 * 8 + 3 * 4 + 4;

template <typename Bits>
Bits to_little_endian(Bits bits) {
  if constexpr (std::endian::native == std::endian::little) {
    return bits;
  } else {
    Bits swapped = 0;
    for (std::size_t i = 0; i < sizeof(Bits); ++i) {
      swapped = static_cast<Bits>((swapped << 8) | (bits & 0xff));
      bits = static_cast<Bits>(bits >> 8);
    }
    return swapped;
  }
}

char* put(char* out, double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  bits = to_little_endian(bits);
  std::memcpy(out, &bits, sizeof bits);
  return out + sizeof bits;
}

char* put(char* out, float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  bits = to_little_endian(bits);
  std::memcpy(out, &bits, sizeof bits);
  return out + sizeof bits;
}

char* put(char* out, std::int32_t value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  bits = to_little_endian(bits);
  std::memcpy(out, &bits, sizeof bits);
  return out + sizeof bits;
}

void check_sizes(const PointCloud& cloud, const PointLabels& labels, const std::string& path) {
  const auto check = [&](std::size_t size, const char* what) {
    if (size != cloud.size())
      throw Error(ErrorKind::kBadParams,
                  "labels have " + std::to_string(size) + " " + what + " values for " +
                      std::to_string(cloud.size()) + " points",
                  path);
  };
  check(labels.distance.size(), "distance");
  check(labels.level.size(), "level");
  check(labels.node.size(), "node");
  check(labels.component.size(), "component");
  if (!labels.fit_distance.empty()) check(labels.fit_distance.size(), "fit_distance");
}

}  // namespace

void write_labels_ply(const PointCloud& cloud, const PointLabels& labels, const std::string& path) {
  check_sizes(cloud, labels, path);
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment geoskel ";
  out += kVersion;
  out += " point labels\nelement vertex " + std::to_string(cloud.size()) +
         "\nproperty double x\nproperty double y\nproperty double z\nproperty double distance\n"
         "property int level\nproperty int node\nproperty int component\n"
         "property float fit_distance\nend_header\n";
  const std::size_t header_size = out.size();
  out.resize(header_size + cloud.size() * kRecordSize);
  char* cursor = out.data() + header_size;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3& p = cloud.points[i];
    cursor = put(cursor, p.x);
    cursor = put(cursor, p.y);
    cursor = put(cursor, p.z);
    cursor = put(cursor, labels.distance[i]);
    cursor = put(cursor, labels.level[i]);
    cursor = put(cursor, labels.node[i]);
    cursor = put(cursor, static_cast<std::int32_t>(labels.component[i]));
    cursor = put(cursor, labels.fit_distance.empty() ? std::numeric_limits<float>::quiet_NaN()
                                                     : static_cast<float>(labels.fit_distance[i]));
  }
  write_file_atomically(path, out);
}

}  // namespace geoskel
