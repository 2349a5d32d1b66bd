#include "text_table.hpp"

#include <algorithm>

namespace ghostflow::cli {

namespace {

bool is_right(const TextTable& t, std::size_t c) { return c < t.right.size() && t.right[c]; }

std::string cell(const std::vector<std::string>& row, std::size_t c) { return c < row.size() ? row[c] : std::string(); }

}  // namespace

std::string aligned_text(const TextTable& t) {
  const std::size_t n = t.header.size();
  std::vector<std::size_t> width(n, 0);
  const auto measure = [&](const std::vector<std::string>& r) {
    for (std::size_t c = 0; c < n; ++c) width[c] = std::max(width[c], cell(r, c).size());
  };
  measure(t.header);
  for (const auto& r : t.rows) measure(r);

  std::string out;
  const auto emit = [&](const std::vector<std::string>& r, bool header) {
    std::string line;
    for (std::size_t c = 0; c < n; ++c) {
      const std::string text = cell(r, c);
      const std::string pad(width[c] - text.size(), ' ');
      // Headers stay left so that they read as words; numbers line up on their last digit.
      line += !header && is_right(t, c) ? pad + text : text + pad;
      if (c + 1 < n) line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  };
  emit(t.header, true);
  for (const auto& r : t.rows) emit(r, false);
  return out;
}

std::string markdown_text(const TextTable& t) {
  const auto escape = [](const std::string& s) {
    std::string e;
    for (char ch : s) {
      if (ch == '|') e += '\\';
      e += ch == '\n' ? ' ' : ch;  // a newline would end the table row
    }
    return e;
  };
  const std::size_t n = t.header.size();
  const auto line = [&](const std::vector<std::string>& r) {
    std::string s = "|";
    for (std::size_t c = 0; c < n; ++c) s += " " + escape(cell(r, c)) + " |";
    return s + "\n";
  };
  std::string out = line(t.header);
  out += "|";
  for (std::size_t c = 0; c < n; ++c) out += is_right(t, c) ? " ---: |" : " --- |";
  out += "\n";
  for (const auto& r : t.rows) out += line(r);
  return out;
}

std::string page_footer(const std::string& noun, long offset, long shown, long total) {
  const long shown_to = offset + shown;
  if (total <= shown_to && offset <= 0) return {};
  return noun + " " + std::to_string(offset + 1) + "-" + std::to_string(shown_to) + " of " + std::to_string(total) +
         (total > shown_to ? " (--offset " + std::to_string(shown_to) + " for more)" : "") + "\n";
}

}  // namespace ghostflow::cli
