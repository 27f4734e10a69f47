// Formats a skeleton as ascii PLY: a vertex element (double x, y, z, radius) and an edge element
// (int vertex1, vertex2: the 0-based parent and child of every non-root node, then the two ends
// of every loop edge). Ascii, because
// skeletons are small and the file stays readable; the classic type names ("double", "int")
// because every PLY reader knows them.
#include "geoskel/version.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {

std::string format_skeleton_ply(const Skeleton& skeleton, const Result* report) {
  std::size_t edge_count = skeleton.loop_edges.size();
  for (const SkeletonNode& node : skeleton.nodes)
    if (node.parent >= 0) ++edge_count;

  std::string out = "ply\nformat ascii 1.0\ncomment geoskel ";
  out += kVersion;
  out += " skeletal curves (Verroust & Lazarus 1999)\n";
  if (report != nullptr) out += "comment params " + describe_params(report->params) + "\n";
  out += "element vertex ";
  append_number(out, skeleton.size());
  out += "\nproperty double x\nproperty double y\nproperty double z\nproperty double radius\n";
  out += "element edge ";
  append_number(out, edge_count);
  out += "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  out.reserve(out.size() + skeleton.size() * 72);
  for (const SkeletonNode& node : skeleton.nodes) {
    append_point(out, node.position);
    out += ' ';
    append_number(out, node.radius);
    out += '\n';
  }
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (skeleton.nodes[i].parent < 0) continue;
    append_number(out, skeleton.nodes[i].parent);
    out += ' ';
    append_number(out, i);
    out += '\n';
  }
  for (const auto& [a, b] : skeleton.loop_edges) {
    append_number(out, a);
    out += ' ';
    append_number(out, b);
    out += '\n';
  }
  return out;
}

}  // namespace geoskel::detail
