#pragma once

// Items that a loop over [0, size) emits, grouped by bucket with the loop's order kept inside
// each bucket, from several threads and without a serial counting sort: each thread takes one
// run of the loop, counts its items per bucket, and from all the counts every (bucket, thread)
// pair gets its slice of the output, into which the thread then writes its items directly.
// Inside a bucket the threads' runs follow each other in loop order, so the result does not
// depend on the number of threads.

#include <omp.h>

#include <cstdint>
#include <vector>

namespace geoskel::detail {

/// emit_range(begin, end, emit) must call emit(bucket, make) for the items of loop positions
/// [begin, end), in loop order, where make() returns the item; it is called twice per run
/// (once to count, once to write, when make is called). Fills offsets (bucket_count + 1
/// entries) and items, and returns the number of items. Above max_items it fills nothing but
/// the count, for the caller to refuse.
template <class Item, class EmitRange>
std::uint64_t bucket_in_order(std::size_t size, std::size_t bucket_count,
                              const EmitRange& emit_range, std::vector<std::uint64_t>& offsets,
                              std::vector<Item>& items, std::uint64_t max_items) {
  std::vector<std::vector<std::uint64_t>> next;  // per thread, per bucket: next output position
  std::uint64_t total = 0;
  offsets.assign(bucket_count + 1, 0);
#pragma omp parallel
  {
    const auto thread_count = static_cast<std::size_t>(omp_get_num_threads());
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t begin = size * thread / thread_count;
    const std::size_t end = size * (thread + 1) / thread_count;
#pragma omp single
    next.assign(thread_count, std::vector<std::uint64_t>(bucket_count, 0));
    std::vector<std::uint64_t>& mine = next[thread];
    emit_range(begin, end, [&](std::size_t bucket, const auto&) { ++mine[bucket]; });
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t bucket = 0; bucket < bucket_count; ++bucket) {
        offsets[bucket] = total;
        for (std::vector<std::uint64_t>& counts : next) {
          const std::uint64_t count = counts[bucket];
          counts[bucket] = total;
          total += count;
        }
      }
      offsets[bucket_count] = total;
      if (total <= max_items) items.resize(total);
    }
    if (total <= max_items) {
      emit_range(begin, end,
                 [&](std::size_t bucket, const auto& make) { items[mine[bucket]++] = make(); });
    }
  }
  return total;
}

}  // namespace geoskel::detail
