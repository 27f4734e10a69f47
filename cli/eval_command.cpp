// `geoskel eval SKELETON REFERENCE [--json] [--radius R]`.

#include "eval_command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/evaluate.hpp"
#include "geoskel/read.hpp"
#include "json_text.hpp"

namespace geoskel::cli {
namespace {

/// Shortest text that reads back as the same double; JSON has no infinity or NaN: null.
std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

std::string scale_name(const EvalOptions& options, const SkeletonScore& score) {
  if (options.radius > 0.0) return "given radius";
  return score.in_reference_radii ? "reference radii" : "cloud units";
}

std::string as_json(const EvalOptions& options, const SkeletonScore& s) {
  std::ostringstream out;
  out << "{\"skeleton\": " << json_string(options.skeleton)
      << ", \"reference\": " << json_string(options.reference)
      << ", \"unit\": " << (s.in_reference_radii ? "\"r\"" : "\"cloud\"")
      << ", \"scale\": " << json_string(scale_name(options, s))
      << ", \"mean_distance\": " << json_number(s.mean_distance_r)
      << ", \"p95_distance\": " << json_number(s.p95_distance_r)
      << ", \"max_distance\": " << json_number(s.max_distance_r)
      << ", \"coverage\": " << json_number(s.coverage)
      << ", \"spurious_share\": " << json_number(s.spurious_share)
      << ", \"branch_nodes\": " << s.branch_nodes
      << ", \"reference_branch_nodes\": " << s.truth_branch_nodes
      << ", \"endpoints\": " << s.endpoints << ", \"reference_endpoints\": " << s.truth_endpoints
      << ", \"branch_position_error\": " << json_number(s.branch_position_error_r)
      << ", \"radius_error\": " << json_number(s.radius_error) << "}\n";
  return out.str();
}

std::string as_text(const EvalOptions& options, const Skeleton& skeleton, const Skeleton& reference,
                    const SkeletonScore& s) {
  const char* unit = s.in_reference_radii ? " r" : " (cloud units)";
  std::ostringstream out;
  out << "skeleton           " << options.skeleton << " (" << skeleton.size() << " nodes)\n"
      << "reference          " << options.reference << " (" << reference.size() << " nodes)\n"
      << "scale              " << scale_name(options, s) << "\n";
  out.precision(3);
  out << std::fixed << "mean distance      " << s.mean_distance_r << unit << "\n"
      << "p95 distance       " << s.p95_distance_r << unit << "\n"
      << "max distance       " << s.max_distance_r << unit << "\n"
      << "coverage           " << 100.0 * s.coverage << " %  (reference within 1 r)\n"
      << "spurious length    " << 100.0 * s.spurious_share << " %  (skeleton beyond 1.5 r)\n"
      << "branch nodes       " << s.branch_nodes << " (reference " << s.truth_branch_nodes << ")\n"
      << "endpoints          " << s.endpoints << " (reference " << s.truth_endpoints << ")\n"
      << "branch-node error  " << s.branch_position_error_r << unit << "\n"
      << "radius error       ";
  if (std::isnan(s.radius_error)) {
    out << "n/a (the reference has no radii)\n";
  } else {
    out << 100.0 * s.radius_error << " %\n";
  }
  return out.str();
}

/// Reads one skeleton; on failure prints the one stderr line naming the file.
bool read_or_report(const std::string& path, Skeleton& skeleton) {
  try {
    skeleton = read_skeleton(path);
    return true;
  } catch (const Error& e) {
    std::cerr << "geoskel: " << (e.path().empty() ? path + ": " + e.what() : e.what()) << "\n";
    return false;
  }
}

}  // namespace

CLI::App* add_eval_command(CLI::App& app, EvalOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "eval", "Score a skeleton against a reference skeleton: distances in the reference's radii");
  cmd->add_option("skeleton", options.skeleton, "Skeleton to score: .swc, .json, .ply or .obj")
      ->required();
  cmd->add_option("reference", options.reference,
                  "Reference (truth) skeleton: .swc, .json, .ply or .obj; its node radii are the "
                  "local radius r")
      ->required();
  cmd->add_option("--radius", options.radius,
                  "Local radius r of the reference in cloud units, for references without radii "
                  "(OBJ polylines); 0 uses the reference's own, or cloud units where it has none")
      ->capture_default_str();
  cmd->add_flag("--json", options.json, "One JSON object on stdout instead of the readable block");
  return cmd;
}

int run_eval_command(const EvalOptions& options) {
  if (!(options.radius >= 0.0) || !std::isfinite(options.radius)) {
    std::cerr << "geoskel: --radius must be a finite number >= 0\n";
    return kExitUsage;
  }
  Skeleton skeleton;
  Skeleton reference;
  if (!read_or_report(options.skeleton, skeleton)) return kExitFailure;
  if (!read_or_report(options.reference, reference)) return kExitFailure;
  SkeletonScore score;
  try {
    ScoreOptions score_options;
    score_options.reference_radius = options.radius;
    score = score_skeleton(skeleton, reference, score_options);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << options.reference << ": " << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << (options.json ? as_json(options, score)
                             : as_text(options, skeleton, reference, score));
  return kExitSuccess;
}

}  // namespace geoskel::cli
