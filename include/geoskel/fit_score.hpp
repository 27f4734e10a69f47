#pragma once

// How well a skeleton's tubes fit the cloud it came from, with no ground truth: the distance
// from every input point to the tube surface, in units of the local radius.
//
// The model is the skeleton's generalized cylinder: every edge (node -> parent) a cone frustum
// whose radius varies linearly between its end nodes, every node a ball of its radius (so
// bends and branch nodes are closed, and tips end in hemispheres, like tube_mesh). A point p's
// signed distance to edge e is d_e(p) - r_e(t), with d_e the distance from p to the axis
// segment, t the parameter of the nearest axis point and r_e(t) the radius there; its distance
// to the model is the minimum over the edges (the signed distance of the union, exact outside
// it up to the frusta's slope), divided by the radius r_e(t) of the edge that attains it.
// Negative: inside the tubes (at most 1 deep); 0: on the surface; 0.5: half a radius outside.
//
// On a well-fitted cloud the distances are the scanner noise over r. Points far from every
// tube are parts the skeleton does not explain: missed or pruned branches, leaves, stray
// points (outliers left out by extract_skeleton are scored too, and count here).
//
// Cost: a uniform grid over the frusta's bounding boxes; each point visits the edges whose
// boxes reach its cell. Near-linear in points + skeleton length, parallel over points
// (OpenMP): 0.4 s of CPU for 10^6 points on a 404-node random tree, 1.1 s on a 149-node
// cylinder (its nodes are 0.07 r apart, so ~40 edges reach every cell). The result does not
// depend on the thread count.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Summary of the per-point distances, over the points with a finite distance.
struct FitScore {
  double median_r = 0.0;  ///< median of |distance|, in local radii
  double p95_r = 0.0;     ///< 95th percentile of |distance|, in local radii
  /// Share of the points with |distance| > far_threshold_r, [0, 1]: the unexplained part.
  double far_share = 0.0;
  double far_threshold_r = 0.5;
  std::size_t point_count = 0;  ///< points summarised
};

/// Signed distance of every point of `cloud` to the tube surface of `skeleton`, in local radii
/// (see the top of this file), in input order. Nodes whose radius is not positive and finite
/// take the median of those that are. Throws Error(kBadGeometry) when the skeleton is empty,
/// has a non-finite position or no node with a usable radius. Points with a non-finite
/// coordinate get NaN.
std::vector<double> fit_distances(const PointCloud& cloud, const Skeleton& skeleton);

/// The same distances, found faster with a node near each point (PointLabels::node: the node
/// a point's section became), or -1 where none is known: the search starts from the tube
/// pieces at that node. The hint changes the speed only, not the result.
std::vector<double> fit_distances(const PointCloud& cloud, const Skeleton& skeleton,
                                  std::span<const std::int32_t> near_node);

/// Whether point `index` is in the fit sample of a cloud thinned `stride` times: about one
/// point in `stride`, picked by a hash of the index (the same points every run; every point for
/// a stride of 0 or 1).
bool in_fit_sample(std::size_t index, std::size_t stride);

/// fit_distances on a sample of `cloud` only, about max_points points (in_fit_sample with
/// stride ceil(size / max_points)), and NaN for the others; every point when max_points is 0
/// or at least the size. A summary of a quarter of a million such points estimates that of all of
/// them closely, for a fraction of the cost on a larger cloud. near_node as above (or empty).
std::vector<double> sampled_fit_distances(const PointCloud& cloud, const Skeleton& skeleton,
                                          std::span<const std::int32_t> near_node,
                                          std::size_t max_points);

/// Median, 95th percentile and share beyond `far_threshold_r` of |distances| (NaN entries are
/// skipped). With no finite entry, median and p95 are NaN and far_share 0.
FitScore summarize_fit(std::span<const double> distances, double far_threshold_r = 0.5);

/// fit_distances then summarize_fit.
FitScore fit_score(const PointCloud& cloud, const Skeleton& skeleton);

}  // namespace geoskel
