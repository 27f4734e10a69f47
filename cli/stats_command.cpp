// `geoskel stats SKELETON [--json]`.

#include "stats_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_messages.hpp"
#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "geoskel/stats.hpp"

namespace geoskel::cli {
namespace {

/// A number in a fixed-width column, "-" where it is undefined.
std::string cell(double value, int width, int decimals) {
  char text[64];
  if (std::isfinite(value)) {
    std::snprintf(text, sizeof text, "%*.*f", width, decimals, value);
  } else {
    std::snprintf(text, sizeof text, "%*s", width, "-");
  }
  return text;
}

std::string cell(long long value, int width) {
  char text[32];
  std::snprintf(text, sizeof text, "%*lld", width, value);
  return text;
}

std::string joined(const std::vector<double>& values, int decimals) {
  std::string out;
  for (const double v : values) {
    if (!out.empty()) out += ' ';
    out += cell(v, 0, decimals);
  }
  return out;
}

std::string as_text(const std::string& path, const Skeleton& skeleton, const SkeletonStats& s) {
  std::string out = "skeleton           " + path + " (" + std::to_string(skeleton.size()) +
                    " nodes; lengths, radii, areas and volumes in its units, angles in degrees)\n";
  out += "total length       " + cell(s.total_length, 0, 4) + "\n";
  out += "branches           " + std::to_string(s.branch_count) + "\n";
  out += "branch nodes       " + std::to_string(s.branch_node_count) + "\n";
  out += "tips               " + std::to_string(s.tip_count) + "\n";
  out += "max order          " + std::to_string(s.max_order) + " (Strahler " +
         std::to_string(s.max_strahler_order) + ")\n";
  out += "surface area       " + cell(s.surface_area, 0, 4) + " (frusta, no caps)\n";
  out += "volume             " + cell(s.volume, 0, 4) + " (frusta, overlaps at joints included)\n";
  out +=
      "\nbranch parent order strahler nodes     length      chord tortuosity  r_start    r_end"
      "   r_mean angle\n";
  for (std::size_t i = 0; i < s.branches.size(); ++i) {
    const BranchStats& b = s.branches[i];
    out += cell(static_cast<long long>(i), 6) + " " + cell(static_cast<long long>(b.parent), 6) +
           " " + cell(static_cast<long long>(b.order), 5) + " " +
           cell(static_cast<long long>(b.strahler_order), 8) + " " +
           cell(static_cast<long long>(b.node_count), 5) + " " + cell(b.length, 10, 4) + " " +
           cell(b.chord_length, 10, 4) + " " + cell(b.tortuosity, 10, 4) + " " +
           cell(b.start_radius, 8, 4) + " " + cell(b.end_radius, 8, 4) + " " +
           cell(b.mean_radius, 8, 4) + " " + cell(b.angle_to_parent_deg, 5, 1) + "\n";
  }
  if (!s.branch_nodes.empty()) {
    out +=
        "\nnode   parent children  angles between branches (parent first)  r_parent  "
        "r_children  murray\n";
  }
  for (const BranchNodeStats& n : s.branch_nodes) {
    std::string children;
    for (const std::uint32_t c : n.child_branches) {
      if (!children.empty()) children += ',';
      children += std::to_string(c);
    }
    out += cell(static_cast<long long>(n.node) + 1, 6) + " " +
           cell(static_cast<long long>(n.parent_branch), 6) + " " + children + "  " +
           joined(n.pair_angles_deg, 1) + "  " + cell(n.parent_radius, 0, 4) + "  " +
           joined(n.child_radii, 4) + "  " + cell(n.murray_exponent, 0, 2) + "\n";
  }
  return out;
}

}  // namespace

CLI::App* add_stats_command(CLI::App& app, StatsOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "stats", "Measure a skeleton: length, branches, orders, radii, angles, area and volume");
  cmd->add_option("skeleton", options.skeleton, "Skeleton: .swc, .json, .ply or .obj")->required();
  cmd->add_flag("--json", options.json, "One JSON object on stdout instead of the tables");
  return cmd;
}

int run_stats_command(const StatsOptions& options) {
  Skeleton skeleton;
  try {
    skeleton = read_skeleton(options.skeleton);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.skeleton) << "\n";
    return kExitFailure;
  }
  const SkeletonStats stats = compute_stats(skeleton);
  std::cout << (options.json ? stats_json(stats) + "\n"
                             : as_text(options.skeleton, skeleton, stats));
  return kExitSuccess;
}

}  // namespace geoskel::cli
