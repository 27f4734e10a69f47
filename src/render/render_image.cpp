// The picture as pixels: a small software rasteriser (square dots for points, discs stamped
// along each edge for the skeleton) into an RGB buffer. Not cairo: dots and round strokes are
// all it draws, and a drawing library would be a second graphics stack for three views. No text:
// the views are in a fixed order (front, side, top), as the SVG's captions say.
#include <algorithm>
#include <cmath>

#include "geoskel/render.hpp"
#include "render/picture_layout.hpp"

namespace geoskel {
namespace {

using detail::PictureLayout;
using detail::Rgb;

class Canvas {
 public:
  Canvas(RgbImage& image, int view, int view_size)
      : image_(image), low_(view * view_size), high_((view + 1) * view_size) {}

  /// Fills the pixels within `radius` of (x, y), clipped to this view.
  void disc(double x, double y, double radius, Rgb colour) {
    const int x0 = std::max(low_, static_cast<int>(std::floor(x - radius)));
    const int x1 = std::min(high_ - 1, static_cast<int>(std::ceil(x + radius)));
    const int y0 = std::max(0, static_cast<int>(std::floor(y - radius)));
    const int y1 = std::min(image_.height - 1, static_cast<int>(std::ceil(y + radius)));
    const double r2 = radius * radius;
    for (int py = y0; py <= y1; ++py)
      for (int px = x0; px <= x1; ++px) {
        const double dx = px + 0.5 - x;
        const double dy = py + 0.5 - y;
        if (dx * dx + dy * dy <= r2) set(px, py, colour);
      }
  }

  /// A square dot of `size` pixels centred on (x, y).
  void dot(double x, double y, int size, Rgb colour) {
    const int x0 = static_cast<int>(std::floor(x - 0.5 * size + 0.5));
    const int y0 = static_cast<int>(std::floor(y - 0.5 * size + 0.5));
    for (int py = std::max(0, y0); py < std::min(image_.height, y0 + size); ++py)
      for (int px = std::max(low_, x0); px < std::min(high_, x0 + size); ++px) set(px, py, colour);
  }

  /// A thick segment: discs every half pixel from a to b.
  void segment(const std::array<double, 2>& a, const std::array<double, 2>& b, double radius,
               Rgb colour) {
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * length)));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      disc(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), radius, colour);
    }
  }

 private:
  void set(int x, int y, Rgb c) {
    std::uint8_t* p = &image_.rgb[3 * (static_cast<std::size_t>(y) * image_.width + x)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }

  RgbImage& image_;
  int low_;
  int high_;
};

void draw_view(RgbImage& image, const PointCloud& cloud, const std::vector<Rgb>& colours,
               const Skeleton& skeleton, const PictureLayout& layout, int view,
               const PictureOptions& options) {
  Canvas canvas(image, view, layout.view_size());
  // Light points first, then the coloured ones a pixel larger, so that highlighted level sets
  // stay visible through the rest of the cloud.
  const int dot = std::max(1, layout.view_size() / 300);
  for (const bool light : {true, false}) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if ((colours[i] == detail::kLightPoint) != light) continue;
      const auto at = layout.project(cloud.points[i], view);
      canvas.dot(at[0], at[1], light ? dot : dot + 1, colours[i]);
    }
  }
  const double radius = std::max(1.0, layout.view_size() / 400.0);
  if (options.draw_edges) {
    for (std::size_t i = 0; i < skeleton.size(); ++i) {
      const std::int32_t p = skeleton.nodes[i].parent;
      if (p < 0 || static_cast<std::size_t>(p) >= skeleton.size()) continue;
      canvas.segment(layout.project(skeleton.nodes[static_cast<std::size_t>(p)].position, view),
                     layout.project(skeleton.nodes[i].position, view), radius,
                     detail::kSkeletonColour);
    }
  }
  if (options.draw_nodes) {
    for (const SkeletonNode& n : skeleton.nodes) {
      const auto at = layout.project(n.position, view);
      canvas.disc(at[0], at[1], 1.5 * radius, detail::kSkeletonColour);
    }
  }
  if (options.mark_branches) {
    for (const std::size_t b : detail::branch_nodes(skeleton)) {
      const auto at = layout.project(skeleton.nodes[b].position, view);
      canvas.disc(at[0], at[1], 3.5 * radius, detail::kBranchColour);
    }
  }
}

}  // namespace

RgbImage render_image(const PointCloud& cloud, const Skeleton& skeleton, const PointValues* values,
                      const PictureOptions& options) {
  detail::check_picture_options(options);
  const PictureLayout layout(cloud, skeleton, options.view_size);
  const std::vector<Rgb> colours = detail::colour_points(cloud, values, options.colouring);
  RgbImage image;
  image.width = layout.width();
  image.height = options.view_size;
  image.rgb.assign(3 * static_cast<std::size_t>(image.width) * image.height, 255);
  for (int view = 0; view < 3; ++view)
    draw_view(image, cloud, colours, skeleton, layout, view, options);
  return image;
}

}  // namespace geoskel
