// The presets' choices; why each value, and what it was measured on: README, "Presets".

#include "geoskel/presets.hpp"

#include "geoskel/error.hpp"

namespace geoskel {

Preset parse_preset(const std::string& text) {
  if (text == "tree") return Preset::kTree;
  if (text == "vessel") return Preset::kVessel;
  if (text == "scan") return Preset::kScan;
  throw Error(ErrorKind::kBadParams,
              "unknown preset '" + text + "' (expected tree, vessel or scan)");
}

std::string to_string(Preset preset) {
  switch (preset) {
    case Preset::kTree:
      return "tree";
    case Preset::kVessel:
      return "vessel";
    case Preset::kScan:
      return "scan";
  }
  return "tree";
}

std::vector<std::string> preset_names() { return {"tree", "vessel", "scan"}; }

std::string describe_preset(Preset preset) {
  switch (preset) {
    case Preset::kTree:
      return "--source lowest-z --max-edge-ratio 1.5";
    case Preset::kVessel:
      return "--keep-loops";
    case Preset::kScan:
      return "--min-neighbors 12";
  }
  return "";
}

void apply_preset(Params& params, Preset preset) {
  switch (preset) {
    case Preset::kTree:
      // The base as the source: level sets then grow up the trunk and meet each fork from
      // below (on the suite's trees, mean distance 0.183 -> 0.150 r, radius error 8.5 -> 4.6 %).
      params.source = parse_source("lowest-z");
      // Twigs a few points across sit closer to each other than the n-th neighbour distance
      // of the trunk: a tighter cut keeps the graph from bridging them (aRchi Tree_1: 1.86 ->
      // 1.72 r, coverage 43 -> 47 %; neutral on the synthetic trees).
      params.max_edge_ratio = 1.5;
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
