// The picture as SVG: each view a group, points as round-capped zero-length path segments (one
// path per colour, which keeps a 20,000-point picture near 300 kB), the skeleton as one path,
// branch nodes as circles.
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "geoskel/render.hpp"
#include "render/picture_layout.hpp"
#include "view/page_payload.hpp"

namespace geoskel {
namespace {

using detail::PictureLayout;
using detail::Rgb;

/// A coordinate to 0.1 pixel, in the C locale.
void append_coordinate(std::string& out, double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, 1).ptr;
  out.append(text, end);
}

std::string hex(Rgb c) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out = "#";
  for (const std::uint8_t v : {c.r, c.g, c.b}) {
    out += kDigits[v >> 4];
    out += kDigits[v & 15];
  }
  return out;
}

void append_move(std::string& d, const std::array<double, 2>& at) {
  d += 'M';
  append_coordinate(d, at[0]);
  d += ' ';
  append_coordinate(d, at[1]);
}

void append_points(std::string& out, const PointCloud& cloud, const std::vector<Rgb>& colours,
                   const PictureLayout& layout, int view, std::size_t max_points) {
  const std::size_t shown = std::min(cloud.size(), max_points);
  // Dots on whole pixels, each (colour, pixel) once: a dense cloud costs at most one dot per
  // pixel. Paths by colour, in a fixed order, so the bytes depend only on the inputs.
  std::map<std::tuple<int, int, int>, std::string> paths;
  std::set<std::tuple<int, int, int, long, long>> drawn;
  for (std::size_t j = 0; j < shown; ++j) {
    const std::size_t i = shown == cloud.size() ? j : j * cloud.size() / shown;
    const auto at = layout.project(cloud.points[i], view);
    const long x = std::lround(at[0]);
    const long y = std::lround(at[1]);
    const Rgb c = colours[i];
    if (!drawn.insert({c.r, c.g, c.b, x, y}).second) continue;
    std::string& d = paths[{c.r, c.g, c.b}];
    d += 'M';
    d += std::to_string(x);
    d += ' ';
    d += std::to_string(y);
    d += "h0";
  }
  // Light points first, then the coloured ones larger (as in the PNG).
  const double width = std::max(1.5, layout.view_size() / 250.0);
  for (const bool light : {true, false}) {
    for (const auto& [key, d] : paths) {
      const Rgb c{static_cast<std::uint8_t>(std::get<0>(key)),
                  static_cast<std::uint8_t>(std::get<1>(key)),
                  static_cast<std::uint8_t>(std::get<2>(key))};
      if ((c == detail::kLightPoint) != light) continue;
      out += "<path class=\"points\" stroke=\"" + hex(c) + "\" stroke-width=\"";
      append_coordinate(out, light ? width : width + 1.0);
      out += "\" stroke-linecap=\"round\" d=\"" + d + "\"/>\n";
    }
  }
}

void append_skeleton(std::string& out, const Skeleton& skeleton, const PictureLayout& layout,
                     int view, const PictureOptions& options) {
  const double width = std::max(1.5, layout.view_size() / 220.0);
  if (options.draw_edges) {
    std::string d;
    for (std::size_t i = 0; i < skeleton.size(); ++i) {
      const std::int32_t p = skeleton.nodes[i].parent;
      if (p < 0 || static_cast<std::size_t>(p) >= skeleton.size()) continue;
      append_move(d, layout.project(skeleton.nodes[static_cast<std::size_t>(p)].position, view));
      const auto b = layout.project(skeleton.nodes[i].position, view);
      d += 'L';
      append_coordinate(d, b[0]);
      d += ' ';
      append_coordinate(d, b[1]);
    }
    if (!d.empty()) {
      out += "<path class=\"skeleton\" fill=\"none\" stroke=\"" + hex(detail::kSkeletonColour) +
             "\" stroke-width=\"";
      append_coordinate(out, width);
      out += "\" stroke-linejoin=\"round\" stroke-linecap=\"round\" d=\"" + d + "\"/>\n";
    }
  }
  if (options.draw_nodes) {
    std::string d;
    for (const SkeletonNode& n : skeleton.nodes) {
      append_move(d, layout.project(n.position, view));
      d += "h0";
    }
    out += "<path class=\"nodes\" stroke=\"" + hex(detail::kSkeletonColour) + "\" stroke-width=\"";
    append_coordinate(out, 2.2 * width);
    out += "\" stroke-linecap=\"round\" d=\"" + d + "\"/>\n";
  }
  if (options.mark_branches) {
    for (const std::size_t b : detail::branch_nodes(skeleton)) {
      const auto at = layout.project(skeleton.nodes[b].position, view);
      out += "<circle class=\"branch\" fill=\"" + hex(detail::kBranchColour) + "\" cx=\"";
      append_coordinate(out, at[0]);
      out += "\" cy=\"";
      append_coordinate(out, at[1]);
      out += "\" r=\"";
      append_coordinate(out, 2.5 * width);
      out += "\"/>\n";
    }
  }
}

}  // namespace

std::string render_svg(const PointCloud& cloud, const Skeleton& skeleton, const PointValues* values,
                       const PictureOptions& options) {
  detail::check_picture_options(options);
  const PictureLayout layout(cloud, skeleton, options.view_size);
  const std::vector<Rgb> colours = detail::colour_points(cloud, values, options.colouring);
  const int size = options.view_size;
  const int caption_height = options.caption.empty() ? 0 : 24;
  const int height = size + caption_height;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(layout.width()) +
         "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
         std::to_string(layout.width()) + " " + std::to_string(height) + "\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  for (int view = 0; view < 3; ++view) {
    out += "<g class=\"view\" id=\"view-" + std::to_string(view) + "\">\n";
    out += "<text x=\"" + std::to_string(view * size + 6) +
           "\" y=\"16\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#555\">" +
           PictureLayout::view_name(view) + "</text>\n";
    append_points(out, cloud, colours, layout, view, options.max_svg_points);
    append_skeleton(out, skeleton, layout, view, options);
    if (view > 0)
      out += "<line x1=\"" + std::to_string(view * size) + "\" y1=\"0\" x2=\"" +
             std::to_string(view * size) + "\" y2=\"" + std::to_string(size) +
             "\" stroke=\"#ddd\"/>\n";
    out += "</g>\n";
  }
  if (!options.caption.empty())
    out += "<text x=\"6\" y=\"" + std::to_string(size + 16) +
           "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#333\">" +
           detail::html_escape(options.caption) + "</text>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace geoskel
