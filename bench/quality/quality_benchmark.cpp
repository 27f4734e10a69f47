// quality_benchmark [--quick] [--default-only] [--presets] [--only TEXT] [--real-only]
//                   [--seed BASE] [--markdown FILE] [--dump FOLDER] [DATA_FOLDER]
//
// Skeleton quality of geoskel's default against the paper's method (and, with --presets, the
// three presets of presets.hpp): the seeded synthetic suite
// (shape families x scan conditions) scored against the true centerlines, a summary against
// the targets of the quality issue, source invariance, and the real scans of DATA_FOLDER
// (default ../shared/data; skipped with a message where absent). Prints facts; the exit status
// is 0 whatever the scores (2 for a wrong command line). --dump writes each synthetic case run
// as FOLDER/<shape>_<condition>.xyz and its truth as .swc, to rerun it with the CLI and score
// it with `geoskel eval`. --seed resamples every case from other seeds (case k gets BASE + k;
// the suite's tables use 1000): the shapes stay, the points change, so that a change can be
// checked against more than the one sample of each case that the tables show.

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "configurations.hpp"
#include "geoskel/write.hpp"
#include "real_data.hpp"
#include "score_rows.hpp"
#include "source_invariance.hpp"
#include "support/centerline_metrics.hpp"
#include "synthetic_suite.hpp"

namespace {

using namespace geoskel::bench;

struct Options {
  bool quick = false;
  bool default_only = false;  // skip the paper's configuration (half the time)
  bool presets = false;       // add the presets' configurations
  bool real_only = false;     // skip the synthetic suite and the source invariance
  std::string only;           // run only the synthetic cases whose "shape / condition" has it
  std::string markdown;
  std::string dump;  // folder for the synthetic cases' clouds and truths; empty: none
  std::string data = GEOSKEL_SHARED_DATA_DIR;
  std::uint64_t seed = 1000;  // case k (from 1) samples with seed + k
};

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") {
      options.quick = true;
    } else if (arg == "--default-only") {
      options.default_only = true;
    } else if (arg == "--presets") {
      options.presets = true;
    } else if (arg == "--real-only") {
      options.real_only = true;
    } else if (arg == "--only" && i + 1 < argc) {
      options.only = argv[++i];
    } else if (arg == "--markdown" && i + 1 < argc) {
      options.markdown = argv[++i];
    } else if (arg == "--dump" && i + 1 < argc) {
      options.dump = argv[++i];
    } else if (arg == "--seed" && i + 1 < argc) {
      char* end = nullptr;
      options.seed = std::strtoull(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0') return false;
    } else if (!arg.empty() && arg[0] != '-') {
      options.data = arg;
    } else {
      return false;
    }
  }
  return true;
}

/// "tree d4 s1" and "noise 5%" -> "tree_d4_s1_noise_5": a file name without spaces.
std::string file_stem(const SyntheticCase& c) {
  std::string stem;
  for (char ch : c.shape + " " + c.condition) {
    if (std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '.')
      stem += ch;
    else if (!stem.empty() && stem.back() != '_')
      stem += '_';
  }
  while (!stem.empty() && stem.back() == '_') stem.pop_back();
  return stem;
}

void dump_case(const SyntheticCase& c, const geoskel::Skeleton& truth, const std::string& folder) {
  std::string xyz;
  char line[96];
  for (const geoskel::Vec3& p : c.cloud.points) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x, p.y, p.z);
    xyz += line;
  }
  const std::string stem = folder + "/" + file_stem(c);
  geoskel::write_file_atomically(stem + ".xyz", xyz);
  geoskel::write_skeleton(truth, stem + ".swc");
}

/// Every case of the suite under every configuration; progress on stderr.
std::vector<std::vector<CaseScore>> run_suite(const std::vector<Configuration>& configs, bool quick,
                                              const std::string& only, const std::string& dump,
                                              std::uint64_t base_seed) {
  std::vector<std::vector<CaseScore>> scores(configs.size());
  const auto shapes = suite_shapes(quick);
  const auto conditions = suite_conditions(quick);
  const std::size_t total = shapes.size() * conditions.size();
  std::uint64_t seed = base_seed;
  for (const auto& shape : shapes) {
    for (const auto& condition : conditions) {
      ++seed;  // before the filter, so that a case has the same seed in every run
      if (!only.empty() && (shape.name + " / " + condition).find(only) == std::string::npos)
        continue;
      const SyntheticCase c = make_case(shape, condition, quick, seed);
      const geoskel::Skeleton truth = geoskel::test::to_skeleton(c.truth);
      if (!dump.empty()) dump_case(c, truth, dump);
      std::fprintf(stderr, "[%zu/%zu] %s / %s:", static_cast<std::size_t>(seed - base_seed), total,
                   c.shape.c_str(), c.condition.c_str());
      for (std::size_t k = 0; k < configs.size(); ++k) {
        const TimedSkeleton run = extract_timed(c.cloud, configs[k].params);
        CaseScore s{
            c.shape,     c.condition, c.cloud.size(), geoskel::score_skeleton(run.skeleton, truth),
            run.seconds, c.clean,     run.error};
        std::fprintf(stderr, " %s %.3f r %.1f s;", configs[k].name.c_str(), s.score.mean_distance_r,
                     s.seconds);
        scores[k].push_back(std::move(s));
      }
      std::fprintf(stderr, "\n");
    }
  }
  return scores;
}

TextTable case_table(const std::string& name, const std::vector<CaseScore>& cases) {
  TextTable table;
  table.title = "Synthetic suite, " + name;
  table.header = case_header();
  for (const auto& c : cases) table.rows.push_back(case_cells(c));
  table.notes.push_back(
      "Distances in the truth's local radius r; cover: truth within 1 r of the skeleton; spur: "
      "skeleton farther than 1.5 r; f/t: found/truth; br-err: mean distance of each true "
      "junction to the nearest skeleton branch node.");
  return table;
}

std::vector<geoskel::bench::SuiteShape> branching_shapes(bool quick) {
  std::vector<SuiteShape> picked;
  for (auto& shape : suite_shapes(quick)) {
    const std::string& n = shape.name;
    if (n == "Y" || n == "star 5" || n == "T" || n == "tree d4 s1" || n == "trunk+twig") {
      picked.push_back(std::move(shape));
    }
    if (quick && !picked.empty()) break;
  }
  return picked;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) {
    std::cerr << "usage: quality_benchmark [--quick] [--default-only] [--presets] [--only TEXT] "
                 "[--real-only] [--seed BASE] [--markdown FILE] [--dump FOLDER] [DATA_FOLDER]\n";
    return 2;
  }
  auto configs = configurations();
  if (options.default_only) configs.resize(1);
  if (options.presets) {
    for (auto& preset : preset_configurations()) configs.push_back(std::move(preset));
  }
  std::vector<std::string> names;
  for (const auto& c : configs) names.push_back(c.name);

  std::vector<TextTable> tables;
  if (!options.real_only) {
    const auto scores = run_suite(configs, options.quick, options.only, options.dump, options.seed);
    tables.push_back(summary_table(names, scores));
    tables.push_back(
        source_invariance_table(branching_shapes(options.quick), configs, options.quick));
    for (std::size_t k = 0; k < configs.size(); ++k) {
      tables.push_back(case_table(names[k], scores[k]));
    }
  }
  for (auto& table : real_data_tables(options.data, configs, options.quick)) {
    tables.push_back(std::move(table));
  }

  for (const auto& table : tables) print_text(std::cout, table);
  if (!options.markdown.empty()) {
    std::ofstream out(options.markdown);
    for (const auto& table : tables) print_markdown(out, table);
    if (!out) std::cerr << "quality_benchmark: could not write " << options.markdown << "\n";
  }
  return 0;
}
