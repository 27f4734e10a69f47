// Formats a skeleton as SWC: '#' header lines (tool, version, parameters), then one
// "id type x y z radius parent" line per node, ids from 1 in node order, parent -1 at a root.
// The type column is 0 ("undefined" in the SWC standard): the neuron compartment codes (soma,
// axon, dendrite) do not apply to skeletal curves of arbitrary shapes. Loop edges follow as
// "# loop A B" comment lines (SWC ids), which SWC readers skip.
#include "geoskel/version.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {

std::string format_swc(const Skeleton& skeleton, const Result* report) {
  std::string out;
  out += "# geoskel ";
  out += kVersion;
  out += " skeletal curves (Verroust & Lazarus 1999)\n";
  if (report != nullptr) out += "# params " + describe_params(report->params) + "\n";
  out += "# id type x y z radius parent\n";
  out.reserve(out.size() + skeleton.size() * 64);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const SkeletonNode& node = skeleton.nodes[i];
    append_number(out, i + 1);
    out += " 0 ";
    append_point(out, node.position);
    out += ' ';
    append_number(out, node.radius);
    out += ' ';
    append_number(out, node.parent < 0 ? std::int64_t{-1} : std::int64_t{node.parent} + 1);
    out += '\n';
  }
  // SWC has one parent per node, so a loop edge (a second way between two nodes) can only be
  // a comment: "# loop A B" with the SWC ids.
  for (const auto& [a, b] : skeleton.loop_edges) {
    out += "# loop ";
    append_number(out, std::int64_t{a} + 1);
    out += ' ';
    append_number(out, std::int64_t{b} + 1);
    out += '\n';
  }
  return out;
}

}  // namespace geoskel::detail
