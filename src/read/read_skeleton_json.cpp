// Reads geoskel's own skeleton JSON: {"nodes":[{"id","x","y","z","radius","level"}],
// "edges":[[parent_id, child_id]], ...}; "params" and any other keys are ignored.
#include <cmath>
#include <limits>
#include <unordered_map>

#include "geoskel/error.hpp"
#include "read/json_value.hpp"
#include "read/skeleton_from_links.hpp"
#include "read/skeleton_readers.hpp"

namespace geoskel::detail {
namespace {

class JsonSkeletonReader {
 public:
  explicit JsonSkeletonReader(const std::string& path) : path_(path) {}

  Skeleton read(const JsonValue& document) {
    if (document.type != JsonValue::Type::kObject) fail(document, "expected an object");
    const JsonValue* node_list = document.find("nodes");
    if (node_list == nullptr || node_list->type != JsonValue::Type::kArray)
      fail(document, "expected a \"nodes\" array");
    for (const JsonValue& node : node_list->items) read_node(node);

    std::vector<std::int64_t> parents(nodes_.size(), -1);
    if (const JsonValue* edges = document.find("edges")) {
      if (edges->type != JsonValue::Type::kArray) fail(*edges, "expected an \"edges\" array");
      for (const JsonValue& edge : edges->items) read_edge(edge, parents);
    }
    return order_parents_first(std::move(nodes_), parents, ids_, path_);
  }

 private:
  [[noreturn]] void fail(const JsonValue& where, const std::string& message) const {
    throw Error(ErrorKind::kFormat, message, path_, where.line);
  }

  double number(const JsonValue& object, const char* key, bool required, double fallback) const {
    const JsonValue* value = object.find(key);
    if (value == nullptr) {
      if (required) fail(object, std::string("node has no \"") + key + "\"");
      return fallback;
    }
    if (value->type != JsonValue::Type::kNumber)
      fail(*value, std::string("\"") + key + "\" is not a number");
    return value->number;
  }

  std::int64_t integer(const JsonValue& value) const {
    constexpr double kLimit = 9.0e15;  // integers beyond 2^53 are not exact in a double
    if (value.type != JsonValue::Type::kNumber || value.number != std::floor(value.number) ||
        std::fabs(value.number) > kLimit)
      fail(value, "expected an integer");
    return static_cast<std::int64_t>(value.number);
  }

  void read_node(const JsonValue& object) {
    if (object.type != JsonValue::Type::kObject) fail(object, "a node must be an object");
    const JsonValue* id = object.find("id");
    if (id == nullptr) fail(object, "node has no \"id\"");
    const std::int64_t id_value = integer(*id);
    if (!index_of_id_.emplace(id_value, nodes_.size()).second)
      fail(object, "duplicate node id " + std::to_string(id_value));
    SkeletonNode node;
    node.position = {number(object, "x", true, 0.0), number(object, "y", true, 0.0),
                     number(object, "z", true, 0.0)};
    node.radius = number(object, "radius", false, 0.0);
    const double level = number(object, "level", false, -1.0);
    if (level != std::floor(level) || level < -1.0 ||
        level > std::numeric_limits<std::int32_t>::max())
      fail(object, "\"level\" must be an integer from -1");
    node.level = static_cast<std::int32_t>(level);
    nodes_.push_back(node);
    ids_.push_back(id_value);
  }

  std::size_t index_of(const JsonValue& id) const {
    const std::int64_t value = integer(id);
    const auto found = index_of_id_.find(value);
    if (found == index_of_id_.end())
      fail(id, "edge names unknown node id " + std::to_string(value));
    return found->second;
  }

  void read_edge(const JsonValue& edge, std::vector<std::int64_t>& parents) const {
    if (edge.type != JsonValue::Type::kArray || edge.items.size() != 2)
      fail(edge, "an edge must be [parent_id, child_id]");
    const std::size_t parent = index_of(edge.items[0]);
    const std::size_t child = index_of(edge.items[1]);
    if (parents[child] >= 0 && parents[child] != static_cast<std::int64_t>(parent))
      fail(edge, "node " + std::to_string(ids_[child]) + " has two parents");
    parents[child] = static_cast<std::int64_t>(parent);
  }

  const std::string& path_;
  std::vector<SkeletonNode> nodes_;
  std::vector<std::int64_t> ids_;
  std::unordered_map<std::int64_t, std::size_t> index_of_id_;
};

}  // namespace

Skeleton parse_json_skeleton(std::string_view data, const std::string& path) {
  return JsonSkeletonReader(path).read(parse_json(data, path));
}

}  // namespace geoskel::detail
