// The presets' choices; why each value, and what it was measured on: README, "Presets".

#include "geoskel/presets.hpp"

#include "geoskel/error.hpp"

namespace geoskel {

namespace {

/// Every preset once: its name and the options it amounts to (kept beside apply_preset).
struct PresetEntry {
  Preset preset;
  const char* name;
  const char* options;
};

constexpr PresetEntry kPresets[] = {
    {Preset::kTree, "tree", "--source lowest-z --max-edge-ratio 1.5 --twig-neighbors 5"},
    {Preset::kVessel, "vessel", "--keep-loops"},
    {Preset::kScan, "scan", "--min-neighbors 12"},
};

const PresetEntry& entry_of(Preset preset) {
  for (const PresetEntry& entry : kPresets) {
    if (entry.preset == preset) return entry;
  }
  return kPresets[0];  // unreachable: every enumerator has an entry
}

}  // namespace

Preset parse_preset(const std::string& text) {
  for (const PresetEntry& entry : kPresets) {
    if (text == entry.name) return entry.preset;
  }
  throw Error(ErrorKind::kBadParams,
              "unknown preset '" + text + "' (expected tree, vessel or scan)");
}

std::string to_string(Preset preset) { return entry_of(preset).name; }

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const PresetEntry& entry : kPresets) names.emplace_back(entry.name);
  return names;
}

std::string describe_preset(Preset preset) { return entry_of(preset).options; }

void apply_preset(Params& params, Preset preset) {
  switch (preset) {
    case Preset::kTree:
      // The base as the source: level sets then grow up the trunk and meet each fork from
      // below (on the suite's trees, mean distance 0.183 -> 0.150 r, radius error 8.5 -> 4.6 %).
      params.source = parse_source("lowest-z");
      // Twigs a few points across sit closer to each other than the n-th neighbour distance
      // of the trunk: a tighter cut keeps the graph from bridging them (aRchi Tree_1 from its
      // base: 1.524 -> 1.487 r, coverage 60.9 -> 64.5 %; neutral on the synthetic trees).
      params.max_edge_ratio = 1.5;
      // A scanned tree's twigs are often lines of points, a point or two across, where the
      // automatic n's ten nearest reach across to the next twig; the paper's n = 5 there
      // (on the TreePointCloud scans against their ground truth: mean of means 2.85 -> 1.95 r,
      // 27 of 28 rows more coverage; aRchi Tree_1 1.456 -> 1.333 r, coverage 66 -> 80 %). A
      // tree sampled as surfaces (the suite's) keeps n = 10 (see build_neighborhood_graph).
      params.twig_neighbor_count = 5;
      return;
    case Preset::kVessel:
      // Vessels rejoin (the circle of Willis, collaterals, fistulas): keep the loop.
      params.keep_loops = true;
      return;
    case Preset::kScan:
      // A side never seen leaves each ring an arc; a denser graph spans the arc's ends more
      // evenly (one-sided rows: mean 0.363 -> 0.343 r, endpoints exact 50 -> 64 %).
      params.min_neighbor_count = 12;
      return;
  }
}

}  // namespace geoskel
