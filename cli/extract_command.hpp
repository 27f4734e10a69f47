#pragma once

// `geoskel extract`: read a cloud, extract its skeleton, write it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "geoskel/params.hpp"

namespace geoskel::cli {

struct ExtractOptions {
  std::vector<std::string> inputs;  ///< as given: one file, or several files and folders (batch)
  std::string input;                ///< the one file being run
  std::string out_dir;              ///< --out-dir: batch mode's output folder
  int jobs = 0;                     ///< --jobs: files at once in batch mode, 0 = automatic
  std::string output;
  std::string labels;
  std::string tubes;          ///< tube mesh path (.obj, .ply, .stl), empty for none
  std::string input_format;   ///< --format: the input's format, needed for "-" (stdin)
  std::string columns;        ///< --columns: text input's x, y, z columns (names or indices)
  std::string output_format;  ///< --format-out: the skeleton format for "-o -" (stdout)
  std::string branches;       ///< --branches: per-branch polylines JSON path, empty for none
  std::string view;           ///< --view: viewer page (.html), empty for none
  std::string stages;         ///< --stages: folder for the stage pictures, empty for none
  bool no_fit = false;
  std::optional<int> fit_points;  ///< --fit-points; unset: the default, all with --labels
  std::string source = to_string(Params{}.source);
  std::string sections = to_string(Params{}.section_rule);
  bool quiet = false;
  bool paper = false;
  bool no_branch_placement = false;
  bool keep_hole_tips = false;
  bool no_tip_extension = false;
  bool no_circle_fit = false;
  bool no_contour_bridges = false;
  std::string max_memory;        ///< --max-memory: "4G", "500M", bytes; empty: 80 % of the RAM
  std::uint64_t max_points = 0;  ///< --max-points: 0 for no limit
  double voxel = 0.0;            ///< --voxel: downsampling voxel edge, 0 for none
  bool progress = true;          ///< the progress line on a terminal (batch mode: never)
  Params params;
};

/// Declares the subcommand and its options on `app`, bound to `options`.
CLI::App* add_extract_command(CLI::App& app, ExtractOptions& options);

/// Runs it; returns the exit status. Prints one line on stderr on failure.
int run_extract_command(ExtractOptions& options);

/// What one file gave, for batch mode's report.
struct FileReport {
  std::size_t points = 0;
  std::size_t nodes = 0;
  std::size_t branch_nodes = 0;
  std::size_t loops = 0;  ///< loop edges (count_loops); 0 unless --keep-loops
  /// The run's notes ("3 points with NaN coordinates (no return) left out"), without the
  /// "geoskel: note: INPUT: " of stderr; kept whether or not the run is quiet, or succeeds.
  std::vector<std::string> notes;
};

/// The work of one file, shared by single and batch mode: reads options.input, extracts and
/// writes options.output and the other outputs, with options.params already parsed. Notes,
/// the summary line (unless quiet) and the one error line go to `messages`; returns the exit
/// status and fills `report` on success (its notes also on failure). The outputs are all
/// written or none: those that exist already are replaced only once every one is made.
int extract_file(const ExtractOptions& options, std::ostream& messages,
                 FileReport* report = nullptr);

}  // namespace geoskel::cli
