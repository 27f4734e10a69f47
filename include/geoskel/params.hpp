#pragma once

#include <cstdint>
#include <string>

#include "geoskel/outliers.hpp"
#include "geoskel/vec3.hpp"

namespace geoskel {

/// How the source point x_s of each connected component is chosen (paper §3).
struct SourceSpec {
  enum class Kind {
    kAuto,        ///< the paper's heuristic: farthest point (graph distance) from the first point
    kIndex,       ///< a given input index
    kExtreme,     ///< lowest or highest coordinate along an axis (a tree's base: lowest-z)
    kCoordinate,  ///< the input point nearest to a given coordinate (a vessel inlet)
  };
  Kind kind = Kind::kAuto;
  std::uint32_t index = 0;  ///< kIndex
  int axis = 2;             ///< kExtreme: 0 = x, 1 = y, 2 = z
  bool highest = false;     ///< kExtreme: true picks the largest coordinate
  Vec3 coordinate;          ///< kCoordinate
};

/// Parses "auto", "N" (an index), "lowest-x|y|z", "highest-x|y|z" or "x,y,z".
/// Throws Error(kBadParams) on anything else.
SourceSpec parse_source(const std::string& text);
/// The inverse of parse_source, for reports: the same strings it accepts.
std::string to_string(const SourceSpec& source);

/// How a level set S_i is split into sections (paper §4).
enum class SectionRule {
  /// Components of the band of the neighborhood graph around the level: vertices within
  /// cut_factor local edge lengths (in distance) of d_i, joined by the graph's edges. The band
  /// is a strip of the surface, connected along a ring even where the cut itself is jagged.
  /// A section that is no ring is split where a band 0.75 as wide cuts it into whole rings
  /// that lie apart (two tubes closer than the band is wide, beyond a narrow crotch).
  kBand,
  /// The paper's literal rule: the 2-nearest-neighbour graph of the crossings, edges longer
  /// than cut_factor times the median second-neighbour distance removed. Kept for comparison:
  /// crossings bunch beside graph vertices, so the median measures the bunch and rings shatter.
  kPaper,
  /// Crossings closer than cut_factor times the length of the graph edge they lie on are
  /// joined: the scale is the sampling distance of the neighborhood graph, not the bunch.
  kRadius,
  /// Crossings whose graph edges share an endpoint are joined: the level set's connectivity as
  /// the neighborhood graph has it; cut_factor is not used.
  kSharedVertex,
};

/// Parses "band", "radius", "shared-vertex" or "paper"; throws Error(kBadParams) otherwise.
SectionRule parse_section_rule(const std::string& text);
std::string to_string(SectionRule rule);

/// Every parameter of extract_skeleton. The default-constructed value is the documented
/// default: the command line's --help and the JSON report read their defaults from here.
struct Params {
  /// Stray points removed before anything else (see OutlierOptions); they get no node.
  OutlierOptions outliers;
  /// Connected components with fewer points than this are left out (and counted): detached
  /// specks and clumps of stray points. 0 means 2 (n + 1); 1 keeps every component. Components
  /// sampled 4x more sparsely than the largest (stray points near only each other) are left
  /// out too, unless this is 1. The largest component is always kept.
  int min_component_points = 0;
  /// n in the paper: order of the neighborhood graph N(X, n). 0: min_neighbor_count, with the
  /// parts that graph leaves apart joined by their shortest edges among the
  /// max_neighbor_count nearest neighbours (see build_neighborhood_graph).
  int neighbor_count = 0;
  /// The automatic n. The paper's smallest n (5) connects a uniform sample
  /// but leaves its graph distance so jagged that level sets break into arcs; 10 (the paper's
  /// own value for planar scans) gives one section per ring on synthetic tubes from 3k to 300k
  /// points (see README, "Choosing n").
  int min_neighbor_count = 10;
  /// With the automatic n: n for a cloud whose twigs are lines of points, a point or two
  /// across (more than 2 % of its points see their min_neighbor_count nearest along a line, and
  /// it is no planar scan): tree scans, where those neighbours reach across to the next twig.
  /// 0 keeps min_neighbor_count everywhere, and so does a value not below it; the tree preset
  /// sets 5 (see README, "Choosing n").
  int twig_neighbor_count = 0;
  /// With the automatic n, how many nearest neighbours of each point are searched for the
  /// edges that join the graph's parts; parts farther apart than that stay apart.
  int max_neighbor_count = 24;
  /// Graph edges longer than this many times the n-th neighbour distance at either end are
  /// left out (see build_neighborhood_graph): stray points lose their links to the surface.
  /// 0 keeps the paper's graph.
  double max_edge_ratio = 3.0;
  /// Link contours: in a planar scan (a stack of parallel planes, found from the cloud) every
  /// point gets an edge to its nearest point on each neighbouring plane; elsewhere a point whose
  /// nearest neighbours all lie along one line (scan lines) gets an edge to the nearest point
  /// across that line on each side (see build_neighborhood_graph). false keeps the paper's
  /// graph.
  bool bridge_contours = true;
  /// k in the paper: number of level sets per component. 0 applies the paper's rule,
  /// d_max divided by the mean edge length of the neighborhood graph.
  int level_count = 0;
  /// alpha and beta in the paper: the levels are spread uniformly over
  /// [alpha * d_max, beta * d_max]. 0 <= alpha < beta <= 1.
  double alpha = 0.03;
  double beta = 0.97;
  /// The source point x_s of each component.
  SourceSpec source;
  /// The rule that splits a level set into sections.
  SectionRule section_rule = SectionRule::kBand;
  /// The split's distance threshold, as a multiple of its scale (see SectionRule): for the
  /// band, its half-width in local edge lengths.
  double cut_factor = 2.0;
  /// Axis points by a circle fit to each section where it is trusted, instead of the
  /// barycenter (the paper), which sits 0.64 r off the axis on a ring seen from one side; and,
  /// once the sections are linked, by cylinders fitted along the chains where neighbouring fits
  /// agree (fit_arcs_along_chains), whatever way the levels cut the tube; last, each chain node
  /// onto the circle of its tube's cross-section across the chain (center_on_cross_sections).
  bool fit_circles = true;
  /// Leaf branches shorter than this many radii of the node they hang from are pruned.
  /// 0 keeps every spur (the paper's raw output).
  double spur_length = 2.0;
  /// End nodes whose radius is below this share of their branch's radius are end-cap rings and
  /// are removed (see trim_tip_caps); 0 keeps them.
  double cap_radius_ratio = 0.85;
  /// Move branch nodes to where the branches meet (see place_branch_nodes); false keeps
  /// the paper's placement at the first level that splits.
  bool place_branch_nodes = true;
  /// Remove the leaf branches that are fronts stopped by a hole in the surface (see
  /// drop_hole_tips) and merge the arcs of rings cut by a short hole into one section (see
  /// merge_hole_arcs); false keeps both. Not applied with keep_loops, where such facing tips
  /// are where the loops close.
  bool drop_hole_tips = true;
  /// Extend each closed tip to where its medial axis ends, one radius inside the cap's pole
  /// (see extend_tips); false ends the skeleton at the last section kept.
  bool extend_tips = true;
  /// Each branch replaced by a smoothing spline resampled at this spacing (cloud units; see
  /// smooth_skeleton). 0 keeps one node per section, as the paper does.
  double smooth_spacing = 0.0;
  /// Keep the loops: where two sections of one level merge again further on (a torus, a
  /// handle, vessels that rejoin), add a loop edge across the meeting (Skeleton::loop_edges;
  /// see find_loop_edges) instead of leaving the curves cut open there. false keeps the paper's
  /// tree.
  bool keep_loops = false;
  /// Score the fit of the skeleton's tubes to the input points (see fit_score.hpp): per-point
  /// distances in PointLabels::fit_distance, the summary in Result::fit. false skips it.
  bool compute_fit = true;
  /// The fit is scored on about this many points at most: a larger cloud on a fixed sample of
  /// one point in m (m = ceil(points / limit), see sampled_fit_distances), the others'
  /// PointLabels::fit_distance NaN. On the benchmark trees (1M and 3M points) the summary of a
  /// quarter of a million points had its median within 1 % and its 95th percentile within
  /// 0.2 % of those of all the points, at a third of the cost at 1M and a seventh at 3M.
  /// 0 scores every point.
  int fit_point_limit = 250000;
  /// Worker threads; 0 uses every core. The output does not depend on it.
  int threads = 0;
};

/// Turns `params` into the method as the paper publishes it, for comparison: the literal
/// section rule, n from 5, and none of the refinements (spurs, caps, branch placement).
void apply_paper_method(Params& params);

/// Throws Error(kBadParams) naming the first parameter out of its valid range.
void validate(const Params& params);

}  // namespace geoskel
