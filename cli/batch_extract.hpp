#pragma once

// `geoskel extract A B C ... --out-dir DIR` and `geoskel extract FOLDER --out-dir DIR`: many
// clouds, one skeleton each, DIR/<input stem>.<--format-out, default swc>.
//
// Files run in parallel on a small pool (--jobs, default: as many as --threads allows), each
// with --threads divided among them, through the same per-file code as a single run
// (extract_file), so every output has the bytes a single run would give it. One JSON line per
// file goes to standard output, in input order, each as soon as it and every file before it
// are done: {"input", "output", "points", "nodes", "branch_nodes", "seconds"} or
// {"input", "output", "error"}, either with "notes": [...] when the run had notes (the lines a
// single run prints as "geoskel: note: ...", such as NaN points left out). A failed file never
// stops the others; in a folder, an entry that cannot be looked at (a dangling link) is such a
// failed file.

#include "extract_command.hpp"

namespace geoskel::cli {

/// Runs the batch; returns kExitSuccess when every file gave its skeleton, kExitFailure when
/// any failed, kExitUsage for a wrong command line (one line on stderr).
int run_batch_extract(const ExtractOptions& options);

}  // namespace geoskel::cli
