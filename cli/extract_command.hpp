#pragma once

// `geoskel extract`: read a cloud, extract its skeleton, write it.

#include <string>

#include <CLI/CLI.hpp>

#include "geoskel/params.hpp"

namespace geoskel::cli {

struct ExtractOptions {
  std::string input;
  std::string output;
  std::string labels;
  std::string source = to_string(Params{}.source);
  std::string sections = to_string(Params{}.section_rule);
  bool quiet = false;
  bool paper = false;
  bool no_branch_placement = false;
  bool no_circle_fit = false;
  Params params;
};

/// Declares the subcommand and its options on `app`, bound to `options`.
CLI::App* add_extract_command(CLI::App& app, ExtractOptions& options);

/// Runs it; returns the exit status. Prints one line on stderr on failure.
int run_extract_command(ExtractOptions& options);

}  // namespace geoskel::cli
