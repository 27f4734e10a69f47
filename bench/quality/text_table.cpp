#include "text_table.hpp"

#include <algorithm>
#include <cstdio>

namespace geoskel::bench {

void print_text(std::ostream& out, const TextTable& table) {
  std::vector<std::size_t> width(table.header.size(), 0);
  auto widen = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) {
      width[c] = std::max(width[c], row[c].size());
    }
  };
  widen(table.header);
  for (const auto& row : table.rows) widen(row);
  auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      out << (c == 0 ? "" : "  ") << (c < 2 ? row[c] + pad : pad + row[c]);
    }
    out << "\n";
  };
  out << "\n== " << table.title << " ==\n";
  line(table.header);
  for (const auto& row : table.rows) line(row);
  for (const auto& note : table.notes) out << note << "\n";
  out.flush();
}

void print_markdown(std::ostream& out, const TextTable& table) {
  out << "\n### " << table.title << "\n\n|";
  for (const auto& cell : table.header) out << " " << cell << " |";
  out << "\n|";
  for (std::size_t c = 0; c < table.header.size(); ++c) out << (c < 2 ? "---|" : "---:|");
  out << "\n";
  for (const auto& row : table.rows) {
    out << "|";
    for (const auto& cell : row) out << " " << cell << " |";
    out << "\n";
  }
  if (!table.notes.empty()) {
    out << "\n";
    for (const auto& note : table.notes) out << note << "\n";
  }
}

std::string format_cell(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace geoskel::bench
