// A minimal JSON document model and parser, just enough to read geoskel's own skeleton JSON
// back. No JSON library is packaged for the project's dependency set (Debian dev packages) and
// the format is small, so a hand-written recursive-descent parser is the lighter choice.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace geoskel::detail {

struct JsonValue {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> items;                            ///< kArray
  std::vector<std::pair<std::string, JsonValue>> members;  ///< kObject, in file order
  std::int64_t line = 0;  ///< 1-based line where the value starts, for error messages

  // Declared here, defined after the class: an implicit destructor would be defined at the
  // closing brace, where the pair in `members` is still incomplete, which clang with
  // libstdc++ refuses.
  JsonValue() = default;
  JsonValue(const JsonValue&) = default;
  JsonValue(JsonValue&&) noexcept = default;
  JsonValue& operator=(const JsonValue&) = default;
  JsonValue& operator=(JsonValue&&) noexcept = default;
  ~JsonValue();

  /// The first member called `key` of an object, or nullptr.
  const JsonValue* find(std::string_view key) const;
};

inline JsonValue::~JsonValue() = default;

inline const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& [name, value] : members)
    if (name == key) return &value;
  return nullptr;
}

/// Parses a whole JSON text (RFC 8259). Throws Error(kFormat) with the line number on a syntax
/// error, and on nesting deeper than 256 levels (so a hostile file cannot exhaust the stack).
JsonValue parse_json(std::string_view text, const std::string& path);

}  // namespace geoskel::detail
