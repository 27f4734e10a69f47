#pragma once

// Indices 0..n-1 grouped by a key per index (the node a point belongs to, its level, a node's
// parent, the section of a crossing), in compressed rows, each row in index order: one
// counting pass and one filling pass, no vector per group.

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace geoskel::detail {

struct GroupedIndices {
  std::vector<std::uint32_t> start;  ///< size rows + 1
  std::vector<std::uint32_t> items;  ///< row r is items[start[r] .. start[r + 1])

  /// Index i of [0, item_count) goes to row key_of(i); a key outside [0, key_count) leaves
  /// it out. key_of is called from several threads at once on a large count.
  template <class KeyOf>
  GroupedIndices(std::size_t item_count, std::size_t key_count, const KeyOf& key_of)
      : start(key_count + 1, 0) {
    auto row_of = [&](std::size_t i, std::size_t& row) {
      const std::int64_t key = key_of(i);
      row = static_cast<std::size_t>(key);
      return key >= 0 && row < key_count;
    };
    // Each chunk of the indices counts its own rows and then fills its own part of every row,
    // after the parts of the chunks before it: the rows come out in index order, whatever the
    // number of chunks. On the 1M-point benchmark tree the grouping by node and by level of
    // the hole tests took 0.032 s in one pass.
    const std::size_t chunks = chunk_count(item_count, key_count);
    const auto signed_chunks = static_cast<std::int64_t>(chunks);
    auto chunk_begin = [&](std::int64_t c) {
      return item_count * static_cast<std::size_t>(c) / chunks;
    };
    std::vector<std::uint32_t> fill(chunks * key_count, 0);  // counts, then write positions
#pragma omp parallel for schedule(static, 1) if (chunks > 1)
    for (std::int64_t c = 0; c < signed_chunks; ++c) {
      std::uint32_t* counts = fill.data() + static_cast<std::size_t>(c) * key_count;
      std::size_t row = 0;
      for (std::size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i) {
        if (row_of(i, row)) ++counts[row];
      }
    }
    std::uint32_t total = 0;
    for (std::size_t r = 0; r < key_count; ++r) {
      start[r] = total;
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::uint32_t count = fill[c * key_count + r];
        fill[c * key_count + r] = total;
        total += count;
      }
    }
    start[key_count] = total;
    items.resize(total);
#pragma omp parallel for schedule(static, 1) if (chunks > 1)
    for (std::int64_t c = 0; c < signed_chunks; ++c) {
      std::uint32_t* next = fill.data() + static_cast<std::size_t>(c) * key_count;
      std::size_t row = 0;
      for (std::size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i) {
        if (row_of(i, row)) items[next[row]++] = static_cast<std::uint32_t>(i);
      }
    }
  }

  /// Index v goes to row key[v].
  GroupedIndices(std::span<const std::int32_t> key, std::size_t key_count)
      : GroupedIndices(key.size(), key_count,
                       [key](std::size_t v) { return std::int64_t{key[v]}; }) {}

  std::size_t row_count() const { return start.size() - 1; }
  std::size_t count(std::size_t row) const { return start[row + 1] - start[row]; }
  std::span<const std::uint32_t> of(std::size_t row) const {
    return {items.data() + start[row], count(row)};
  }

 private:
  /// One chunk per thread where the indices are many and the rows few enough that a count per
  /// chunk and row costs little next to the indices themselves; else one.
  static std::size_t chunk_count(std::size_t item_count, std::size_t key_count) {
    constexpr std::size_t kMinItemsPerChunk = std::size_t{1} << 16;
    const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
    std::size_t chunks = std::min(threads, item_count / kMinItemsPerChunk);
    while (chunks > 1 && chunks * key_count > item_count) --chunks;
    return std::max<std::size_t>(1, chunks);
  }
};

}  // namespace geoskel::detail
