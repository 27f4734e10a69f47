#pragma once

// Items that a loop over [0, size) emits, grouped by bucket with the loop's order kept inside
// each bucket, from several threads and without a serial counting sort: the loop is cut into
// one run per thread, each run's items are counted per bucket, and from all the counts every
// (bucket, run) pair gets its slice of the output, into which the run's items are then written
// directly. Inside a bucket the runs follow each other in loop order, so the result does not
// depend on the number of threads. The output is allocated between the two parallel passes,
// outside them, so that running out of memory throws as anywhere else.

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace geoskel::detail {

/// emit_range(begin, end, emit) must call emit(bucket, make) for the items of loop positions
/// [begin, end), in loop order, where make() returns the item; it is called twice per run
/// (once to count, once to write, when make is called). Fills offsets (bucket_count + 1
/// entries) and items, and returns the number of items. Above max_items it fills nothing but
/// the count, for the caller to refuse.
template <class Item, class Allocator, class EmitRange>
std::uint64_t bucket_in_order(std::size_t size, std::size_t bucket_count,
                              const EmitRange& emit_range, std::vector<std::uint64_t>& offsets,
                              std::vector<Item, Allocator>& items, std::uint64_t max_items) {
  const auto runs = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  const auto signed_runs = static_cast<std::int64_t>(runs);
  auto run_begin = [&](std::size_t run) { return size * run / runs; };
  // Per run, per bucket: its count, then its next output position.
  std::vector<std::vector<std::uint64_t>> next(runs, std::vector<std::uint64_t>(bucket_count, 0));
#pragma omp parallel for schedule(static)
  for (std::int64_t r = 0; r < signed_runs; ++r) {
    const auto run = static_cast<std::size_t>(r);
    std::vector<std::uint64_t>& mine = next[run];
    emit_range(run_begin(run), run_begin(run + 1),
               [&](std::size_t bucket, const auto&) { ++mine[bucket]; });
  }
  offsets.assign(bucket_count + 1, 0);
  std::uint64_t total = 0;
  for (std::size_t bucket = 0; bucket < bucket_count; ++bucket) {
    offsets[bucket] = total;
    for (std::vector<std::uint64_t>& counts : next) {
      const std::uint64_t count = counts[bucket];
      counts[bucket] = total;
      total += count;
    }
  }
  offsets[bucket_count] = total;
  if (total > max_items) return total;
  items.resize(total);
#pragma omp parallel for schedule(static)
  for (std::int64_t r = 0; r < signed_runs; ++r) {
    const auto run = static_cast<std::size_t>(r);
    std::vector<std::uint64_t>& mine = next[run];
    emit_range(run_begin(run), run_begin(run + 1),
               [&](std::size_t bucket, const auto& make) { items[mine[bucket]++] = make(); });
  }
  return total;
}

}  // namespace geoskel::detail
