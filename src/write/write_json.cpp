// Formats a skeleton as geoskel's JSON: {"nodes":[...],"edges":[[parent_id,child_id],...],
// "params":{...}}, ids from 1 as in SWC, one node or edge per line so that diffs stay readable.
// A skeleton with loop edges adds "loops":[[id,id],...] and "loop_count" after "edges".
// "params" records every parameter as used plus the per-component report; it is {} for a bare
// skeleton.
#include <cmath>

#include "geoskel/stats.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {
namespace {

// Strings here are produced by to_string(SourceSpec) and to_string(SectionRule); escaping the
// JSON specials keeps the output valid whatever those return.
void append_string(std::string& out, const std::string& text) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static const char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out += kHex[(c >> 4) & 0xf];
      out += kHex[c & 0xf];
    } else {
      out += c;
    }
  }
  out += '"';
}

template <typename Value>
void append_member(std::string& out, const char* key, Value value, bool first = false) {
  if (!first) out += ',';
  out += '"';
  out += key;
  out += "\":";
  append_number(out, value);
}

void append_params(std::string& out, const Result& report) {
  const Params& params = report.params;
  out += '{';
  append_member(out, "neighbor_count", params.neighbor_count, true);
  append_member(out, "min_neighbor_count", params.min_neighbor_count);
  append_member(out, "max_neighbor_count", params.max_neighbor_count);
  append_member(out, "level_count", params.level_count);
  append_member(out, "alpha", params.alpha);
  append_member(out, "beta", params.beta);
  out += ",\"source\":";
  append_string(out, to_string(params.source));
  out += ",\"sections\":";
  append_string(out, to_string(params.section_rule));
  append_member(out, "cut_factor", params.cut_factor);
  append_member(out, "spur_length", params.spur_length);
  append_member(out, "cap_radius_ratio", params.cap_radius_ratio);
  out +=
      params.place_branch_nodes ? ",\"place_branch_nodes\":true" : ",\"place_branch_nodes\":false";
  out += params.drop_hole_tips ? ",\"drop_hole_tips\":true" : ",\"drop_hole_tips\":false";
  out += params.extend_tips ? ",\"extend_tips\":true" : ",\"extend_tips\":false";
  out += params.fit_circles ? ",\"fit_circles\":true" : ",\"fit_circles\":false";
  append_member(out, "smooth_spacing", params.smooth_spacing);
  append_member(out, "max_edge_ratio", params.max_edge_ratio);
  out += params.bridge_contours ? ",\"bridge_contours\":true" : ",\"bridge_contours\":false";
  append_member(out, "outlier_ratio", params.outliers.local_ratio);
  append_member(out, "outlier_global_ratio", params.outliers.global_ratio);
  append_member(out, "min_component_points", params.min_component_points);
  if (params.keep_loops) out += ",\"keep_loops\":true";  // only when on: default bytes unchanged
  if (params.twig_neighbor_count > 0)                    // likewise
    append_member(out, "twig_neighbor_count", params.twig_neighbor_count);
  append_member(out, "outliers_left_out", report.outlier_count);
  append_member(out, "component_points_left_out", report.dropped_component_points);
  if (report.plane_count > 0) append_member(out, "planes", report.plane_count);  // planar scans
  if (report.join_count > 0) append_member(out, "gaps_joined", report.join_count);
  // The thread count is left out on purpose: the output bytes must not depend on it.
  out += ",\"components\":[";
  for (std::size_t c = 0; c < report.components.size(); ++c) {
    const ComponentReport& component = report.components[c];
    if (c > 0) out += ',';
    out += "\n{";
    append_member(out, "points", component.point_count, true);
    append_member(out, "source", component.source);
    append_member(out, "max_distance", component.max_distance);
    append_member(out, "level_count", component.level_count);
    append_member(out, "nodes", component.node_count);
    out += '}';
  }
  out += "],";
  append_member(out, "mean_edge_length", report.mean_edge_length, true);
  out += '}';
}

/// The tubes' fit to the cloud (fit_score.hpp), in local radii; null where not finite.
void append_fit(std::string& out, const FitScore& fit) {
  const auto real = [&out](const char* key, double value) {
    out += ",\"";
    out += key;
    out += "\":";
    if (std::isfinite(value))
      append_number(out, value);
    else
      out += "null";
  };
  out += "{\"unit\":\"r\"";
  real("median", fit.median_r);
  real("p95", fit.p95_r);
  real("far_share", fit.far_share);
  real("far_threshold", fit.far_threshold_r);
  append_member(out, "points", fit.point_count);
  out += '}';
}

}  // namespace

std::string format_json(const Skeleton& skeleton, const Result* report) {
  std::string out = "{\"nodes\":[";
  out.reserve(skeleton.size() * 96);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const SkeletonNode& node = skeleton.nodes[i];
    out += i == 0 ? "\n{" : ",\n{";
    append_member(out, "id", i + 1, true);
    append_member(out, "x", node.position.x);
    append_member(out, "y", node.position.y);
    append_member(out, "z", node.position.z);
    append_member(out, "radius", node.radius);
    append_member(out, "level", node.level);
    out += '}';
  }
  out += "],\n\"edges\":[";
  bool first = true;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent < 0) continue;
    out += first ? "\n[" : ",\n[";
    first = false;
    append_number(out, std::int64_t{parent} + 1);
    out += ',';
    append_number(out, i + 1);
    out += ']';
  }
  out += ']';
  // Loop edges are not parent links (a reader building the tree from "edges" ignores them),
  // so they get their own key, present only when there are loops.
  if (!skeleton.loop_edges.empty()) {
    out += ",\n\"loops\":[";
    for (std::size_t k = 0; k < skeleton.loop_edges.size(); ++k) {
      out += k == 0 ? "\n[" : ",\n[";
      append_number(out, std::int64_t{skeleton.loop_edges[k].first} + 1);
      out += ',';
      append_number(out, std::int64_t{skeleton.loop_edges[k].second} + 1);
      out += ']';
    }
    out += "],\n";
    append_member(out, "loop_count", skeleton.loop_edges.size(), true);
  }
  out += ",\n\"params\":";
  if (report != nullptr)
    append_params(out, *report);
  else
    out += "{}";
  // What the skeleton measures ("stats") and how well its tubes fit the cloud ("fit"), for
  // skeletons that come with their extraction report.
  if (report != nullptr && report->has_fit) {
    out += ",\n\"fit\":";
    append_fit(out, report->fit);
  }
  if (report != nullptr) {
    out += ",\n\"stats\":";
    out += stats_json(compute_stats(skeleton));
  }
  out += "}\n";
  return out;
}

}  // namespace geoskel::detail
