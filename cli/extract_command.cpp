// `geoskel extract INPUT -o OUTPUT [options]`.

#include "extract_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "batch_extract.hpp"
#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "geoskel/read.hpp"
#include "geoskel/write.hpp"
#include "tubes_command.hpp"
#include "view_command.hpp"

namespace geoskel::cli {
namespace {

bool has_skeleton_extension(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext.size() > 1 && is_skeleton_format(ext.substr(1));
}

/// "-" as INPUT or OUTPUT: standard input or output.
bool is_standard_stream(const std::string& path) { return path == "-"; }

/// The reader's options from --format and --columns (parse_cloud_format throws kBadParams).
ReadOptions read_options(const ExtractOptions& options) {
  ReadOptions read;
  if (!options.input_format.empty()) read.format = parse_cloud_format(options.input_format);
  read.columns = options.columns;
  return read;
}

PointCloud read_input(const ExtractOptions& options, ReadInfo& info) {
  const ReadOptions read = read_options(options);
  if (is_standard_stream(options.input)) return read_point_cloud(std::cin, read, "-", &info);
  return read_point_cloud(options.input, read, &info);
}

void note_dropped_points(const ExtractOptions& options, const ReadInfo& info,
                         std::ostream& messages) {
  if (info.dropped_invalid_points == 0 || options.quiet) return;
  messages << "geoskel: note: " << options.input << ": " << info.dropped_invalid_points
           << " points with NaN coordinates (no return) left out\n";
}

/// Removes a file the run wrote, unless it went to standard output.
void remove_written(const std::string& path) {
  if (!path.empty() && !is_standard_stream(path)) std::remove(path.c_str());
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
                   double seconds, std::ostream& messages) {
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
  if (result.has_fit) {
    // The tubes' fit to the points (fit_score.hpp), the quality figure without ground truth.
    line.precision(2);
    line << std::fixed << ", fit median " << result.fit.median_r << "r p95 " << result.fit.p95_r
         << "r";
    line.precision(1);
    line << ", " << 100.0 * result.fit.far_share << "% beyond " << result.fit.far_threshold_r
         << "r";
  }
  line.precision(3);
  line << std::fixed << ", " << seconds << " s -> " << options.output << "\n";
  messages << line.str();
}

void note_components(const ExtractOptions& options, const Result& result, std::ostream& messages) {
  if (result.components.size() <= 1 || options.quiet) return;
  messages << "geoskel: note: " << options.input << ": the neighborhood graph has "
           << result.components.size()
           << " connected components at n=" << result.params.neighbor_count
           << "; the output has one tree per component\n";
}

}  // namespace

CLI::App* add_extract_command(CLI::App& app, ExtractOptions& options) {
  CLI::App* cmd = app.add_subcommand("extract", "Extract the skeletal curves of a point cloud");
  Params& p = options.params;
  cmd->add_option("input", options.inputs,
                  "Point cloud: .ply, .xyz/.txt/.csv/.pts text, .pcd, .las, .obj/.off/.stl mesh "
                  "vertices; - reads standard input (with --format). Several files or folders "
                  "with --out-dir: a batch")
      ->required();
  cmd->add_option("-o,--output", options.output,
                  "Skeleton file: .swc, .json, .ply, .obj, .vtk, .vtp or .csv (cylinder "
                  "table); - writes standard output (with --format-out)");
  cmd->add_option("--out-dir", options.out_dir,
                  "Batch mode: one skeleton per input in this folder (created), named after the "
                  "input with --format-out's extension (default swc); one JSON line per file on "
                  "standard output, in input order");
  cmd->add_option("--jobs", options.jobs,
                  "Batch mode: files at once, --threads shared among them; 0 = automatic")
      ->capture_default_str();
  cmd->add_option("--format", options.input_format,
                  "Input format instead of the extension's: " + cloud_format_names());
  cmd->add_option("--columns", options.columns,
                  "Text input's x, y, z columns: header names (x,y,z) or 0-based indices "
                  "(0,1,2); default: the header's x, y, z, else the first three");
  cmd->add_option("--format-out", options.output_format,
                  "Skeleton format for -o - and --out-dir: " + skeleton_format_names());
  cmd->add_option("--branches", options.branches,
                  "Also write each branch as a polyline with id, parent, order, length and mean "
                  "radius (JSON)");
  cmd->add_option("--view", options.view,
                  "Also write an interactive 3D viewer page of the cloud and skeleton (.html)");
  cmd->add_option("--stages", options.stages,
                  "Also write a picture per stage into this folder (SVG): distance map, level "
                  "sets, sections, linked centroids");
  cmd->add_option("--labels", options.labels,
                  "Also write the input points with distance, level and node per point (.ply)");
  cmd->add_option("--tubes", options.tubes,
                  "Also write the tubes around the branches as a mesh (.obj, .ply or .stl)");
  cmd->add_flag("--no-fit", options.no_fit,
                "Skip the fit score (distance of every point to the tubes, in local radii)");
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
  cmd->add_option("--smooth", p.smooth_spacing,
                  "Fit each branch with a smoothing spline and resample it at this spacing "
                  "(cloud units); 0 keeps one node per section")
      ->capture_default_str();
  cmd->add_flag("--no-branch-placement", options.no_branch_placement,
                "Keep branch nodes where the level set splits (the paper), instead of moving "
                "them back to where the branches meet");
  cmd->add_flag("--no-circle-fit", options.no_circle_fit,
                "Axis points are the sections' barycenters (the paper) instead of fitted circle "
                "centres");
  cmd->add_flag("--no-contour-bridges", options.no_contour_bridges,
                "Do not link contours whose points' nearest neighbours all lie along a line "
                "(planar scans, scan lines) across their gaps");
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
  const bool batch = options.inputs.size() > 1 || !options.out_dir.empty();
  if (!batch) options.input = options.inputs.front();
  if (!batch && options.output.empty()) {
    std::cerr << "geoskel: --output is required (see geoskel --help)\n";
    return kExitUsage;
  }
  try {
    options.params.source = parse_source(options.source);
    options.params.section_rule = parse_section_rule(options.sections);
    if (options.no_branch_placement) options.params.place_branch_nodes = false;
    if (options.no_circle_fit) options.params.fit_circles = false;
    if (options.no_contour_bridges) options.params.bridge_contours = false;
    if (options.no_fit) options.params.compute_fit = false;
    if (options.paper) apply_paper_method(options.params);
    validate(options.params);
    const ReadOptions read = read_options(options);
    if (is_standard_stream(options.input) && read.format == CloudFormat::kAuto)
      throw Error(ErrorKind::kBadParams,
                  "reading standard input (-) needs --format (" + cloud_format_names() + ")");
    if (is_standard_stream(options.output) && options.output_format.empty())
      throw Error(ErrorKind::kBadParams, "writing standard output (-o -) needs --format-out (" +
                                             skeleton_format_names() + ")");
    if (!options.output_format.empty() && !is_standard_stream(options.output) && !batch)
      throw Error(ErrorKind::kBadParams,
                  "--format-out applies to -o - and --out-dir only; a file's format is its "
                  "extension");
    if (!options.output_format.empty() && !is_skeleton_format(options.output_format))
      throw Error(ErrorKind::kBadParams, "unknown skeleton format '" + options.output_format +
                                             "' (expected " + skeleton_format_names() + ")");
  } catch (const Error& e) {
    std::cerr << "geoskel: " << e.what() << "\n";
    return kExitUsage;
  }
  if (batch) return run_batch_extract(options);
  return extract_file(options, std::cerr);
}

int extract_file(const ExtractOptions& options, std::ostream& messages, FileReport* report) {
  const auto start = std::chrono::steady_clock::now();
  for (const std::string* out :
       {&options.output, &options.labels, &options.tubes, &options.branches}) {
    if (out->empty()) continue;
    if (out == &options.output && is_standard_stream(*out)) continue;
    if (out == &options.tubes && !is_tube_mesh_path(*out)) {
      messages << "geoskel: " << *out << ": unknown mesh extension (expected .obj, .ply or .stl)\n";
      return kExitUsage;
    }
    if (out == &options.output && !has_skeleton_extension(*out)) {
      messages << "geoskel: " << *out << ": unknown skeleton extension (expected "
               << skeleton_format_names() << ")\n";
      return kExitUsage;
    }
    if (same_file(*out, options.input)) {
      messages << "geoskel: " << *out << ": refusing to overwrite the input file\n";
      return kExitUsage;
    }
  }
  if (!options.view.empty() && !view_unavailable_message().empty()) {
    messages << "geoskel: " << view_unavailable_message() << "\n";
    return kExitFailure;
  }
  PointCloud cloud;
  Result result;
  ReadInfo read_info;
  try {
    cloud = read_input(options, read_info);
    note_dropped_points(options, read_info, messages);
    result = extract_skeleton(cloud, options.params);
  } catch (const Error& e) {
    messages << "geoskel: " << describe(e, options.input) << "\n";
    return kExitFailure;
  }
  note_components(options, result, messages);
  // Standard output gets the bytes last, once every file is written: it cannot be taken back.
  std::string standard_output;
  try {
    if (is_standard_stream(options.output))
      standard_output = format_skeleton(result, options.output_format);
    else
      write_skeleton(result, options.output);
  } catch (const Error& e) {
    messages << "geoskel: " << e.what() << "\n";
    return kExitFailure;
  }
  if (!options.labels.empty()) {
    try {
      write_labels_ply(cloud, result.labels, options.labels);
    } catch (const Error& e) {
      // Both files or neither: a run that fails leaves nothing behind.
      remove_written(options.output);
      messages << "geoskel: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  if (!options.tubes.empty()) {
    try {
      write_tubes(result.skeleton, TubeOptions{}, options.tubes);
    } catch (const Error& e) {
      // Every file or none.
      remove_written(options.output);
      if (!options.labels.empty()) std::remove(options.labels.c_str());
      messages << "geoskel: " << describe(e, options.tubes) << "\n";
      return kExitFailure;
    }
  }
  if (!options.branches.empty()) {
    try {
      write_branches_json(result.skeleton, options.branches);
    } catch (const Error& e) {
      for (const std::string* written : {&options.output, &options.labels, &options.tubes})
        remove_written(*written);
      messages << "geoskel: " << describe(e, options.branches) << "\n";
      return kExitFailure;
    }
  }
  if (!write_extract_pictures(options.input, options.output, options.view, options.stages, cloud,
                              result, messages)) {
    for (const std::string* written :
         {&options.output, &options.labels, &options.tubes, &options.branches})
      remove_written(*written);
    return kExitFailure;
  }
  if (is_standard_stream(options.output)) std::cout << standard_output << std::flush;
  if (!options.quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_summary(options, cloud, result, seconds, messages);
  }
  if (report != nullptr) {
    *report = {cloud.size(), result.skeleton.size(), count_branch_nodes(result.skeleton)};
  }
  return kExitSuccess;
}

}  // namespace geoskel::cli
