#pragma once

// A table of strings printed either as aligned text (the terminal) or as Markdown (RESULTS.md).

#include <ostream>
#include <string>
#include <vector>

namespace geoskel::bench {

struct TextTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  ///< lines printed under the table
};

/// Columns padded to their widest cell, the first two left-aligned, the others right-aligned.
void print_text(std::ostream& out, const TextTable& table);

/// A "### title" heading, a pipe table and the notes as a paragraph.
void print_markdown(std::ostream& out, const TextTable& table);

/// printf-style formatting into a std::string, for table cells.
std::string format_cell(const char* format, double value);

}  // namespace geoskel::bench
