// geoskel's command line: a thin layer that parses options and calls the library.

#include <exception>
#include <iostream>
#include <new>

#include <CLI/CLI.hpp>

#include "eval_command.hpp"
#include "exit_codes.hpp"
#include "extract_command.hpp"
#include "geoskel/version.hpp"
#include "render_command.hpp"
#include "reuse_freed_memory.hpp"
#include "signal_cleanup.hpp"
#include "stats_command.hpp"
#include "tubes_command.hpp"
#include "view_command.hpp"

int main(int argc, char** argv) {
  geoskel::cli::reuse_freed_memory();
  CLI::App app{
      "geoskel: skeletal curves (a tree of 3D curves with radii) from 3D scattered data,\n"
      "after Verroust & Lazarus, \"Extracting skeletal curves from 3D scattered data\" (1999)."};
  app.name("geoskel");
  app.set_version_flag("--version", std::string("geoskel ") + geoskel::kVersion);
  app.require_subcommand(1);
  geoskel::cli::ExtractOptions extract;
  CLI::App* extract_command = geoskel::cli::add_extract_command(app, extract);
  geoskel::cli::EvalOptions eval;
  CLI::App* eval_command = geoskel::cli::add_eval_command(app, eval);
  geoskel::cli::TubesOptions tubes;
  CLI::App* tubes_command = geoskel::cli::add_tubes_command(app, tubes);
  geoskel::cli::StatsOptions stats;
  CLI::App* stats_command = geoskel::cli::add_stats_command(app, stats);
  geoskel::cli::ViewCommandOptions view;
  CLI::App* view_command = geoskel::cli::add_view_command(app, view);
  geoskel::cli::RenderCommandOptions render;
  CLI::App* render_command = geoskel::cli::add_render_command(app, render);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "geoskel: " << e.what() << " (see geoskel --help)\n";
    return geoskel::cli::kExitUsage;
  }
  geoskel::cli::install_signal_cleanup();  // an interrupted run leaves no file behind
  // The commands report the library's Error themselves; anything else (out of memory on a
  // huge request) still ends in one line and a failure status, never an abort.
  try {
    if (extract_command->parsed()) return geoskel::cli::run_extract_command(extract);
    if (eval_command->parsed()) return geoskel::cli::run_eval_command(eval);
    if (tubes_command->parsed()) return geoskel::cli::run_tubes_command(tubes);
    if (stats_command->parsed()) return geoskel::cli::run_stats_command(stats);
    if (view_command->parsed()) return geoskel::cli::run_view_command(view);
    if (render_command->parsed()) return geoskel::cli::run_render_command(render);
  } catch (const std::bad_alloc&) {
    std::cerr << "geoskel: out of memory\n";
    return geoskel::cli::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "geoskel: " << e.what() << "\n";
    return geoskel::cli::kExitFailure;
  }
  return geoskel::cli::kExitUsage;
}
