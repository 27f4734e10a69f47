#pragma once

// `geoskel view INPUT SKELETON -o view.html`: the interactive viewer page of a cloud and its
// skeleton; and the pictures `geoskel extract --view FILE --stages DIR` writes after a run.

#include <cstddef>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "geoskel/point_cloud.hpp"
#include "geoskel/result.hpp"

namespace geoskel::cli {

struct ViewCommandOptions {
  std::string input;  ///< a cloud, or the labels PLY of `extract --labels` (colours from it)
  std::string skeleton;
  std::string output;
  std::size_t max_points = 3'000'000;
};

/// Declares the subcommand and its options on `app`, bound to `options`.
CLI::App* add_view_command(CLI::App& app, ViewCommandOptions& options);

/// Runs it; returns the exit status. Prints one line on stderr on failure.
int run_view_command(const ViewCommandOptions& options);

/// After `geoskel extract`: the viewer page at `view` and the stage pictures under `stages`
/// (either may be empty). Returns false after writing the one error line to `messages`. Meant
/// to run under the caller's StagedWrites, which removes a page made before a failure.
bool write_extract_pictures(const std::string& input, const std::string& output,
                            const std::string& view, const std::string& stages,
                            const PointCloud& cloud, const Result& result, std::ostream& messages);

/// The message for `--view` when this build has no three.js; empty when it has.
std::string view_unavailable_message();

}  // namespace geoskel::cli
