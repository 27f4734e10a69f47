// `geoskel view INPUT SKELETON -o view.html`, and the pictures of `geoskel extract --view
// --stages`.

#include "view_command.hpp"

#include <cctype>
#include <filesystem>
#include <iostream>

#include "cli_messages.hpp"
#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "geoskel/render.hpp"
#include "geoskel/view.hpp"

namespace geoskel::cli {
namespace {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace

std::string view_unavailable_message() {
  if (view_page_available()) return {};
  return "this geoskel was built without three.js (node_modules/three was missing): run "
         "scripts/install_dependencies.sh, then rebuild";
}

CLI::App* add_view_command(CLI::App& app, ViewCommandOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "view", "Write an interactive 3D viewer page (one HTML file, works offline from disk)");
  cmd->add_option("input", options.input,
                  "Point cloud (.ply, .xyz, ...); the labels PLY of `extract --labels` colours "
                  "by its geodesic distance and level, any other cloud by the distance along "
                  "the skeleton to its nearest node")
      ->required();
  cmd->add_option("skeleton", options.skeleton, "Skeleton: .swc, .json, .ply or .obj")->required();
  cmd->add_option("-o,--output", options.output, "The page to write (.html)")->required();
  cmd->add_option("--max-points", options.max_points,
                  "Show at most this many points (an even subsample above it)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return cmd;
}

namespace {

/// The page must be .html and must not replace either input; returns the complaint, if any.
std::string check_view_output(const ViewCommandOptions& options) {
  std::string extension = std::filesystem::path(options.output).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".html" && extension != ".htm")
    return options.output + ": the page must be an .html file";
  for (const std::string* input : {&options.input, &options.skeleton}) {
    if (same_file(options.output, *input))
      return options.output + ": refusing to overwrite an input file";
  }
  return {};
}

}  // namespace

int run_view_command(const ViewCommandOptions& options) {
  if (const std::string why = check_view_output(options); !why.empty()) {
    std::cerr << "geoskel: " << why << "\n";
    return kExitUsage;
  }
  if (const std::string why = view_unavailable_message(); !why.empty()) {
    std::cerr << "geoskel: " << why << "\n";
    return kExitFailure;
  }
  LabelledCloud input;
  Skeleton skeleton;
  try {
    input = read_labelled_cloud(options.input);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.input) << "\n";
    return kExitFailure;
  }
  try {
    skeleton = read_skeleton(options.skeleton);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.skeleton) << "\n";
    return kExitFailure;
  }
  try {
    const PointValues values =
        input.has_labels ? input.values : point_values_from_skeleton(input.cloud, skeleton);
    ViewOptions view;
    view.title = file_name(options.skeleton);
    view.max_points = options.max_points;
    view.info = {{"cloud file", options.input},
                 {"skeleton file", options.skeleton},
                 {"colours", input.has_labels ? "the run's labels (geodesic distance, level)"
                                              : "from the nearest skeleton node"}};
    write_view_page(input.cloud, skeleton, values, view, options.output);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.output) << "\n";
    return kExitFailure;
  }
  return kExitSuccess;
}

bool write_extract_pictures(const std::string& input, const std::string& output,
                            const std::string& view, const std::string& stages,
                            const PointCloud& cloud, const Result& result, std::ostream& messages) {
  if (view.empty() && stages.empty()) return true;
  std::error_code ec;
  if (!view.empty() && std::filesystem::equivalent(view, input, ec) && !ec) {
    messages << "geoskel: " << view << ": refusing to overwrite the input file\n";
    return false;
  }
  const PointValues values = point_values_from_labels(result.labels);
  std::string target = view;
  try {
    if (!view.empty()) {
      ViewOptions options;
      options.title = file_name(output);
      options.info = {{"cloud file", input}, {"skeleton file", output}};
      for (auto& line : describe_run(result)) options.info.push_back(std::move(line));
      write_view_page(cloud, result.skeleton, values, options, view);
    }
    if (!stages.empty()) {
      target = stages;
      PictureOptions options;
      write_stage_pictures(cloud, result.skeleton, values, options, stages);
    }
  } catch (const Error& e) {
    // The page, if made, is only staged (extract_file's StagedWrites): dropping the staging
    // removes it, and a page already at `view` from an earlier run stays.
    messages << "geoskel: " << describe(e, target) << "\n";
    return false;
  }
  return true;
}

}  // namespace geoskel::cli
