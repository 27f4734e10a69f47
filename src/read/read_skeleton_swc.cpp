// Reads an SWC skeleton: seven whitespace-separated columns "id type x y z radius parent" per
// line, '#' comments. Ids are any distinct positive integers and a parent may be listed after
// its child; the nodes are reordered parents-first where needed.
#include <cmath>
#include <unordered_map>

#include "geoskel/error.hpp"
#include "read/skeleton_from_links.hpp"
#include "read/skeleton_readers.hpp"
#include "read/text_scan.hpp"

namespace geoskel::detail {

Skeleton parse_swc_skeleton(std::string_view data, const std::string& path) {
  std::vector<SkeletonNode> nodes;
  std::vector<std::int64_t> ids;
  std::vector<std::int64_t> parent_ids;
  std::vector<std::int64_t> parent_lines;
  std::unordered_map<std::int64_t, std::size_t> index_of_id;

  LineScanner lines(data);
  std::string_view line;
  while (lines.next(line)) {
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    const std::int64_t line_number = lines.line_number();
    auto fail = [&](ErrorKind kind, const std::string& message) {
      throw Error(kind, message, path, line_number);
    };
    std::string_view fields[7];
    for (std::string_view& field : fields) {
      field = next_word(line);
      if (field.empty())
        fail(ErrorKind::kFormat, "expected 7 columns (id type x y z radius parent)");
    }
    std::int64_t id = 0;
    std::int64_t type = 0;
    std::int64_t parent = 0;
    if (!parse_integer(fields[0], id) || id < 0) fail(ErrorKind::kFormat, "bad node id");
    if (!parse_integer(fields[1], type)) fail(ErrorKind::kFormat, "bad node type");
    if (!parse_integer(fields[6], parent)) fail(ErrorKind::kFormat, "bad parent id");
    double values[4];  // x y z radius
    for (int k = 0; k < 4; ++k) {
      const std::string_view field = fields[2 + k];
      if (parse_number(field, values[k]) == NumberStatus::kNotANumber)
        fail(ErrorKind::kFormat, "not a number: '" + std::string(quote_excerpt(field)) + "'");
      if (!std::isfinite(values[k])) fail(ErrorKind::kBadGeometry, "non-finite value");
    }
    if (!index_of_id.emplace(id, nodes.size()).second)
      fail(ErrorKind::kFormat, "duplicate node id " + std::to_string(id));
    SkeletonNode node;
    node.position = {values[0], values[1], values[2]};
    node.radius = values[3];
    nodes.push_back(node);
    ids.push_back(id);
    parent_ids.push_back(parent);
    parent_lines.push_back(line_number);
  }

  // Parents may come later in the file, so ids are resolved once every line is read.
  std::vector<std::int64_t> parents(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (parent_ids[i] < 0) continue;  // -1 marks a root
    const auto found = index_of_id.find(parent_ids[i]);
    if (found == index_of_id.end())
      throw Error(ErrorKind::kFormat, "parent id " + std::to_string(parent_ids[i]) + " not found",
                  path, parent_lines[i]);
    parents[i] = static_cast<std::int64_t>(found->second);
  }
  return order_parents_first(std::move(nodes), parents, ids, path);
}

}  // namespace geoskel::detail
