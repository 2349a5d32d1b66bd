#pragma once
// Tables of text cells, laid out two ways: columns aligned with spaces for the terminal, and GitHub
// Markdown for a report or an issue. The commands decide what goes in the cells; this decides
// only where the characters go.
#include <string>
#include <vector>

namespace ghostflow::cli {

struct TextTable {
  std::vector<std::string> header;
  std::vector<bool> right;                    // per column: right-aligned (numbers); missing: left
  std::vector<std::vector<std::string>> rows;  // each as long as header (shorter rows are padded)
};

// Columns two spaces apart, no trailing blanks; a line per row after the header.
std::string aligned_text(const TextTable& t);
// | a | b | rows under a |---|---:| separator; '|' in a cell is escaped.
std::string markdown_text(const TextTable& t);

// "jobs 1-20 of 31 (--offset 20 for more)\n" when the page does not show all `total` items (or
// starts past the first); "" otherwise.
std::string page_footer(const std::string& noun, long offset, long shown, long total);

}  // namespace ghostflow::cli
