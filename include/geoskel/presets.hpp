#pragma once

// Parameter presets for the common kinds of data. A preset only sets fields of Params; the
// caller applies it first and the user's own options after, so that any of them still wins.
// Each preset's choices, and the benchmark rows they were measured on, are in the README
// ("Presets").

#include <string>
#include <vector>

#include "geoskel/params.hpp"

namespace geoskel {

enum class Preset {
  /// A scanned tree (TLS, MLS or UAV LiDAR): the source at the base, the lowest point along z
  /// (the z-up convention of LiDAR; a Y-up file adds --source lowest-y), and a tighter cut of
  /// long graph edges between twigs.
  kTree,
  /// A vessel, airway or colon surface (a segmentation's mesh vertices or a surface sample):
  /// vessels that rejoin keep their loops.
  kVessel,
  /// A single-position or handheld scan with sides never seen: a denser neighborhood graph.
  kScan,
};

/// Parses "tree", "vessel" or "scan"; throws Error(kBadParams) otherwise.
Preset parse_preset(const std::string& text);
std::string to_string(Preset preset);
/// Every preset's name, in declaration order.
std::vector<std::string> preset_names();

/// What the preset sets, as the command line's options ("--source lowest-z"), for --help.
std::string describe_preset(Preset preset);

/// Sets the fields that `preset` chooses, and leaves the others as they are.
void apply_preset(Params& params, Preset preset);

}  // namespace geoskel
