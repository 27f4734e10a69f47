// The one entry point: runs the stages of the method in order and gathers the result.

#include "geoskel/extract_skeleton.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <string_view>

#include "detail/median.hpp"
#include "detail/spatial_order.hpp"
#include "geoskel/error.hpp"
#include "geoskel/find_loop_edges.hpp"
#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/link_sections.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/outliers.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "geoskel/sections.hpp"
#include "geoskel/smooth_skeleton.hpp"
#include "geoskel/source.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"
#include "outliers/find_outliers_in_lists.hpp"
#include "pipeline/label_points.hpp"
#include "sections/fit_arcs_along_chains.hpp"

namespace geoskel {
namespace {

/// Sets the OpenMP thread count for the duration of one call.
class ThreadScope {
 public:
  explicit ThreadScope(int threads) : saved_(omp_get_max_threads()) {
    if (threads > 0) omp_set_num_threads(threads);
  }
  ~ThreadScope() { omp_set_num_threads(saved_); }
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

 private:
  int saved_;
};

class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& timings) : timings_(timings) {}
  void done(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    timings_.push_back({stage, std::chrono::duration<double>(now - last_).count()});
    last_ = now;
  }

 private:
  std::vector<StageTiming>& timings_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// Reports each stage as it starts, with the share of a typical run's time spent before it
/// (1M points: the neighborhood graph half of it, the fit score a fifth).
class StageProgress {
 public:
  explicit StageProgress(const ProgressCallback& callback) : callback_(callback) {}
  void starting(std::string_view stage) const {
    if (!callback_) return;
    static constexpr struct {
      std::string_view stage;
      double fraction;
    } kStarts[] = {{"neighborhood", 0.00}, {"source", 0.50}, {"geodesic", 0.53}, {"levels", 0.56},
                   {"sections", 0.65},     {"link", 0.71},   {"refine", 0.74},   {"labels", 0.75},
                   {"fit", 0.78},          {"done", 1.00}};
    for (const auto& start : kStarts) {
      if (start.stage == stage) callback_(stage, start.fraction);
    }
  }

 private:
  const ProgressCallback& callback_;
};

void check_cloud(const PointCloud& cloud) {
  if (cloud.empty()) throw Error(ErrorKind::kBadGeometry, "the point cloud is empty");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!is_finite(cloud.points[i])) {
      throw Error(ErrorKind::kBadGeometry,
                  "point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  for (const Vec3& p : cloud.points) {
    if (!(p == cloud.points.front())) return;
  }
  throw Error(ErrorKind::kBadGeometry,
              "all " + std::to_string(cloud.size()) + " points are identical");
}

/// A component too small or too flat in distance to have levels still gets one node, so no
/// part of the input is dropped: its centroid, with the median spread as radius.
SkeletonNode lone_node(const PointCloud& cloud, const GraphComponents& components,
                       std::uint32_t component) {
  SkeletonNode node;
  Vec3 sum;
  for (std::size_t v = 0; v < cloud.size(); ++v) {
    if (components.label[v] == component) sum += cloud.points[v];
  }
  node.position = sum / static_cast<double>(components.size[component]);
  std::vector<double> spread;
  for (std::size_t v = 0; v < cloud.size(); ++v) {
    if (components.label[v] == component)
      spread.push_back(distance(cloud.points[v], node.position));
  }
  node.radius = detail::median_in_place(spread);
  node.level = -1;
  node.component = component;
  return node;
}

PointCloud reordered(const PointCloud& input, const std::vector<std::uint32_t>& order) {
  PointCloud out;
  out.points.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out.points[k] = input.points[order[k]];
  return out;
}

/// A source given by input index names the same point in the reordered cloud; a point that
/// was left out is replaced by the nearest point kept.
SourceSpec source_in_order(SourceSpec spec, const PointCloud& input,
                           const std::vector<std::uint32_t>& order) {
  if (spec.kind != SourceSpec::Kind::kIndex || spec.index >= input.size()) return spec;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (order[k] == spec.index) {
      spec.index = static_cast<std::uint32_t>(k);
      return spec;
    }
  }
  spec.kind = SourceSpec::Kind::kCoordinate;
  spec.coordinate = input.points[spec.index];
  return spec;
}

template <class T>
std::vector<T> scatter(const std::vector<T>& values, const std::vector<std::uint32_t>& order,
                       std::size_t size, T left_out) {
  std::vector<T> out(size, left_out);
  // The order holds each input index once, so no two threads write the same entry.
  const auto signed_count = static_cast<std::int64_t>(order.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto k = static_cast<std::size_t>(s);
    out[order[k]] = values[k];
  }
  return out;
}

PointLabels in_input_order(const PointLabels& labels, const std::vector<std::uint32_t>& order,
                           std::size_t size) {
  PointLabels out;
  out.distance = scatter(labels.distance, order, size, -1.0);
  out.level = scatter(labels.level, order, size, std::int32_t{-1});
  out.node = scatter(labels.node, order, size, std::int32_t{-1});
  out.component = scatter(labels.component, order, size, kNoVertex);
  return out;
}

/// The points in Morton order with outliers left out, and the graph over them. The outlier
/// test and the graph share one nearest-neighbour query unless outliers were found (then the
/// graph is built again without them, so no kept point keeps a stray among its neighbours).
struct CleanGraph {
  std::vector<std::uint32_t> order;  // input index of each kept point, in Morton order
  PointCloud cloud;
  NeighborhoodGraph graph;
  GraphComponents components;  // the graph's, where building it found them; else empty
};

/// Builds clean.graph over clean.cloud from `lists`, keeping the components where building it
/// found them (see take_components).
void build_graph(CleanGraph& clean, const Params& params, detail::NearestNeighborLists lists) {
  clean.components = {};
  clean.graph = detail::build_neighborhood_graph_from(
      clean.cloud, std::move(lists), params.neighbor_count, params.min_neighbor_count,
      params.max_neighbor_count, params.max_edge_ratio, params.bridge_contours, &clean.components,
      params.twig_neighbor_count);
}

/// build_graph from a query of its own, as build_neighborhood_graph makes.
void rebuild_graph(CleanGraph& clean, const Params& params) {
  const std::size_t k =
      detail::first_query_size(clean.cloud.size(), params.neighbor_count, params.min_neighbor_count,
                               params.max_neighbor_count);
  build_graph(clean, params, detail::find_nearest_neighbors(clean.cloud, k));
}

/// The components of clean.graph: those its building found, else searched for now.
GraphComponents take_components(CleanGraph& clean) {
  if (clean.components.count() > 0) return std::move(clean.components);
  return find_connected_components(clean.graph);
}

CleanGraph clean_graph(const PointCloud& input, const Params& params, Result& result) {
  CleanGraph out;
  out.order = detail::spatial_order(input);
  out.cloud = reordered(input, out.order);
  const std::size_t k =
      std::max(detail::first_query_size(out.cloud.size(), params.neighbor_count,
                                        params.min_neighbor_count, params.max_neighbor_count),
               detail::outlier_test_size(out.cloud.size(), params.outliers));
  detail::NearestNeighborLists lists = detail::find_nearest_neighbors(out.cloud, k);
  const std::vector<bool> outlier =
      detail::find_outliers_in_lists(out.cloud, lists, params.outliers);
  std::vector<std::uint32_t> kept;
  kept.reserve(out.order.size());
  for (std::size_t i = 0; i < out.order.size(); ++i) {
    if (!outlier[i]) kept.push_back(out.order[i]);
  }
  result.outlier_count = static_cast<std::uint32_t>(out.order.size() - kept.size());
  if (result.outlier_count == 0) {
    build_graph(out, params, std::move(lists));
    return out;
  }
  if (kept.size() < 2) {
    throw Error(ErrorKind::kBadGeometry, "fewer than 2 points are left after removing outliers");
  }
  out.order = std::move(kept);
  out.cloud = reordered(input, out.order);
  rebuild_graph(out, params);
  return out;
}

/// Per component, the median over its vertices of their spacing (mean edge length): its
/// sampling distance. The vertices are grouped by component with one counting pass into a
/// flat array, not per-component vectors grown one by one.
std::vector<double> component_spacing(const std::vector<float>& vertex_scale,
                                      const GraphComponents& components) {
  std::vector<std::size_t> start(components.count() + 1, 0);
  for (std::uint32_t label : components.label) ++start[label + 1];
  for (std::size_t c = 0; c < components.count(); ++c) start[c + 1] += start[c];
  std::vector<float> grouped(start.back());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t v = 0; v < vertex_scale.size(); ++v)
    grouped[fill[components.label[v]]++] = vertex_scale[v];
  std::vector<double> spacing(components.count(), 0.0);
  for (std::size_t c = 0; c < components.count(); ++c) {
    if (start[c] == start[c + 1]) continue;
    const auto first = grouped.begin() + static_cast<std::ptrdiff_t>(start[c]);
    const auto last = grouped.begin() + static_cast<std::ptrdiff_t>(start[c + 1]);
    const auto middle = first + (last - first - 1) / 2;  // the lower middle, as median_in_place
    std::nth_element(first, middle, last);
    spacing[c] = static_cast<double>(*middle);
  }
  return spacing;
}

// A component sampled this many times more sparsely than the largest one is a clump of stray
// points that the outlier test let through because they are only near each other, not a part
// of the scanned surface.
constexpr double kSparseComponentRatio = 4.0;

/// Drops from `order` the components smaller than `min_points` or much sparser than the
/// largest (never the largest itself); returns whether any was dropped.
bool drop_stray_components(const NeighborhoodGraph& graph, const GraphComponents& components,
                           std::size_t min_points, std::vector<std::uint32_t>& order,
                           Result& result) {
  const auto largest = static_cast<std::uint32_t>(
      std::max_element(components.size.begin(), components.size.end()) - components.size.begin());
  // A planar scan's contour gaps vary with how obliquely its planes cut the surface, not with
  // its sampling: there a vertex is measured by its edges alone.
  const bool planar = graph.plane_count > 0;
  const std::vector<float> scale = planar ? vertex_mean_edge_length(graph) : vertex_spacing(graph);
  const std::vector<double> spacing = component_spacing(scale, components);
  std::vector<bool> tiny(components.count(), false);
  bool any = false;
  for (std::uint32_t c = 0; c < components.count(); ++c) {
    const bool small = components.size[c] < min_points;
    const bool sparse = spacing[c] > kSparseComponentRatio * spacing[largest];
    tiny[c] = c != largest && (small || sparse);
    if (tiny[c]) {
      any = true;
      ++result.dropped_component_count;
      result.dropped_component_points += components.size[c];
    }
  }
  // A stray clump can also hang on to the surface by an edge or two: its points are sampled
  // as sparsely as a stray component's, and are left out (as outliers) the same way. Not in a
  // planar scan: a point's edges to the next planes are as long as the planes lie apart along
  // the surface, and at 1M points that rule took 2 % of a CT stack of a tree for strays.
  std::vector<float> sorted = scale;
  const double typical = detail::upper_median_in_place(sorted);
  std::vector<std::uint32_t> kept;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool sparse_point = !planar && scale[k] > kSparseComponentRatio * typical;
    if (sparse_point && !tiny[components.label[k]]) {
      ++result.outlier_count;
      any = true;
    }
    if (!tiny[components.label[k]] && !sparse_point) kept.push_back(order[k]);
  }
  if (!any) return false;
  order = std::move(kept);
  return true;
}

/// Leaves out tiny and sparse components (see drop_stray_components), rebuilding the graph
/// without them; returns the components of the final graph.
GraphComponents leave_out_stray_components(const PointCloud& input, const Params& params,
                                           CleanGraph& clean, Result& result) {
  GraphComponents components = take_components(clean);
  const std::size_t min_points = params.min_component_points > 0
                                     ? static_cast<std::size_t>(params.min_component_points)
                                     : 2 * static_cast<std::size_t>(clean.graph.neighbor_count + 1);
  // Leaving points out changes the graph, which can leave another stray clump on its own:
  // a few rounds settle it.
  for (int round = 0;
       round < 3 && min_points > 1 &&
       drop_stray_components(clean.graph, components, min_points, clean.order, result);
       ++round) {
    clean.cloud = reordered(input, clean.order);
    rebuild_graph(clean, params);
    components = take_components(clean);
  }
  return components;
}

/// The refine stage in order; returns the map from linked nodes to final nodes.
std::vector<std::int32_t> refine(Skeleton& skeleton, const Params& params) {
  std::vector<std::int32_t> remap = prune_spurs(skeleton, params.spur_length);
  if (params.place_branch_nodes) {
    remap = compose_node_maps(remap, place_branch_nodes(skeleton));
    // Placing a branch node shortens the leaves it moves towards: a leaf measured before from a
    // late split can be a spur from the junction.
    remap = compose_node_maps(remap, prune_spurs(skeleton, params.spur_length));
  }
  if (params.cap_radius_ratio > 0.0) {
    remap = compose_node_maps(remap, trim_tip_caps(skeleton, params.cap_radius_ratio));
  }
  return compose_node_maps(remap, order_parents_first(skeleton));
}

/// The first root of every component. Points below the first level (and any whose section was
/// trimmed at the root end) belong to it.
std::vector<std::int32_t> root_per_component(const Skeleton& skeleton, std::size_t count) {
  std::vector<std::int32_t> root(count, -1);
  for (std::size_t i = skeleton.size(); i-- > 0;) {
    if (skeleton.nodes[i].parent < 0)
      root[skeleton.nodes[i].component] = static_cast<std::int32_t>(i);
  }
  return root;
}

}  // namespace

Result extract_skeleton(const PointCloud& input, const Params& params) {
  return extract_skeleton(input, params, RunOptions{});
}

Result extract_skeleton(const PointCloud& input, const Params& params, const RunOptions& run) {
  validate(params);
  check_cloud(input);
  const ThreadScope threads(params.threads);
  Result result;
  result.params = params;
  StageClock clock(result.timings);
  const StageProgress progress(run.progress);
  progress.starting("neighborhood");

  // Every stage works on the points in Morton order, where neighbours in space are neighbours
  // in memory; results are mapped back to input indices at the end. The skeleton then does
  // not depend on the order of the points in the file either.
  // Outliers are left out here, before they can short-cut any geodesic.
  CleanGraph clean = clean_graph(input, params, result);
  std::vector<std::uint32_t>& order = clean.order;
  PointCloud& cloud = clean.cloud;
  NeighborhoodGraph& graph = clean.graph;
  GraphComponents components = leave_out_stray_components(input, params, clean, result);
  result.params.neighbor_count = graph.neighbor_count;
  result.plane_count = static_cast<std::uint32_t>(graph.plane_count);
  result.join_count = static_cast<std::uint32_t>(graph.join_count);
  result.mean_edge_length = mean_edge_length(graph);
  const SourceSpec source_spec = source_in_order(params.source, input, order);
  clock.done("neighborhood");
  progress.starting("source");

  const std::vector<std::uint32_t> sources = choose_sources(cloud, graph, components, source_spec);
  clock.done("source");
  progress.starting("geodesic");
  const GeodesicField field = compute_geodesic_field(graph, sources);
  clock.done("geodesic");
  progress.starting("levels");

  const LevelSets levels =
      extract_level_sets(graph, field, components, {params.level_count, params.alpha, params.beta});
  clock.done("levels");
  progress.starting("sections");
  const Sections sections =
      split_sections(cloud, graph, components, field, levels, params.section_rule,
                     params.cut_factor, params.fit_circles);
  clock.done("sections");
  progress.starting("link");

  Skeleton skeleton = link_sections(levels, sections, field);
  // Short arcs (a branch seen from one side) are found on the linked chains, and their nodes
  // move to the arcs' centres once the topology is settled (after refine and the holes), so
  // that pruning, branch placement and the hole tests see the same skeleton as without them.
  const std::vector<detail::ArcCentre> arcs =
      params.fit_circles ? detail::fit_arcs_along_chains(cloud, levels, sections, skeleton)
                         : std::vector<detail::ArcCentre>{};
  clock.done("link");
  progress.starting("refine");

  // Components without a single level get a lone node at the end of the list.
  const std::size_t section_count = skeleton.size();
  for (std::uint32_t c = 0; c < components.count(); ++c) {
    if (levels.component_first_level[c] == levels.component_first_level[c + 1]) {
      skeleton.nodes.push_back(lone_node(cloud, components, c));
    }
  }
  const std::vector<std::int32_t> remap = refine(skeleton, params);
  clock.done("refine");
  progress.starting("labels");

  const std::vector<std::int32_t> section_node(
      remap.begin(), remap.begin() + static_cast<std::ptrdiff_t>(section_count));
  const std::vector<std::int32_t> component_node = root_per_component(skeleton, components.count());
  PointLabels labels =
      detail::label_points(field, components, levels, sections, section_node, component_node);
  // Every change to the nodes after labelling carries the point labels and the linked nodes'
  // map along.
  std::vector<std::int32_t> linked_to_final = remap;
  auto relabel = [&labels, &linked_to_final](const std::vector<std::int32_t>& map) {
    for (std::int32_t& node : labels.node) {
      if (node >= 0) node = map[static_cast<std::size_t>(node)];
    }
    linked_to_final = compose_node_maps(linked_to_final, map);
  };
  // With --keep-loops the facing tips are where loops close, and the loops are kept instead.
  if (params.drop_hole_tips && !params.keep_loops) {
    relabel(merge_hole_arcs(skeleton, cloud, graph, labels.node, labels.level));
    relabel(drop_hole_tips(skeleton, graph, labels.node));
  }
  if (!arcs.empty()) {
    const std::vector<bool> moved =
        detail::move_nodes_to_arc_centres(arcs, linked_to_final, skeleton);
    // The branch nodes were placed from lines through the barycenters; on the chains' axes
    // their lines meet where the tubes do (one-sided rows: mean 0.32 -> 0.23 r on tree d4 s2).
    if (params.place_branch_nodes) reposition_branch_nodes(skeleton, moved);
  }
  // Last, on the final positions: the tips' points are those of their nodes, caps included.
  if (params.extend_tips) relabel(extend_tips(skeleton, cloud, labels.node));
  // Then each chain node onto its tube's cross-section across the chain, now that the chains
  // give the tubes' directions.
  if (params.fit_circles) center_on_cross_sections(skeleton, cloud, labels.node);
  // Smoothing comes last, on the nodes' final positions: before the arc centres it kept the
  // barycenters of tubes seen from one side (tree d4 s2 one-sided with --smooth: 0.54 r).
  if (params.smooth_spacing > 0.0) relabel(smooth_skeleton(skeleton, params.smooth_spacing));
  clock.done("labels");
  // After refine, so that pruning, branch placement and smoothing only ever see a tree.
  if (params.keep_loops) {
    skeleton.loop_edges = find_loop_edges(skeleton, graph, labels.node);
    clock.done("loops");
  }
  result.labels = in_input_order(labels, order, input.size());

  // The tubes' fit to every input point: the quality figure that needs no ground truth. A
  // skeleton without a single positive radius has no tubes to fit.
  const bool has_tubes = std::any_of(skeleton.nodes.begin(), skeleton.nodes.end(),
                                     [](const SkeletonNode& node) { return node.radius > 0.0; });
  if (params.compute_fit && has_tubes) {
    progress.starting("fit");
    result.labels.fit_distance = sampled_fit_distances(
        input, skeleton, result.labels.node, static_cast<std::size_t>(params.fit_point_limit));
    result.fit = summarize_fit(result.labels.fit_distance);
    result.has_fit = true;
    clock.done("fit");
  }

  result.components.resize(components.count());
  int largest_levels = 0;
  std::uint32_t largest_size = 0;
  for (std::uint32_t c = 0; c < components.count(); ++c) {
    ComponentReport& report = result.components[c];
    report.point_count = components.size[c];
    report.source = order[sources[c]];
    report.level_count =
        static_cast<int>(levels.component_first_level[c + 1] - levels.component_first_level[c]);
    if (report.point_count > largest_size) {
      largest_size = report.point_count;
      largest_levels = report.level_count;
    }
  }
  for (std::size_t v = 0; v < cloud.size(); ++v) {
    ComponentReport& report = result.components[components.label[v]];
    report.max_distance = std::max(report.max_distance, field.distance[v]);
  }
  for (const SkeletonNode& node : skeleton.nodes) ++result.components[node.component].node_count;
  result.params.level_count = largest_levels;
  result.skeleton = std::move(skeleton);
  progress.starting("done");
  return result;
}

}  // namespace geoskel
