// `geoskel render INPUT SKELETON -o picture.svg|.png [--stages DIR]`.

#include "render_command.hpp"

#include <iostream>

#include "cli_messages.hpp"
#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "geoskel/render.hpp"
#include "geoskel/view.hpp"

namespace geoskel::cli {

CLI::App* add_render_command(CLI::App& app, RenderCommandOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw a cloud and its skeleton in three orthographic views (.svg or .png)");
  cmd->add_option("input", options.input,
                  "Point cloud (.ply, .xyz, ...), or the labels PLY of `extract --labels`")
      ->required();
  cmd->add_option("skeleton", options.skeleton, "Skeleton: .swc, .json, .ply or .obj")->required();
  cmd->add_option("-o,--output", options.output, "The picture: .svg or .png");
  cmd->add_option("--stages", options.stages,
                  "Also write the paper's Figure 4 for the run into this folder: distance map, "
                  "level sets, sections, linked centroids (INPUT must be a labels PLY)");
  cmd->add_option("--stages-format", options.stages_format, "svg or png")
      ->capture_default_str()
      ->check(CLI::IsMember({"svg", "png"}));
  cmd->add_option("--size", options.size, "Width and height of each view, pixels")
      ->capture_default_str()
      ->check(CLI::Range(32, 8192));
  cmd->add_option("--max-svg-points", options.max_svg_points,
                  "SVG: draw at most this many points (an even subsample above it)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return cmd;
}

int run_render_command(const RenderCommandOptions& options) {
  if (options.output.empty() && options.stages.empty()) {
    std::cerr << "geoskel: render needs -o PICTURE, --stages DIR or both\n";
    return kExitUsage;
  }
  for (const std::string* input : {&options.input, &options.skeleton}) {
    if (!options.output.empty() && same_file(options.output, *input)) {
      std::cerr << "geoskel: " << options.output << ": refusing to overwrite an input file\n";
      return kExitUsage;
    }
  }
  LabelledCloud input;
  Skeleton skeleton;
  try {
    input = read_labelled_cloud(options.input);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.input) << "\n";
    return kExitFailure;
  }
  if (!options.stages.empty() && !input.has_labels) {
    std::cerr << "geoskel: " << options.input
              << ": --stages needs per-point labels: pass the labels PLY of `geoskel extract "
                 "--labels`, or use `geoskel extract --stages`\n";
    return kExitFailure;
  }
  try {
    skeleton = read_skeleton(options.skeleton);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.skeleton) << "\n";
    return kExitFailure;
  }
  PictureOptions picture;
  picture.view_size = options.size;
  picture.max_svg_points = options.max_svg_points;
  std::string target = options.output;
  try {
    if (!options.output.empty())
      write_picture(input.cloud, skeleton, nullptr, picture, options.output);
    if (!options.stages.empty()) {
      target = options.stages;
      write_stage_pictures(input.cloud, skeleton, input.values, picture, options.stages,
                           "." + options.stages_format);
    }
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, target) << "\n";
    return kExitFailure;
  }
  return kExitSuccess;
}

}  // namespace geoskel::cli
