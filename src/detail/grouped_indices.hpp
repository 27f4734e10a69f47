#pragma once

// Indices 0..n-1 grouped by a key per index (the node a point belongs to, its level, a node's
// parent, the section of a crossing), in compressed rows, each row in index order: one
// counting pass and one filling pass, no vector per group.

#include <cstdint>
#include <span>
#include <vector>

namespace geoskel::detail {

struct GroupedIndices {
  std::vector<std::uint32_t> start;  ///< size rows + 1
  std::vector<std::uint32_t> items;  ///< row r is items[start[r] .. start[r + 1])

  /// Index i of [0, item_count) goes to row key_of(i); a key outside [0, key_count) leaves
  /// it out.
  template <class KeyOf>
  GroupedIndices(std::size_t item_count, std::size_t key_count, const KeyOf& key_of)
      : start(key_count + 1, 0) {
    auto row_of = [&](std::size_t i, std::size_t& row) {
      const std::int64_t key = key_of(i);
      row = static_cast<std::size_t>(key);
      return key >= 0 && row < key_count;
    };
    std::size_t row = 0;
    for (std::size_t i = 0; i < item_count; ++i) {
      if (row_of(i, row)) ++start[row + 1];
    }
    for (std::size_t r = 0; r < key_count; ++r) start[r + 1] += start[r];
    items.resize(start.back());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < item_count; ++i) {
      if (row_of(i, row)) items[fill[row]++] = static_cast<std::uint32_t>(i);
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
};

}  // namespace geoskel::detail
