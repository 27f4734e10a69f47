#pragma once

// `geoskel stats`: the measurements of a skeleton (lengths, orders, radii, angles, volume).

#include <string>

#include <CLI/CLI.hpp>

namespace geoskel::cli {

struct StatsOptions {
  std::string skeleton;
  bool json = false;
};

/// Declares the subcommand and its options on `app`, bound to `options`.
CLI::App* add_stats_command(CLI::App& app, StatsOptions& options);

/// Runs it: the figures on stdout; returns the exit status. One stderr line on failure.
int run_stats_command(const StatsOptions& options);

}  // namespace geoskel::cli
