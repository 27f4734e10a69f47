#pragma once

// Static pictures of a cloud and its skeleton, for reports and papers: three orthographic views
// side by side (front: x right, z up; side: y right, z up; top: x right, y up), one scale for
// all three, the points light (or coloured by a value), the skeleton dark with its branch nodes
// marked in red. As SVG (text, written here; points subsampled evenly above
// PictureOptions::max_svg_points so the file stays small) or as PNG (a small software
// rasteriser into an RGB buffer, encoded with zlib; every point drawn, no text).
//
// The stage pictures are the paper's Figure 4 for the user's own data: the distance map (points
// coloured by geodesic distance), the level sets, their sections (points coloured by level, by
// section, with the section centroids) and the linked centroids (the skeleton over the points).
//
// Units: coordinates in the cloud's units; picture sizes in pixels. Output bytes depend only on
// the inputs. Failures: Error(kBadParams) for values that do not match the cloud, an unknown
// picture extension or a view size out of range; Error(kIo) from the writers.

#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"
#include "geoskel/view.hpp"

namespace geoskel {

/// How the points are coloured.
enum class PointColouring {
  kLight,     ///< one light grey, under a dark skeleton
  kDistance,  ///< PointValues::distance, viridis from its minimum to its maximum
  kLevel,     ///< PointValues::level: every m-th level set (about 24 in all) as a ring of
              ///< points in alternating colours, the other points light
  kSection,   ///< the same rings coloured by PointValues::node (the section of the point)
};

struct PictureOptions {
  int view_size = 400;  ///< width and height of each of the three views, pixels; 32 to 8192
  std::size_t max_svg_points = 20'000;  ///< SVG only: points drawn at most (even stride)
  PointColouring colouring = PointColouring::kLight;
  bool draw_edges = true;     ///< the skeleton's edges (the linked centroids)
  bool draw_nodes = false;    ///< every node as a dot (the centroids, unlinked)
  bool mark_branches = true;  ///< branch nodes as red discs
  std::string caption;        ///< SVG only: a line of text under the views
};

/// An 8-bit RGB image, rows top to bottom.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 * width * height
};

/// The picture as SVG text. `values` may be null when options.colouring is kLight.
std::string render_svg(const PointCloud& cloud, const Skeleton& skeleton, const PointValues* values,
                       const PictureOptions& options);

/// The picture as an image (three views of view_size pixels, side by side).
RgbImage render_image(const PointCloud& cloud, const Skeleton& skeleton, const PointValues* values,
                      const PictureOptions& options);

/// A PNG file's bytes (8-bit RGB, zlib-compressed).
std::string encode_png(const RgbImage& image);

/// render_svg or render_image + encode_png by the extension of `path` (.svg, .png), written
/// atomically.
void write_picture(const PointCloud& cloud, const Skeleton& skeleton, const PointValues* values,
                   const PictureOptions& options, const std::string& path);

/// The four stage pictures into `directory` (created if missing), as `extension` (".svg" or
/// ".png"): 1-distance-map, 2-level-sets, 3-sections, 4-linked-centroids. Returns their paths.
std::vector<std::string> write_stage_pictures(const PointCloud& cloud, const Skeleton& skeleton,
                                              const PointValues& values,
                                              const PictureOptions& options,
                                              const std::string& directory,
                                              const std::string& extension = ".svg");

}  // namespace geoskel
