// `geoskel extract INPUT -o OUTPUT [options]`.

#include "extract_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "geoskel/read.hpp"
#include "geoskel/write.hpp"

namespace geoskel::cli {
namespace {

bool has_skeleton_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".swc" || ext == ".json" || ext == ".ply" || ext == ".obj";
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

/// The library's message with the input path in front when the error does not name a file.
std::string describe(const Error& error, const std::string& input) {
  return error.path().empty() ? input + ": " + error.what() : std::string(error.what());
}

void print_summary(const ExtractOptions& options, const PointCloud& cloud, const Result& result,
                   double seconds) {
  std::ostringstream line;
  line << "geoskel: " << options.input << ": " << cloud.size()
       << " points, n=" << result.params.neighbor_count << ", k=" << result.params.level_count
       << ", " << result.skeleton.size() << " nodes, " << count_branch_nodes(result.skeleton)
       << " branch nodes";
  if (result.components.size() > 1) line << ", " << result.components.size() << " components";
  if (result.outlier_count > 0) line << ", " << result.outlier_count << " outliers left out";
  if (result.dropped_component_count > 0) {
    line << ", " << result.dropped_component_count << " tiny components ("
         << result.dropped_component_points << " points) left out";
  }
  line.precision(3);
  line << std::fixed << ", " << seconds << " s -> " << options.output << "\n";
  std::cerr << line.str();
}

void note_components(const ExtractOptions& options, const Result& result) {
  if (result.components.size() <= 1 || options.quiet) return;
  std::cerr << "geoskel: note: " << options.input << ": the neighborhood graph has "
            << result.components.size()
            << " connected components at n=" << result.params.neighbor_count
            << "; the output has one tree per component\n";
}

}  // namespace

CLI::App* add_extract_command(CLI::App& app, ExtractOptions& options) {
  CLI::App* cmd = app.add_subcommand("extract", "Extract the skeletal curves of a point cloud");
  Params& p = options.params;
  cmd->add_option("input", options.input,
                  "Point cloud: .ply (ascii or binary) or .xyz/.txt/.csv/.pts text")
      ->required();
  cmd->add_option("-o,--output", options.output, "Skeleton file: .swc, .json, .ply or .obj")
      ->required();
  cmd->add_option("--labels", options.labels,
                  "Also write the input points with distance, level and node per point (.ply)");
  cmd->add_option("--neighbors", p.neighbor_count,
                  "n: order of the neighborhood graph; 0 = smallest n from --min-neighbors up "
                  "that connects it")
      ->capture_default_str();
  cmd->add_option("--min-neighbors", p.min_neighbor_count, "Floor for the automatic choice of n")
      ->capture_default_str();
  cmd->add_option("--max-neighbors", p.max_neighbor_count, "Cap for the automatic choice of n")
      ->capture_default_str();
  cmd->add_option("--levels", p.level_count,
                  "k: number of level sets; 0 = d_max / mean edge length (the paper's rule)")
      ->capture_default_str();
  cmd->add_option("--alpha", p.alpha, "First level at alpha * d_max")->capture_default_str();
  cmd->add_option("--beta", p.beta, "Last level at beta * d_max")->capture_default_str();
  cmd->add_option("--source", options.source,
                  "Source point: auto (farthest from the first point), an index, "
                  "lowest-x|y|z, highest-x|y|z, or x,y,z (nearest point)")
      ->capture_default_str();
  cmd->add_option("--sections", options.sections,
                  "Split of a level set: band (graph components of the band within cut-factor "
                  "edge lengths of the level), radius (crossings within cut-factor edge "
                  "lengths), shared-vertex (crossings on edges sharing a vertex) or paper "
                  "(2-NN graph cut at cut-factor x median 2nd-NN distance)")
      ->capture_default_str();
  cmd->add_option("--cut-factor", p.cut_factor, "Distance threshold of the split, times its scale")
      ->capture_default_str();
  cmd->add_option("--spur-length", p.spur_length,
                  "Prune leaf branches shorter than this many radii; 0 keeps all")
      ->capture_default_str();
  cmd->add_option("--cap-radius-ratio", p.cap_radius_ratio,
                  "Drop end nodes whose radius is below this share of their branch's (end-cap "
                  "rings); 0 keeps them")
      ->capture_default_str();
  cmd->add_flag("--no-branch-placement", options.no_branch_placement,
                "Keep branch nodes where the level set splits (the paper), instead of moving "
                "them back to where the branches meet");
  cmd->add_flag("--no-circle-fit", options.no_circle_fit,
                "Axis points are the sections' barycenters (the paper) instead of fitted circle "
                "centres");
  cmd->add_flag("--paper", options.paper,
                "The method as published: --sections paper, --min-neighbors 5, no spur "
                "pruning, no cap trimming, no branch placement (for comparison)");
  cmd->add_option("--outlier-ratio", p.outliers.local_ratio,
                  "Drop points whose k-th neighbour is this many times farther than their "
                  "neighbours'; 0 keeps every point")
      ->capture_default_str();
  cmd->add_option("--outlier-global-ratio", p.outliers.global_ratio,
                  "... or this many times farther than the cloud's median")
      ->capture_default_str();
  cmd->add_option("--max-edge-ratio", p.max_edge_ratio,
                  "Cut graph edges longer than this many n-th-neighbour distances at either end; "
                  "0 keeps the paper's graph")
      ->capture_default_str();
  cmd->add_option("--min-component-points", p.min_component_points,
                  "Leave out components smaller than this (0 = 2 (n + 1), 1 = keep all)")
      ->capture_default_str();
  cmd->add_option("--threads", p.threads, "Worker threads; 0 = all cores")->capture_default_str();
  cmd->add_flag("-q,--quiet", options.quiet, "No summary line on stderr");
  return cmd;
}

int run_extract_command(ExtractOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  try {
    options.params.source = parse_source(options.source);
    options.params.section_rule = parse_section_rule(options.sections);
    if (options.no_branch_placement) options.params.place_branch_nodes = false;
    if (options.no_circle_fit) options.params.fit_circles = false;
    if (options.paper) apply_paper_method(options.params);
    validate(options.params);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << e.what() << "\n";
    return kExitUsage;
  }
  for (const std::string* out : {&options.output, &options.labels}) {
    if (out->empty()) continue;
    if (out == &options.output && !has_skeleton_extension(*out)) {
      std::cerr << "geoskel: " << *out
                << ": unknown skeleton extension (expected .swc, .json, .ply or .obj)\n";
      return kExitUsage;
    }
    if (same_file(*out, options.input)) {
      std::cerr << "geoskel: " << *out << ": refusing to overwrite the input file\n";
      return kExitUsage;
    }
  }
  PointCloud cloud;
  Result result;
  try {
    cloud = read_point_cloud(options.input);
    result = extract_skeleton(cloud, options.params);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.input) << "\n";
    return kExitFailure;
  }
  note_components(options, result);
  try {
    write_skeleton(result, options.output);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << e.what() << "\n";
    return kExitFailure;
  }
  if (!options.labels.empty()) {
    try {
      write_labels_ply(cloud, result.labels, options.labels);
    } catch (const Error& e) {
      // Both files or neither: a run that fails leaves nothing behind.
      std::remove(options.output.c_str());
      std::cerr << "geoskel: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  if (!options.quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_summary(options, cloud, result, seconds);
  }
  return kExitSuccess;
}

}  // namespace geoskel::cli
