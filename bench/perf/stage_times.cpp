// geoskel_stage_times INPUT OUTPUT [--threads T]
//   Reads INPUT, runs extract_skeleton with default parameters, writes OUTPUT (as the command
//   line does) and prints the wall time of every stage, one "stage NAME SECONDS" line each:
//   read, the stages of Result::timings, write; then "total SECONDS" and a few counts.
// geoskel_stage_times --knn-only INPUT --neighbors N [--threads T]
//   The kNN graph alone: reads INPUT, puts it in Morton order as extract_skeleton does (not
//   timed), and times build_neighborhood_graph at a fixed n with the default edge filter
//   ("stage knn SECONDS").

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "detail/spatial_order.hpp"
#include "geoskel/geoskel.hpp"
#include "reuse_freed_memory.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  bool knn_only = false;
  std::string input;
  std::string output;
  int threads = 0;
  int neighbors = 10;
};

Options parse(int argc, char** argv) {
  Options options;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--knn-only") {
      options.knn_only = true;
    } else if (arg == "--threads" && i + 1 < argc) {
      options.threads = std::stoi(argv[++i]);
    } else if (arg == "--neighbors" && i + 1 < argc) {
      options.neighbors = std::stoi(argv[++i]);
    } else {
      positional.push_back(arg);
    }
  }
  const std::size_t wanted = options.knn_only ? 1 : 2;
  if (positional.size() != wanted) {
    throw std::invalid_argument(
        "usage: geoskel_stage_times INPUT OUTPUT [--threads T]\n"
        "       geoskel_stage_times --knn-only INPUT --neighbors N [--threads T]");
  }
  options.input = positional[0];
  if (!options.knn_only) options.output = positional[1];
  return options;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void print_stage(const std::string& name, double seconds) {
  std::printf("stage %s %.6f\n", name.c_str(), seconds);
}

void run_pipeline(const Options& options) {
  const auto start = Clock::now();
  const geoskel::PointCloud cloud = geoskel::read_point_cloud(options.input);
  const double read_seconds = seconds_since(start);
  geoskel::Params params;
  params.threads = options.threads;
  const geoskel::Result result = geoskel::extract_skeleton(cloud, params);
  const auto write_start = Clock::now();
  geoskel::write_skeleton(result, options.output);
  const double write_seconds = seconds_since(write_start);
  const double total = seconds_since(start);

  std::printf("points %zu\nneighbors %d\nlevels %d\nnodes %zu\n", cloud.size(),
              result.params.neighbor_count, result.params.level_count, result.skeleton.size());
  print_stage("read", read_seconds);
  for (const geoskel::StageTiming& timing : result.timings)
    print_stage(timing.stage, timing.seconds);
  print_stage("write", write_seconds);
  std::printf("total %.6f\n", total);
}

void run_knn_only(const Options& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const geoskel::PointCloud input = geoskel::read_point_cloud(options.input);
  const std::vector<std::uint32_t> order = geoskel::detail::spatial_order(input);
  geoskel::PointCloud cloud;
  cloud.points.reserve(input.size());
  for (const std::uint32_t i : order) cloud.points.push_back(input.points[i]);
  const auto start = Clock::now();
  const geoskel::NeighborhoodGraph graph =
      geoskel::build_neighborhood_graph(cloud, options.neighbors, options.neighbors,
                                        options.neighbors, geoskel::Params{}.max_edge_ratio);
  const double seconds = seconds_since(start);
  std::printf("points %zu\nneighbors %d\nedges %zu\n", cloud.size(), graph.neighbor_count,
              graph.edge_count());
  print_stage("knn", seconds);
}

}  // namespace

int main(int argc, char** argv) {
  geoskel::cli::reuse_freed_memory();
  try {
    const Options options = parse(argc, argv);
    if (options.knn_only) {
      run_knn_only(options);
    } else {
      run_pipeline(options);
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "geoskel_stage_times: " << error.what() << "\n";
    return 1;
  }
}
