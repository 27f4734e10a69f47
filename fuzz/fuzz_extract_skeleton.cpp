// Fuzz target: the whole pipeline, extract_skeleton, on a small cloud and parameters decoded
// from the bytes. The first 12 bytes choose the parameters, each within its documented range
// (out-of-range values are validate()'s business, tested elsewhere); the rest are points,
// either raw float32 triples (NaN, infinity, 1e38 and denormals included) or int16 triples on a
// grid (duplicates, collinear and coplanar runs, tiny clusters), at most kMaxPoints of them.
#include <algorithm>
#include <cstring>

#include "fuzz_target.hpp"
#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"

namespace {

constexpr std::size_t kParamBytes = 12;
constexpr std::size_t kMaxPoints = 3000;

double unit(std::uint8_t byte) { return byte / 255.0; }

geoskel::Params decode_params(const std::uint8_t* b, std::size_t point_count) {
  geoskel::Params p;
  p.threads = 1;
  p.neighbor_count = b[0] % 4 == 0 ? 0 : 2 + b[0] % 30;
  p.level_count = b[1] % 3 == 0 ? 0 : 1 + b[1] % 80;
  p.alpha = 0.3 * unit(b[2]);
  p.beta = 0.7 + 0.3 * unit(b[3]);
  p.section_rule = static_cast<geoskel::SectionRule>(b[4] % 4);
  p.cut_factor = 0.25 + 4.0 * unit(b[5]);
  p.fit_circles = (b[6] & 1) != 0;
  p.place_branch_nodes = (b[6] & 2) != 0;
  p.bridge_contours = (b[6] & 4) != 0;
  p.compute_fit = (b[6] & 8) != 0;
  p.drop_hole_tips = (b[6] & 32) != 0;
  p.extend_tips = (b[6] & 64) != 0;
  p.twig_neighbor_count = (b[6] & 128) != 0 ? 2 + b[7] % 8 : 0;
  p.max_edge_ratio = (b[6] & 16) != 0 ? 0.0 : 1.5 + 3.0 * unit(b[7]);
  p.spur_length = 4.0 * unit(b[8]);
  p.cap_radius_ratio = unit(b[9]);
  p.smooth_spacing = b[10] < 192 ? 0.0 : 0.05 + unit(b[10]);
  switch (b[11] % 4) {
    case 0:
      break;  // the paper's heuristic
    case 1:
      p.source.kind = geoskel::SourceSpec::Kind::kExtreme;
      p.source.axis = b[11] / 4 % 3;
      p.source.highest = (b[11] & 128) != 0;
      break;
    case 2:
      p.source.kind = geoskel::SourceSpec::Kind::kIndex;
      p.source.index =
          static_cast<std::uint32_t>(b[11] / 4 % std::max<std::size_t>(point_count, 1));
      break;
    default:
      p.source.kind = geoskel::SourceSpec::Kind::kCoordinate;
      p.source.coordinate = {unit(b[11]), 0.0, -unit(b[11])};
  }
  return p;
}

geoskel::PointCloud decode_points(const std::uint8_t* data, std::size_t size, bool raw_floats) {
  geoskel::PointCloud cloud;
  const std::size_t stride = raw_floats ? 12 : 6;
  const std::size_t count = std::min(size / stride, kMaxPoints);
  cloud.points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* at = data + i * stride;
    double xyz[3];
    for (int c = 0; c < 3; ++c) {
      if (raw_floats) {
        float value;
        std::memcpy(&value, at + 4 * c, 4);
        xyz[c] = value;
      } else {
        std::int16_t value;
        std::memcpy(&value, at + 2 * c, 2);
        xyz[c] = value / 100.0;
      }
    }
    cloud.points.push_back({xyz[0], xyz[1], xyz[2]});
  }
  return cloud;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < kParamBytes + 1) return 0;
  const bool raw_floats = (data[kParamBytes] & 1) != 0;
  const geoskel::PointCloud cloud =
      decode_points(data + kParamBytes + 1, size - kParamBytes - 1, raw_floats);
  try {
    const geoskel::Result result =
        geoskel::extract_skeleton(cloud, decode_params(data, cloud.size()));
    geoskel::fuzz::check_skeleton(result.skeleton);
  } catch (const geoskel::Error&) {
    // Too few points, non-finite coordinates, degenerate geometry: refused, as documented.
  }
  return 0;
}
