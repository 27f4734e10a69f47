// `geoskel tubes SKELETON -o MESH [--sides N] [--cap-bands N]`.

#include "tubes_command.hpp"

#include <iostream>

#include "cli_messages.hpp"
#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"

namespace geoskel::cli {

std::pair<std::size_t, std::size_t> write_tubes(const Skeleton& skeleton,
                                                const TubeOptions& options,
                                                const std::string& path) {
  const TriangleMesh mesh = tube_mesh(skeleton, options);
  write_tube_mesh(mesh, path);
  return {mesh.vertices.size(), mesh.triangles.size()};
}

CLI::App* add_tubes_command(CLI::App& app, TubesOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "tubes", "Write the tubes around a skeleton's branches (generalized cylinders) as a mesh");
  cmd->add_option("skeleton", options.skeleton, "Skeleton: .swc, .json, .ply or .obj")->required();
  cmd->add_option("-o,--output", options.output, "Mesh file: .obj, .ply (binary) or .stl (binary)")
      ->required();
  cmd->add_option("--sides", options.tubes.sides, "Vertices per cross-section ring (>= 3)")
      ->capture_default_str();
  cmd->add_option("--cap-bands", options.tubes.cap_bands,
                  "Latitude bands of each hemispherical end cap (>= 1)")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", options.quiet, "No summary line on stderr");
  return cmd;
}

int run_tubes_command(const TubesOptions& options) {
  if (!is_tube_mesh_path(options.output)) {
    std::cerr << "geoskel: " << options.output
              << ": unknown mesh extension (expected .obj, .ply or .stl)\n";
    return kExitUsage;
  }
  if (options.tubes.sides < 3 || options.tubes.sides > 4096 || options.tubes.cap_bands < 1 ||
      options.tubes.cap_bands > 1024) {
    std::cerr << "geoskel: --sides must be in [3, 4096] and --cap-bands in [1, 1024]\n";
    return kExitUsage;
  }
  if (same_file(options.output, options.skeleton)) {
    std::cerr << "geoskel: " << options.output << ": refusing to overwrite the input file\n";
    return kExitUsage;
  }
  Skeleton skeleton;
  try {
    skeleton = read_skeleton(options.skeleton);
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.skeleton) << "\n";
    return kExitFailure;
  }
  try {
    const auto [vertices, triangles] = write_tubes(skeleton, options.tubes, options.output);
    if (!options.quiet) {
      std::cerr << "geoskel: " << options.skeleton << ": " << skeleton.size() << " nodes -> "
                << vertices << " vertices, " << triangles << " triangles -> " << options.output
                << "\n";
    }
  } catch (const Error& e) {
    std::cerr << "geoskel: " << describe(e, options.skeleton) << "\n";
    return kExitFailure;
  }
  return kExitSuccess;
}

}  // namespace geoskel::cli
