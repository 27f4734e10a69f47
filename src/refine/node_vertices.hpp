#pragma once

// Graph vertices grouped by a key per vertex (the node a point belongs to, its level), in
// compressed rows, each row in vertex order: one counting pass, no vector per group.

#include <cstdint>
#include <span>
#include <vector>

namespace geoskel::detail {

struct NodeVertices {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> vertices;

  /// Vertex v goes to row key[v]; keys outside [0, key_count) leave it out.
  NodeVertices(std::span<const std::int32_t> key, std::size_t key_count) : start(key_count + 1, 0) {
    for (std::int32_t k : key) {
      if (k >= 0 && static_cast<std::size_t>(k) < key_count)
        ++start[static_cast<std::size_t>(k) + 1];
    }
    for (std::size_t i = 0; i < key_count; ++i) start[i + 1] += start[i];
    vertices.resize(start.back());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t v = 0; v < key.size(); ++v) {
      const std::int32_t k = key[v];
      if (k >= 0 && static_cast<std::size_t>(k) < key_count)
        vertices[fill[static_cast<std::size_t>(k)]++] = static_cast<std::uint32_t>(v);
    }
  }

  std::size_t row_count() const { return start.size() - 1; }
  std::span<const std::uint32_t> of(std::size_t row) const {
    return {vertices.data() + start[row], start[row + 1] - start[row]};
  }
};

}  // namespace geoskel::detail
