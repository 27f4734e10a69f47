// Reads a skeleton from OBJ "v" and "l" (polyline) lines. Vertices at exactly the same position
// are merged: ground-truth tree skeletons (TreePointCloud) store one polyline per branch whose
// first vertex repeats a vertex of its parent branch, and vmtk centerlines store overlapping
// polylines; merging makes each of them one connected tree. Other OBJ lines are ignored.
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "geoskel/error.hpp"
#include "read/skeleton_from_links.hpp"
#include "read/skeleton_readers.hpp"
#include "read/text_scan.hpp"

namespace geoskel::detail {
namespace {

// Exact-position key; +0.0 turns -0.0 into 0.0 so that the two compare as the same place.
struct PositionKey {
  double x, y, z;
  bool operator==(const PositionKey&) const = default;
};

struct PositionHash {
  std::size_t operator()(const PositionKey& key) const {
    std::size_t seed = 0;
    for (double value : {key.x, key.y, key.z}) {
      std::uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      seed ^= std::hash<std::uint64_t>{}(bits) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
    }
    return seed;
  }
};

}  // namespace

Skeleton parse_obj_skeleton(std::string_view data, const std::string& path) {
  std::vector<SkeletonNode> nodes;
  std::vector<std::size_t> node_of_vertex;  // OBJ vertex (0-based) -> merged node
  std::unordered_map<PositionKey, std::size_t, PositionHash> node_at;
  std::vector<std::pair<std::size_t, std::size_t>> edges;

  LineScanner lines(data);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view rest = trim(line);
    const std::string_view keyword = next_word(rest);
    auto fail = [&](ErrorKind kind, const std::string& message) {
      throw Error(kind, message, path, lines.line_number());
    };
    if (keyword == "v") {
      double xyz[3];
      for (double& value : xyz) {
        const std::string_view field = next_word(rest);
        if (field.empty()) fail(ErrorKind::kFormat, "expected 'v x y z'");
        if (parse_number(field, value) == NumberStatus::kNotANumber)
          fail(ErrorKind::kFormat, "not a number: '" + std::string(quote_excerpt(field)) + "'");
        if (!std::isfinite(value)) fail(ErrorKind::kBadGeometry, "non-finite coordinate");
      }
      const PositionKey key{xyz[0] + 0.0, xyz[1] + 0.0, xyz[2] + 0.0};
      const auto [where, inserted] = node_at.emplace(key, nodes.size());
      if (inserted) {
        SkeletonNode node;
        node.position = {xyz[0], xyz[1], xyz[2]};
        nodes.push_back(node);
      }
      node_of_vertex.push_back(where->second);
    } else if (keyword == "l") {
      bool first = true;
      std::size_t previous = 0;
      for (std::string_view field = next_word(rest); !field.empty(); field = next_word(rest)) {
        // "l 3/7 4/8" carries texture indices after the slash; only the vertex counts.
        field = field.substr(0, field.find('/'));
        std::int64_t index = 0;
        if (!parse_integer(field, index) || index == 0)
          fail(ErrorKind::kFormat, "bad vertex index '" + std::string(quote_excerpt(field)) + "'");
        // Negative indices count back from the last vertex read so far.
        const std::int64_t count = static_cast<std::int64_t>(node_of_vertex.size());
        const std::int64_t zero_based = index > 0 ? index - 1 : count + index;
        if (zero_based < 0 || zero_based >= count)
          fail(ErrorKind::kFormat, "vertex index " + std::to_string(index) + " out of range (" +
                                       std::to_string(count) + " vertices so far)");
        const std::size_t node = node_of_vertex[static_cast<std::size_t>(zero_based)];
        if (!first) edges.emplace_back(previous, node);
        previous = node;
        first = false;
      }
    }
  }
  return skeleton_from_edges(std::move(nodes), edges, path);
}

}  // namespace geoskel::detail
