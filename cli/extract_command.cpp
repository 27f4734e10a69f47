// `geoskel extract INPUT -o OUTPUT [options]`.

#include "extract_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "batch_extract.hpp"
#include "cli_messages.hpp"
#include "exit_codes.hpp"
#include "geoskel/downsample.hpp"
#include "geoskel/error.hpp"
#include "geoskel/estimate_memory.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "geoskel/header_point_count.hpp"
#include "geoskel/presets.hpp"
#include "geoskel/read.hpp"
#include "geoskel/staged_writes.hpp"
#include "geoskel/write.hpp"
#include "memory_limits.hpp"
#include "progress_line.hpp"
#include "reuse_freed_memory.hpp"
#include "tubes_command.hpp"
#include "view_command.hpp"

namespace geoskel::cli {
namespace {

// Heap faulted in before a run, per point: about the smallest peak measured (the benchmark
// tree at n = 10, 325 bytes a point at 1M points), so that most of the run's pages are faulted
// in beforehand, from all threads and in huge pages, instead of one by one as the stages first
// touch them. Interleaved at 1M points (2 threads): 240 bytes 1.92 s and 325 MB peak, 320
// bytes 1.80 s and 334 MB, 360 bytes 1.85 s and 373 MB. Never more than the run's estimated
// peak (prefault_bytes), which --max-memory has already allowed.
constexpr std::size_t kPrefaultBytesPerPoint = 320;

std::size_t prefault_bytes(std::size_t points, const Params& params) {
  const std::uint64_t estimate = estimate_peak_bytes(points, params);
  return static_cast<std::size_t>(
      std::min<std::uint64_t>(std::uint64_t{points} * kPrefaultBytesPerPoint, estimate));
}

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

/// A note on the run: on `messages` unless quiet, and in the report either way, so that batch
/// mode, which is quiet, still gives it (in the file's JSON line).
void note(const ExtractOptions& options, const std::string& text, std::ostream& messages,
          FileReport* report) {
  if (!options.quiet) messages << "geoskel: note: " << options.input << ": " << text << "\n";
  if (report != nullptr) report->notes.push_back(text);
}

void note_dropped_points(const ExtractOptions& options, const ReadInfo& info,
                         std::ostream& messages, FileReport* report) {
  if (info.dropped_invalid_points == 0) return;
  note(options,
       std::to_string(info.dropped_invalid_points) +
           " points with NaN coordinates (no return) left out",
       messages, report);
}

/// The first output path named twice among the run's outputs (as the same file, whether it
/// exists yet or not), empty when they are all different: the second write would replace the
/// first without a word.
std::string output_named_twice(const std::vector<const std::string*>& outputs) {
  std::vector<std::filesystem::path> seen;
  for (const std::string* out : outputs) {
    if (out->empty() || is_standard_stream(*out)) continue;
    std::error_code ec;
    std::filesystem::path normal = std::filesystem::weakly_canonical(*out, ec);
    if (ec) normal = std::filesystem::absolute(*out).lexically_normal();
    if (std::find(seen.begin(), seen.end(), normal) != seen.end()) return *out;
    seen.push_back(std::move(normal));
  }
  return {};
}

/// An output folder (--stages) this run creates, removed again, if still empty, when the run
/// fails: a failed run leaves nothing behind.
class FolderOfTheRun {
 public:
  explicit FolderOfTheRun(const std::string& path) {
    std::error_code ec;
    if (!path.empty() && !std::filesystem::exists(path, ec) && !ec) path_ = path;
  }
  FolderOfTheRun(const FolderOfTheRun&) = delete;
  FolderOfTheRun& operator=(const FolderOfTheRun&) = delete;
  ~FolderOfTheRun() {
    std::error_code ec;
    if (!path_.empty() && !kept_) std::filesystem::remove(path_, ec);  // only if empty
  }
  void keep() { kept_ = true; }

 private:
  std::string path_;
  bool kept_ = false;
};

std::uint64_t max_memory_of(const ExtractOptions& options) {
  return options.max_memory.empty() ? default_max_memory() : parse_byte_size(options.max_memory);
}

/// The limits checked on the count a PLY or LAS header declares, before the file is read (a
/// voxel sample's size is not known before, so then only after). The heap is faulted in then
/// too, so that the reader's buffers land on mapped pages as well.
void check_limits_of_header(const ExtractOptions& options) {
  if (is_standard_stream(options.input) || options.voxel > 0.0) return;
  const std::optional<std::uint64_t> count =
      header_point_count(options.input, read_options(options));
  if (count) {
    check_limits(options.input, static_cast<std::size_t>(*count), options.params,
                 options.max_points, max_memory_of(options));
    prefault_heap(prefault_bytes(static_cast<std::size_t>(*count), options.params),
                  options.params.threads);
  }
}

/// The cloud the pipeline runs on: the input, or its voxel sample.
struct RunCloud {
  bool downsampled = false;
  VoxelSample sample;
};

/// A source given by input index names a point the sample may have dropped: it becomes that
/// point's position (the nearest kept point is then the source).
Params params_for_sample(const ExtractOptions& options, const PointCloud& cloud) {
  Params params = options.params;
  if (params.source.kind == SourceSpec::Kind::kIndex && params.source.index < cloud.size()) {
    params.source.kind = SourceSpec::Kind::kCoordinate;
    params.source.coordinate = cloud.points[params.source.index];
  }
  return params;
}

/// Downsampling, the limits and the pipeline, with the progress line; labels per input point.
Result extract_with_limits(const ExtractOptions& options, const PointCloud& cloud,
                           std::ostream& messages, FileReport* report) {
  const std::uint64_t max_memory = max_memory_of(options);
  RunCloud run_cloud;
  if (options.voxel > 0.0) {
    run_cloud.downsampled = true;
    run_cloud.sample = voxel_downsample(cloud, options.voxel);
    std::ostringstream text;
    text << "--voxel " << options.voxel << " kept " << run_cloud.sample.cloud.size() << " of "
         << cloud.size() << " points";
    note(options, text.str(), messages, report);
  }
  const PointCloud& points = run_cloud.downsampled ? run_cloud.sample.cloud : cloud;
  const Params params = run_cloud.downsampled ? params_for_sample(options, cloud) : options.params;
  // The reader has allocated the points by now (its buffer is gone); the pipeline, which
  // needs ten to thirty times as much, has not.
  check_limits(options.input, points.size(), params, options.max_points, max_memory);
  prefault_heap(prefault_bytes(points.size(), params), params.threads);
  ProgressLine progress(options.input, options.progress && !options.quiet);
  RunOptions run;
  run.progress = [&progress](std::string_view stage, double fraction) {
    progress.update(stage, fraction);
  };
  Result result = extract_skeleton(points, params, run);
  progress.finish();
  if (run_cloud.downsampled) result.labels = labels_for_input(result.labels, run_cloud.sample);
  return result;
}

void print_summary(const ExtractOptions& options, const PointCloud& cloud, const Result& result,
                   double seconds, std::ostream& messages) {
  std::ostringstream line;
  line << "geoskel: " << options.input << ": " << cloud.size()
       << " points, n=" << result.params.neighbor_count << ", k=" << result.params.level_count
       << ", " << result.skeleton.size() << " nodes, " << count_branch_nodes(result.skeleton)
       << " branch nodes";
  if (result.params.keep_loops) line << ", " << count_loops(result.skeleton) << " loops";
  if (result.plane_count > 0) line << ", a planar scan of " << result.plane_count << " planes";
  if (result.join_count > 0) {
    line << ", " << result.join_count << (result.join_count == 1 ? " gap" : " gaps") << " joined";
  }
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

void note_components(const ExtractOptions& options, const Result& result, std::ostream& messages,
                     FileReport* report) {
  if (result.components.size() <= 1) return;
  note(options,
       "the neighborhood graph has " + std::to_string(result.components.size()) +
           " connected components at n=" + std::to_string(result.params.neighbor_count) +
           "; the output has one tree per component",
       messages, report);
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
  cmd->add_option("--fit-points", options.fit_points,
                  "Score the fit on about this many points at most, a fixed sample of the input; "
                  "0 = every point [default: " +
                      std::to_string(Params{}.fit_point_limit) + ", every point with --labels]");
  cmd->add_option("--neighbors", p.neighbor_count,
                  "n: order of the neighborhood graph; 0 = --min-neighbors, and the parts that "
                  "graph leaves apart joined by their shortest edge among the --max-neighbors "
                  "nearest")
      ->capture_default_str();
  cmd->add_option("--min-neighbors", p.min_neighbor_count, "The automatic n")
      ->capture_default_str();
  cmd->add_option(
         "--twig-neighbors", p.twig_neighbor_count,
         "With the automatic n: n for a cloud whose twigs are lines of points (over 2 % "
         "of its points see their --min-neighbors nearest along a line; no planar "
         "scan), where those reach across to the next twig; 0 = off; only a smaller n takes effect "
         "(--preset tree: 5)")
      ->capture_default_str();
  cmd->add_option("--max-neighbors", p.max_neighbor_count,
                  "With the automatic n: how many nearest neighbours are searched for the edges "
                  "that join its graph's parts")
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
                  "edge lengths of the level; one that straddles two tubes is split along a "
                  "thinner band's rings), radius (crossings within cut-factor edge "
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
                "them to where the branches meet");
  cmd->add_flag("--keep-hole-tips", options.keep_hole_tips,
                "Keep the short leaf branches whose end touches the surface farther along the "
                "tree (fronts that split around a hole and stopped where they met again) and "
                "the arcs of rings cut by a hole, which are removed or merged by default");
  cmd->add_flag("--no-tip-extension", options.no_tip_extension,
                "End each tip at its last section kept, instead of extending a closed tip to "
                "where its axis ends (one radius inside the cap's pole)");
  cmd->add_flag("--no-circle-fit", options.no_circle_fit,
                "Axis points are the sections' barycenters (the paper) instead of the centres of "
                "fitted circles and cylinders and of the tubes' cross-sections across the chains");
  cmd->add_flag("--no-contour-bridges", options.no_contour_bridges,
                "Do not link the planes of a planar scan (CT contours) to each other, nor "
                "contours whose points' nearest neighbours all lie along a line (scan lines)");
  cmd->add_flag("--keep-loops", p.keep_loops,
                "Where branches merge again (a torus, vessels that rejoin), add a loop edge "
                "instead of cutting the curve open; the summary counts the loops");
  auto* paper = cmd->add_flag("--paper", options.paper,
                              "The method as published: --sections paper, --min-neighbors 5, no "
                              "spur pruning, no cap trimming, no branch placement (for "
                              "comparison)");
  // Applied while the command line is parsed, before the other options are stored: whatever
  // the user gives explicitly, in any position, overrides what the preset chose.
  std::string preset_help = "Settings for a kind of data, before the other options:";
  for (const std::string& name : preset_names()) {
    preset_help += " " + name + " = " + describe_preset(parse_preset(name)) + ";";
  }
  preset_help.back() = '.';
  cmd->add_option_function<std::string>(
         "--preset",
         [&options](const std::string& name) {
           apply_preset(options.params, parse_preset(name));
           options.source = to_string(options.params.source);
           options.sections = to_string(options.params.section_rule);
         },
         preset_help)
      ->check(CLI::IsMember(preset_names()))
      ->trigger_on_parse()
      ->excludes(paper);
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
  cmd->add_option("--max-memory", options.max_memory,
                  "Refuse a cloud whose estimated peak memory exceeds this (500M, 4G, bytes; "
                  "K, M, G, T = 2^10 ...); default: 80 % of the physical memory");
  cmd->add_option("--max-points", options.max_points,
                  "Refuse a cloud of more points than this (after --voxel); 0 = no limit")
      ->capture_default_str();
  cmd->add_option("--voxel", options.voxel,
                  "Downsample first: of each occupied voxel of this edge (cloud units) keep the "
                  "point nearest its centroid; every input point still gets its voxel's node; "
                  "0 = off")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", options.quiet, "No summary line or progress on stderr");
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
    if (options.keep_hole_tips) options.params.drop_hole_tips = false;
    if (options.no_tip_extension) options.params.extend_tips = false;
    if (options.no_circle_fit) options.params.fit_circles = false;
    if (options.no_contour_bridges) options.params.bridge_contours = false;
    if (options.no_fit) options.params.compute_fit = false;
    // Each labelled point carries its fit distance, so --labels scores them all.
    if (options.fit_points) {
      options.params.fit_point_limit = *options.fit_points;
    } else if (!options.labels.empty()) {
      options.params.fit_point_limit = 0;
    }
    if (options.paper) apply_paper_method(options.params);
    validate(options.params);
    if (!options.max_memory.empty()) parse_byte_size(options.max_memory);
    if (!(options.voxel >= 0.0) || !std::isfinite(options.voxel))
      throw Error(ErrorKind::kBadParams, "--voxel must be a positive size (0 for none)");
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
       {&options.output, &options.labels, &options.tubes, &options.branches, &options.view}) {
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
  if (const std::string twice = output_named_twice(
          {&options.output, &options.labels, &options.tubes, &options.branches, &options.view});
      !twice.empty()) {
    messages << "geoskel: " << twice << ": named by two outputs of this run\n";
    return kExitUsage;
  }
  if (!options.view.empty() && !view_unavailable_message().empty()) {
    messages << "geoskel: " << view_unavailable_message() << "\n";
    return kExitFailure;
  }
  PointCloud cloud;
  Result result;
  ReadInfo read_info;
  try {
    check_limits_of_header(options);
    cloud = read_input(options, read_info);
    note_dropped_points(options, read_info, messages, report);
    result = extract_with_limits(options, cloud, messages, report);
  } catch (const Error& e) {
    messages << "geoskel: " << describe(e, options.input) << "\n";
    return kExitFailure;
  }
  note_components(options, result, messages, report);
  // Every output is made in its temporary file first and put in place only once all of them
  // are made: a run that fails (or is interrupted) leaves the files it would have replaced as
  // they were, and no new one (staged_writes.hpp).
  // The folder first, so that it goes after the staged pictures in it are removed.
  FolderOfTheRun stages_folder(options.stages);
  StagedWrites staged;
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
      messages << "geoskel: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  if (!options.tubes.empty()) {
    try {
      write_tubes(result.skeleton, TubeOptions{}, options.tubes);
    } catch (const Error& e) {
      messages << "geoskel: " << describe(e, options.tubes) << "\n";
      return kExitFailure;
    }
  }
  if (!options.branches.empty()) {
    try {
      write_branches_json(result.skeleton, options.branches);
    } catch (const Error& e) {
      messages << "geoskel: " << describe(e, options.branches) << "\n";
      return kExitFailure;
    }
  }
  if (!write_extract_pictures(options.input, options.output, options.view, options.stages, cloud,
                              result, messages))
    return kExitFailure;
  try {
    staged.commit();
  } catch (const Error& e) {
    messages << "geoskel: " << e.what() << "\n";
    return kExitFailure;
  }
  stages_folder.keep();
  if (is_standard_stream(options.output)) std::cout << standard_output << std::flush;
  if (!options.quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_summary(options, cloud, result, seconds, messages);
  }
  if (report != nullptr) {
    report->points = cloud.size();
    report->nodes = result.skeleton.size();
    report->branch_nodes = count_branch_nodes(result.skeleton);
    report->loops = count_loops(result.skeleton);
  }
  return kExitSuccess;
}

}  // namespace geoskel::cli
