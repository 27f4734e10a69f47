#pragma once

// How one run of extract_skeleton reports back while it works. Kept apart from Params, which
// is a value written to files: a callback is neither a parameter of the method nor printable.

#include <functional>
#include <string_view>

namespace geoskel {

/// Called with the stage about to run ("neighborhood", "source", "geodesic", "levels",
/// "sections", "link", "refine", "labels", "fit") and the share of the whole run done so far,
/// in [0, 1], non-decreasing from call to call; the last call is ("done", 1). Stage shares
/// are weighted by their typical cost at 1M points. Called on the calling thread, a dozen
/// times per run: it may print, it should not block.
using ProgressCallback = std::function<void(std::string_view stage, double fraction)>;

struct RunOptions {
  /// Progress reports; empty for none.
  ProgressCallback progress;
};

}  // namespace geoskel
