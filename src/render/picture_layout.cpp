// The geometry and colours shared by both picture formats.
#include "render/picture_layout.hpp"

#include <algorithm>
#include <cmath>

#include "geoskel/error.hpp"

namespace geoskel::detail {
namespace {

// Viridis, 9 stops (the same map as the viewer page).
constexpr Rgb kViridis[] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                            {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                            {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
// Levels: alternating cool colours, as on the viewer page.
constexpr Rgb kLevelColours[] = {{31, 119, 180}, {140, 200, 230}, {44, 160, 120}, {150, 110, 190},
                                 {70, 90, 160},  {120, 190, 150}, {90, 160, 210}, {190, 170, 220}};
// Sections: a categorical palette (no red, which marks branch nodes).
constexpr Rgb kSectionColours[] = {{31, 119, 180},  {255, 127, 14},  {44, 160, 44},
                                   {148, 103, 189}, {140, 86, 75},   {227, 119, 194},
                                   {127, 127, 127}, {188, 189, 34},  {23, 190, 207},
                                   {174, 199, 232}, {152, 223, 138}, {197, 176, 213}};

Rgb viridis(double t) {
  const double x = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(x));
  const double f = x - i;
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  return {mix(kViridis[i].r, kViridis[i + 1].r), mix(kViridis[i].g, kViridis[i + 1].g),
          mix(kViridis[i].b, kViridis[i + 1].b)};
}

/// Spreads consecutive node indices over the palette so that neighbouring sections differ.
std::size_t scramble(std::uint32_t node) {
  std::uint32_t h = node * 2654435761u;
  h ^= h >> 15;
  return h;
}

void check_values(const PointCloud& cloud, const PointValues* values, PointColouring colouring) {
  if (!values) throw Error(ErrorKind::kBadParams, "this colouring needs per-point values");
  const std::size_t size = colouring == PointColouring::kDistance ? values->distance.size()
                           : colouring == PointColouring::kLevel  ? values->level.size()
                                                                  : values->node.size();
  if (size != cloud.size())
    throw Error(ErrorKind::kBadParams, "point values have " + std::to_string(size) +
                                           " entries for " + std::to_string(cloud.size()) +
                                           " points");
}

}  // namespace

PictureLayout::PictureLayout(const PointCloud& cloud, const Skeleton& skeleton, int size)
    : size_(size) {
  bool any = false;
  Vec3 low;
  Vec3 high;
  auto add = [&](const Vec3& p) {
    if (!any) low = high = p;
    any = true;
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  };
  for (const Vec3& p : cloud.points) add(p);
  for (const SkeletonNode& n : skeleton.nodes) add(n.position);
  centre_ = (low + high) * 0.5;
  const double extent = std::max({high.x - low.x, high.y - low.y, high.z - low.z});
  scale_ = extent > 0.0 ? 0.9 * size / extent : 1.0;
}

std::array<double, 2> PictureLayout::project(const Vec3& p, int view) const {
  const Vec3 q = p - centre_;
  const double right = view == 1 ? q.y : q.x;
  const double up = view == 2 ? q.y : q.z;
  return {view * size_ + 0.5 * size_ + right * scale_, 0.5 * size_ - up * scale_};
}

const char* PictureLayout::view_name(int view) {
  static const char* const kNames[] = {"front (x, z)", "side (y, z)", "top (x, y)"};
  return kNames[view];
}

std::vector<Rgb> colour_points(const PointCloud& cloud, const PointValues* values,
                               PointColouring colouring) {
  std::vector<Rgb> colours(cloud.size(), kLightPoint);
  if (colouring == PointColouring::kLight) return colours;
  check_values(cloud, values, colouring);
  if (colouring == PointColouring::kDistance) {
    double low = INFINITY;
    double high = -INFINITY;
    for (const double d : values->distance)
      if (d >= 0.0) low = std::min(low, d), high = std::max(high, d);
    const double span = high > low ? high - low : 1.0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const double d = values->distance[i];
      colours[i] = d >= 0.0 ? viridis((d - low) / span) : kUnknownValue;
    }
  } else {
    // Every level coloured would be a blur of one-level-wide bands at k in the hundreds: the
    // level sets are drawn as rings instead, every m-th level with about 24 rings in all, over
    // light points (levels in alternating colours, sections in categorical colours).
    if (colouring == PointColouring::kSection) check_values(cloud, values, PointColouring::kLevel);
    std::int32_t top = 0;
    for (const std::int32_t l : values->level) top = std::max(top, l);
    const std::int32_t stride = std::max(1, (top + 24) / 24);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const std::int32_t l = values->level[i];
      if (l < 0 || l % stride != 0) continue;
      if (colouring == PointColouring::kLevel) {
        colours[i] = kLevelColours[(l / stride) % 8];
      } else if (values->node[i] >= 0) {
        colours[i] = kSectionColours[scramble(static_cast<std::uint32_t>(values->node[i])) % 12];
      }
    }
  }
  return colours;
}

std::vector<std::size_t> branch_nodes(const Skeleton& skeleton) {
  const std::vector<std::uint32_t> children = child_counts(skeleton);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::uint32_t degree = children[i] + (skeleton.nodes[i].parent >= 0 ? 1u : 0u);
    if (degree >= 3) out.push_back(i);
  }
  return out;
}

void check_picture_options(const PictureOptions& options) {
  if (options.view_size < 32 || options.view_size > 8192)
    throw Error(ErrorKind::kBadParams, "the view size must be 32 to 8192 pixels");
  if (options.max_svg_points < 1) throw Error(ErrorKind::kBadParams, "max_svg_points must be >= 1");
}

}  // namespace geoskel::detail
