// Formats a skeleton as OBJ: "v x y z" per node, then "l parent child" per non-root node
// (1-based), then one "l a b" per loop edge. OBJ has no place for radii; the other formats
// carry them.
#include "geoskel/version.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {

std::string format_obj(const Skeleton& skeleton, const Result* report) {
  std::string out = "# geoskel ";
  out += kVersion;
  out += " skeletal curves (Verroust & Lazarus 1999)\n";
  if (report != nullptr) out += "# params " + describe_params(report->params) + "\n";
  out.reserve(out.size() + skeleton.size() * 64);
  for (const SkeletonNode& node : skeleton.nodes) {
    out += "v ";
    append_point(out, node.position);
    out += '\n';
  }
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (skeleton.nodes[i].parent < 0) continue;
    out += "l ";
    append_number(out, std::int64_t{skeleton.nodes[i].parent} + 1);
    out += ' ';
    append_number(out, i + 1);
    out += '\n';
  }
  for (const auto& [a, b] : skeleton.loop_edges) {
    out += "l ";
    append_number(out, std::int64_t{a} + 1);
    out += ' ';
    append_number(out, std::int64_t{b} + 1);
    out += '\n';
  }
  return out;
}

}  // namespace geoskel::detail
