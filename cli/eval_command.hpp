#pragma once

// `geoskel eval`: score a skeleton against a reference skeleton (a true or trusted centerline).

#include <string>

#include <CLI/CLI.hpp>

namespace geoskel::cli {

struct EvalOptions {
  std::string skeleton;
  std::string reference;
  double radius = 0.0;  ///< the reference's radius where it has none; 0 uses its own
  bool json = false;
};

/// Declares the subcommand and its options on `app`, bound to `options`.
CLI::App* add_eval_command(CLI::App& app, EvalOptions& options);

/// Runs it: the metrics on stdout; returns the exit status. One stderr line on failure.
int run_eval_command(const EvalOptions& options);

}  // namespace geoskel::cli
