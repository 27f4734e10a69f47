// Per-stage micro-benchmarks on the benchmark tree (tree_cloud.hpp) at 100k and 1M points,
// with 1 and 2 threads. Every stage runs on the points in Morton order and on the outputs of
// the stages before it, as extract_skeleton runs them; those inputs are computed once per size.
// GEOSKEL_BENCH_POINTS=10000,100000 overrides the sizes.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "detail/spatial_order.hpp"
#include "geoskel/geoskel.hpp"
#include "tree_cloud.hpp"

namespace {

namespace fs = std::filesystem;

/// A file removed when the benchmark exits.
class TempFile {
 public:
  explicit TempFile(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("geoskel-bench-" + std::to_string(::getpid()) + "-" + name)) {}
  ~TempFile() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

/// Every stage's input for one cloud size, computed once with default parameters.
struct Pipeline {
  explicit Pipeline(std::size_t points);

  geoskel::PointCloud input;  ///< as generated
  geoskel::PointCloud cloud;  ///< in Morton order
  geoskel::NeighborhoodGraph graph;
  geoskel::GraphComponents components;
  std::vector<std::uint32_t> sources;
  geoskel::GeodesicField field;
  geoskel::LevelSets levels;
  geoskel::Sections sections;
  geoskel::Skeleton linked;  ///< before refinement
  geoskel::Result result;    ///< the full result, for the writer
  TempFile ply_float;
  TempFile ply_double;
  std::uint64_t ply_float_bytes = 0;
  std::uint64_t ply_double_bytes = 0;
};

geoskel::PointCloud in_order(const geoskel::PointCloud& input) {
  const std::vector<std::uint32_t> order = geoskel::detail::spatial_order(input);
  geoskel::PointCloud out;
  out.points.reserve(input.size());
  for (const std::uint32_t i : order) out.points.push_back(input.points[i]);
  return out;
}

Pipeline::Pipeline(std::size_t points)
    : input(geoskel::bench::make_tree_cloud(points)),
      cloud(in_order(input)),
      ply_float(std::to_string(points) + "-float.ply"),
      ply_double(std::to_string(points) + "-double.ply") {
  const geoskel::Params params;
  graph = geoskel::build_neighborhood_graph(cloud, params.neighbor_count, params.min_neighbor_count,
                                            params.max_neighbor_count, params.max_edge_ratio);
  components = geoskel::find_connected_components(graph);
  sources = geoskel::choose_sources(cloud, graph, components, params.source);
  field = geoskel::compute_geodesic_field(graph, sources);
  levels = geoskel::extract_level_sets(graph, field, components,
                                       {params.level_count, params.alpha, params.beta});
  sections = geoskel::split_sections(cloud, graph, components, field, levels, params.section_rule,
                                     params.cut_factor);
  linked = geoskel::link_sections(levels, sections, field);
  result = geoskel::extract_skeleton(input, params);
  ply_float_bytes = geoskel::bench::write_binary_ply(input, ply_float.path(),
                                                     geoskel::bench::PlyScalar::kFloat32);
  ply_double_bytes = geoskel::bench::write_binary_ply(input, ply_double.path(),
                                                      geoskel::bench::PlyScalar::kFloat64);
}

const Pipeline& pipeline(std::size_t points) {
  static std::map<std::size_t, std::unique_ptr<Pipeline>> cache;
  std::unique_ptr<Pipeline>& entry = cache[points];
  if (!entry) entry = std::make_unique<Pipeline>(points);
  return *entry;
}

/// The cached inputs of this run's size, with this run's thread count set.
const Pipeline& setup(const benchmark::State& state) {
  const Pipeline& p = pipeline(static_cast<std::size_t>(state.range(0)));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  return p;
}

void count_points(benchmark::State& state, std::size_t points) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
}

void read_ply(benchmark::State& state, const TempFile& file, std::uint64_t bytes) {
  std::size_t points = 0;
  for (auto _ : state) {
    const geoskel::PointCloud cloud = geoskel::read_point_cloud(file.path());
    points = cloud.size();
    benchmark::DoNotOptimize(cloud.points.data());
  }
  count_points(state, points);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void BM_ReadBinaryPlyFloat(benchmark::State& state) {
  const Pipeline& p = setup(state);
  read_ply(state, p.ply_float, p.ply_float_bytes);
}

void BM_ReadBinaryPlyDouble(benchmark::State& state) {
  const Pipeline& p = setup(state);
  read_ply(state, p.ply_double, p.ply_double_bytes);
}

void BM_SpatialOrder(benchmark::State& state) {
  const Pipeline& p = setup(state);
  for (auto _ : state) {
    const geoskel::PointCloud cloud = in_order(p.input);
    benchmark::DoNotOptimize(cloud.points.data());
  }
  count_points(state, p.input.size());
}

void BM_FindOutliers(benchmark::State& state) {
  const Pipeline& p = setup(state);
  const geoskel::Params params;
  for (auto _ : state) {
    const std::vector<bool> outliers = geoskel::find_outliers(p.cloud, params.outliers);
    benchmark::DoNotOptimize(outliers.size());
  }
  count_points(state, p.cloud.size());
}

void neighborhood(benchmark::State& state, int fixed_n) {
  const Pipeline& p = setup(state);
  const geoskel::Params params;
  int n = 0;
  for (auto _ : state) {
    const geoskel::NeighborhoodGraph graph =
        geoskel::build_neighborhood_graph(p.cloud, fixed_n, params.min_neighbor_count,
                                          params.max_neighbor_count, params.max_edge_ratio);
    n = graph.neighbor_count;
    benchmark::DoNotOptimize(graph.targets.data());
  }
  count_points(state, p.cloud.size());
  state.counters["n"] = n;
}

void BM_NeighborhoodGraphN10(benchmark::State& state) { neighborhood(state, 10); }

void BM_NeighborhoodGraphAuto(benchmark::State& state) { neighborhood(state, 0); }

void BM_ConnectedComponents(benchmark::State& state) {
  const Pipeline& p = setup(state);
  for (auto _ : state) {
    const geoskel::GraphComponents components = geoskel::find_connected_components(p.graph);
    benchmark::DoNotOptimize(components.label.data());
  }
  count_points(state, p.cloud.size());
}

void BM_ChooseSources(benchmark::State& state) {
  const Pipeline& p = setup(state);
  for (auto _ : state) {
    const std::vector<std::uint32_t> sources =
        geoskel::choose_sources(p.cloud, p.graph, p.components, geoskel::SourceSpec{});
    benchmark::DoNotOptimize(sources.data());
  }
  count_points(state, p.cloud.size());
}

void BM_GeodesicField(benchmark::State& state) {
  const Pipeline& p = setup(state);
  for (auto _ : state) {
    const geoskel::GeodesicField field = geoskel::compute_geodesic_field(p.graph, p.sources);
    benchmark::DoNotOptimize(field.distance.data());
  }
  count_points(state, p.cloud.size());
  state.counters["edges"] = static_cast<double>(p.graph.edge_count());
}

void BM_LevelSets(benchmark::State& state) {
  const Pipeline& p = setup(state);
  const geoskel::Params params;
  for (auto _ : state) {
    const geoskel::LevelSets levels = geoskel::extract_level_sets(
        p.graph, p.field, p.components, {params.level_count, params.alpha, params.beta});
    benchmark::DoNotOptimize(levels.crossings.data());
  }
  count_points(state, p.cloud.size());
  state.counters["levels"] = static_cast<double>(p.levels.level_count());
  state.counters["crossings"] = static_cast<double>(p.levels.crossings.size());
}

void BM_SplitSectionsBand(benchmark::State& state) {
  const Pipeline& p = setup(state);
  const geoskel::Params params;
  for (auto _ : state) {
    const geoskel::Sections sections =
        geoskel::split_sections(p.cloud, p.graph, p.components, p.field, p.levels,
                                geoskel::SectionRule::kBand, params.cut_factor);
    benchmark::DoNotOptimize(sections.sections.data());
  }
  count_points(state, p.cloud.size());
  state.counters["sections"] = static_cast<double>(p.sections.sections.size());
}

void BM_LinkSections(benchmark::State& state) {
  const Pipeline& p = setup(state);
  for (auto _ : state) {
    const geoskel::Skeleton skeleton = geoskel::link_sections(p.levels, p.sections, p.field);
    benchmark::DoNotOptimize(skeleton.nodes.data());
  }
  count_points(state, p.cloud.size());
}

/// prune_spurs, place_branch_nodes, trim_tip_caps and order_parents_first, as the pipeline
/// runs them; the copy of the linked skeleton is included (it is small).
void BM_Refine(benchmark::State& state) {
  const Pipeline& p = setup(state);
  const geoskel::Params params;
  for (auto _ : state) {
    geoskel::Skeleton skeleton = p.linked;
    geoskel::prune_spurs(skeleton, params.spur_length);
    geoskel::place_branch_nodes(skeleton);
    geoskel::trim_tip_caps(skeleton, params.cap_radius_ratio);
    geoskel::order_parents_first(skeleton);
    benchmark::DoNotOptimize(skeleton.nodes.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * p.linked.size()));
  state.counters["nodes_in"] = static_cast<double>(p.linked.size());
}

/// The fit score's per-point distances from the input to the extracted skeleton's tubes, with
/// the points' nodes as the search's starting hint, as the pipeline runs it.
void BM_FitDistances(benchmark::State& state) {
  const Pipeline& p = setup(state);
  for (auto _ : state) {
    const std::vector<double> distances =
        geoskel::fit_distances(p.input, p.result.skeleton, p.result.labels.node);
    benchmark::DoNotOptimize(distances.data());
  }
  count_points(state, p.input.size());
  state.counters["nodes"] = static_cast<double>(p.result.skeleton.size());
}

void BM_WriteSwc(benchmark::State& state) {
  const Pipeline& p = setup(state);
  const TempFile file("out.swc");
  for (auto _ : state) geoskel::write_skeleton(p.result, file.path());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * p.result.skeleton.size()));
  state.SetBytesProcessed(
      static_cast<std::int64_t>(state.iterations() * fs::file_size(file.path())));
}

void BM_ExtractSkeleton(benchmark::State& state) {
  const Pipeline& p = setup(state);
  geoskel::Params params;
  params.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const geoskel::Result result = geoskel::extract_skeleton(p.input, params);
    benchmark::DoNotOptimize(result.skeleton.nodes.data());
  }
  count_points(state, p.input.size());
}

std::vector<std::int64_t> sizes() {
  const char* text = std::getenv("GEOSKEL_BENCH_POINTS");
  if (text == nullptr || *text == '\0') return {100000, 1000000};
  std::vector<std::int64_t> out;
  const std::string list = text;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    out.push_back(std::stoll(list.substr(at, comma - at)));
    at = comma + 1;
  }
  return out;
}

void register_all() {
  using Function = void (*)(benchmark::State&);
  const std::vector<std::pair<const char*, Function>> stages = {
      {"ReadBinaryPlyFloat", BM_ReadBinaryPlyFloat},
      {"ReadBinaryPlyDouble", BM_ReadBinaryPlyDouble},
      {"SpatialOrder", BM_SpatialOrder},
      {"FindOutliers", BM_FindOutliers},
      {"NeighborhoodGraphN10", BM_NeighborhoodGraphN10},
      {"NeighborhoodGraphAuto", BM_NeighborhoodGraphAuto},
      {"ConnectedComponents", BM_ConnectedComponents},
      {"ChooseSources", BM_ChooseSources},
      {"GeodesicField", BM_GeodesicField},
      {"LevelSets", BM_LevelSets},
      {"SplitSectionsBand", BM_SplitSectionsBand},
      {"LinkSections", BM_LinkSections},
      {"Refine", BM_Refine},
      {"FitDistances", BM_FitDistances},
      {"WriteSwc", BM_WriteSwc},
      {"ExtractSkeleton", BM_ExtractSkeleton},
  };
  const std::vector<std::int64_t> points = sizes();
  for (const auto& [name, function] : stages) {
    benchmark::RegisterBenchmark(name, function)
        ->ArgsProduct({points, {1, 2}})
        ->ArgNames({"points", "threads"})
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
