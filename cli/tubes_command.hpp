#pragma once

// `geoskel tubes`: the generalized cylinders of a skeleton as a triangle mesh.

#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "geoskel/tubes.hpp"

namespace geoskel::cli {

struct TubesOptions {
  std::string skeleton;
  std::string output;
  TubeOptions tubes;
  bool quiet = false;
};

/// Declares the subcommand and its options on `app`, bound to `options`.
CLI::App* add_tubes_command(CLI::App& app, TubesOptions& options);

/// Runs it; returns the exit status. One stderr line on failure.
int run_tubes_command(const TubesOptions& options);

/// Builds the tubes of `skeleton` and writes them to `path`; prints nothing, throws Error.
/// Returns the mesh's vertex and triangle counts for a summary line.
std::pair<std::size_t, std::size_t> write_tubes(const Skeleton& skeleton,
                                                const TubeOptions& options,
                                                const std::string& path);

}  // namespace geoskel::cli
