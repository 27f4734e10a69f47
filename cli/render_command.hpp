#pragma once

// `geoskel render INPUT SKELETON -o picture.svg|.png [--stages DIR]`: static pictures of a cloud
// and its skeleton, three orthographic views side by side; with --stages, the paper's Figure 4
// for the run (INPUT must then be the labels PLY of `geoskel extract --labels`).

#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

namespace geoskel::cli {

struct RenderCommandOptions {
  std::string input;
  std::string skeleton;
  std::string output;
  std::string stages;
  std::string stages_format = "svg";
  int size = 400;
  std::size_t max_svg_points = 20'000;
};

/// Declares the subcommand and its options on `app`, bound to `options`.
CLI::App* add_render_command(CLI::App& app, RenderCommandOptions& options);

/// Runs it; returns the exit status. Prints one line on stderr on failure.
int run_render_command(const RenderCommandOptions& options);

}  // namespace geoskel::cli
