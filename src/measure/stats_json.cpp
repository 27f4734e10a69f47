// The measurements as one JSON object: node ids 1-based like the skeleton's own JSON, branch
// ids 0-based like the branch indices of --branches, the cylinder table and the VTK files.

#include <cmath>

#include "geoskel/stats.hpp"
#include "write/format_number.hpp"

namespace geoskel {
namespace {

/// JSON has no NaN or infinity.
void append_real(std::string& out, double value) {
  if (std::isfinite(value)) {
    detail::append_number(out, value);
  } else {
    out += "null";
  }
}

void key(std::string& out, const char* name, bool first = false) {
  if (!first) out += ',';
  out += '"';
  out += name;
  out += "\":";
}

void real_member(std::string& out, const char* name, double value, bool first = false) {
  key(out, name, first);
  append_real(out, value);
}

template <class Integer>
void integer_member(std::string& out, const char* name, Integer value, bool first = false) {
  key(out, name, first);
  detail::append_number(out, value);
}

/// A 0-based index (-1 for none) as a 1-based id (-1 for none).
std::int64_t id_of(std::int64_t index) { return index < 0 ? -1 : index + 1; }

void real_list(std::string& out, const char* name, const std::vector<double>& values) {
  key(out, name);
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    append_real(out, values[i]);
  }
  out += ']';
}

void append_branch(std::string& out, std::size_t index, const BranchStats& b) {
  out += '{';
  integer_member(out, "id", static_cast<std::int64_t>(index), true);
  integer_member(out, "parent", static_cast<std::int64_t>(b.parent));
  integer_member(out, "order", b.order);
  integer_member(out, "strahler_order", b.strahler_order);
  integer_member(out, "first_node_id", id_of(b.first_node));
  integer_member(out, "last_node_id", id_of(b.last_node));
  integer_member(out, "nodes", b.node_count);
  real_member(out, "length", b.length);
  real_member(out, "chord_length", b.chord_length);
  real_member(out, "tortuosity", b.tortuosity);
  real_member(out, "start_radius", b.start_radius);
  real_member(out, "end_radius", b.end_radius);
  real_member(out, "mean_radius", b.mean_radius);
  real_member(out, "angle_to_parent", b.angle_to_parent_deg);
  out += '}';
}

void append_branch_node(std::string& out, const BranchNodeStats& n) {
  out += '{';
  integer_member(out, "node_id", id_of(n.node), true);
  integer_member(out, "parent_branch", static_cast<std::int64_t>(n.parent_branch));
  key(out, "child_branches");
  out += '[';
  for (std::size_t i = 0; i < n.child_branches.size(); ++i) {
    if (i > 0) out += ',';
    detail::append_number(out, static_cast<std::int64_t>(n.child_branches[i]));
  }
  out += ']';
  real_list(out, "pair_angles", n.pair_angles_deg);
  real_member(out, "parent_radius", n.parent_radius);
  real_list(out, "child_radii", n.child_radii);
  real_list(out, "radius_ratios", n.radius_ratios);
  real_member(out, "murray_exponent", n.murray_exponent);
  out += '}';
}

}  // namespace

std::string stats_json(const SkeletonStats& stats) {
  std::string out = "{";
  real_member(out, "total_length", stats.total_length, true);
  integer_member(out, "branch_count", stats.branch_count);
  integer_member(out, "branch_node_count", stats.branch_node_count);
  integer_member(out, "tip_count", stats.tip_count);
  integer_member(out, "max_order", stats.max_order);
  integer_member(out, "max_strahler_order", stats.max_strahler_order);
  real_member(out, "surface_area", stats.surface_area);
  real_member(out, "volume", stats.volume);
  key(out, "branches");
  out += '[';
  for (std::size_t i = 0; i < stats.branches.size(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    append_branch(out, i, stats.branches[i]);
  }
  out += "],\n\"branch_nodes\":[";
  for (std::size_t i = 0; i < stats.branch_nodes.size(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    append_branch_node(out, stats.branch_nodes[i]);
  }
  out += "]}";
  return out;
}

}  // namespace geoskel
