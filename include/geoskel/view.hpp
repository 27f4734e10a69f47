#pragma once

// The interactive viewer page: one self-contained HTML file that shows a cloud and its skeleton
// in a browser, offline, opened straight from disk (no server, no network).
//
// The page carries three.js (inlined when geoskel was built, from the npm package that
// scripts/install_dependencies.sh installs) and the data as zlib-compressed, base64-encoded
// little-endian binary arrays (Float32 positions, values and radii; Int32 levels and parents),
// which the browser inflates with its own DecompressionStream. It shows the points coloured by
// distance, by level or by height (switchable), the skeleton as tubes of its radii or as lines,
// branch nodes and tips marked, orbit/pan/zoom and a reset-view button, and a panel with the
// file names, the counts and the parameters. Clouds above ViewOptions::max_points are
// subsampled for display (deterministically: an even stride over the input order) and the
// panel says how many points are shown.
//
// Inputs: coordinates in the cloud's own units; they are re-centred on the bounding box before
// the float conversion, so georeferenced coordinates keep their precision.
// Failures: Error(kBadParams) for values that do not match the cloud or a skeleton whose
// parents are not before their children; Error(kLimit) when geoskel was built without three.js
// (node_modules missing at build time: run scripts/install_dependencies.sh and rebuild);
// Error(kIo) from the writer.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "geoskel/result.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Per point, the values the picture and the page colour by.
struct PointValues {
  std::vector<double> distance;     ///< < 0 where unknown (outliers, unreachable points)
  std::vector<std::int32_t> level;  ///< < 0 where unknown
  std::vector<std::int32_t> node;   ///< skeleton node of the point (its section), < 0 if none
  std::string distance_name = "geodesic distance";
  std::string level_name = "level";
};

/// The values of an extraction run: the geodesic distance, level and node of every point.
PointValues point_values_from_labels(const PointLabels& labels);

/// For a cloud and a skeleton saved without labels: each point takes its nearest skeleton node
/// (Euclidean); its "distance" is the length along the skeleton from that node's root to the
/// node, and its "level" the node's level where the skeleton has levels (geoskel's JSON), else
/// the number of edges from the root (the level-set index of a skeleton geoskel extracted).
/// Every value is < 0 for an empty skeleton.
PointValues point_values_from_skeleton(const PointCloud& cloud, const Skeleton& skeleton);

/// A cloud read from a file, with the per-point labels where the file has them: a labels PLY
/// written by `geoskel extract --labels` (vertex properties distance, level, node).
struct LabelledCloud {
  PointCloud cloud;
  bool has_labels = false;
  PointValues values;  ///< filled when has_labels
};

/// Reads any cloud read_point_cloud reads; a .ply whose vertex element has distance, level and
/// node properties also gives its labels. A non-finite distance reads as -1 (unreachable), a
/// NaN or negative level or node as -1 (none); a level or node that is fractional or 2^31 or
/// more is refused (Error kFormat naming the vertex). Throws Error like read_point_cloud.
LabelledCloud read_labelled_cloud(const std::string& path);

/// What the page shows besides the data.
struct ViewOptions {
  std::string title = "geoskel";
  /// Lines of the panel, label and text (file names, parameters), in order.
  std::vector<std::pair<std::string, std::string>> info;
  /// Clouds with more points are shown subsampled to this many. >= 1.
  std::size_t max_points = 3'000'000;
};

/// The panel lines of an extraction run: every parameter as used, and the per-component
/// choices (n, k, d_max).
std::vector<std::pair<std::string, std::string>> describe_run(const Result& result);

/// True when this build of geoskel carries three.js, so that the page functions can work.
bool view_page_available();

/// The page as text. `values` must have one distance and one level per point (node may be
/// empty). Throws Error(kLimit) when !view_page_available(), Error(kBadParams) as above.
std::string make_view_page(const PointCloud& cloud, const Skeleton& skeleton,
                           const PointValues& values, const ViewOptions& options);

/// make_view_page written atomically to `path`.
void write_view_page(const PointCloud& cloud, const Skeleton& skeleton, const PointValues& values,
                     const ViewOptions& options, const std::string& path);

}  // namespace geoskel
