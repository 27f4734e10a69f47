// geoskel_make_cloud N OUTPUT.ply [--seed S] [--double] [--planar] [--truth TRUTH.swc]
// Writes the benchmark tree (tree_cloud.hpp) sampled with N points as a binary little-endian
// PLY, float32 coordinates unless --double; with --planar as a planar scan (slices normal to
// y); with --truth also its true centerline, for `geoskel eval`.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "tree_cloud.hpp"

namespace {

struct Options {
  std::size_t points = 0;
  std::string output;
  std::uint64_t seed = 1;
  geoskel::bench::PlyScalar scalar = geoskel::bench::PlyScalar::kFloat32;
  bool planar = false;
  std::string truth;
};

Options parse(int argc, char** argv) {
  Options options;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--double") {
      options.scalar = geoskel::bench::PlyScalar::kFloat64;
    } else if (arg == "--planar") {
      options.planar = true;
    } else if (arg == "--truth" && i + 1 < argc) {
      options.truth = argv[++i];
    } else if (arg == "--seed" && i + 1 < argc) {
      options.seed = std::stoull(argv[++i]);
    } else if (positional == 0) {
      options.points = std::stoull(arg);
      ++positional;
    } else if (positional == 1) {
      options.output = arg;
      ++positional;
    } else {
      throw std::invalid_argument("unexpected argument '" + arg + "'");
    }
  }
  if (positional != 2 || options.points == 0) {
    throw std::invalid_argument(
        "usage: geoskel_make_cloud N OUTPUT.ply [--seed S] [--double] [--planar] [--truth T.swc]");
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parse(argc, argv);
    const auto start = std::chrono::steady_clock::now();
    const geoskel::PointCloud cloud =
        options.planar ? geoskel::bench::make_planar_tree_cloud(options.points, options.seed)
                       : geoskel::bench::make_tree_cloud(options.points, options.seed);
    if (!options.truth.empty()) geoskel::bench::write_tree_truth(options.truth);
    const std::uint64_t bytes =
        geoskel::bench::write_binary_ply(cloud, options.output, options.scalar);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "geoskel_make_cloud: %zu points, %llu bytes, %.2f s -> %s\n", cloud.size(),
                 static_cast<unsigned long long>(bytes), seconds, options.output.c_str());
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "geoskel_make_cloud: " << error.what() << "\n";
    return 1;
  }
}
