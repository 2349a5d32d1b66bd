// client-cli/text_table: the same cells as aligned columns for the terminal and as a GitHub
// Markdown table, and the paging line under a list.
#include "text_table.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::cli;

TEST_CASE("aligned columns: two spaces apart, numbers on their last digit, no trailing blanks", "[cli][table]") {
  const TextTable t{{"ID", "NAME", "WALL"}, {false, false, true}, {{"1", "quick", "1.5"}, {"12", "x", "123"}}};
  CHECK(aligned_text(t) ==
        "ID  NAME   WALL\n"
        "1   quick   1.5\n"
        "12  x       123\n");
  // A short row is padded; the last column never leaves spaces behind.
  const TextTable s{{"A", "B"}, {}, {{"long cell"}}};
  CHECK(aligned_text(s) == "A          B\nlong cell\n");
}

TEST_CASE("Markdown: header, a separator with alignment, a line per row, pipes escaped", "[cli][table]") {
  const TextTable t{{"ID", "N"}, {false, true}, {{"a|b", "1"}, {"c", "22"}}};
  CHECK(markdown_text(t) ==
        "| ID | N |\n"
        "| --- | ---: |\n"
        "| a\\|b | 1 |\n"
        "| c | 22 |\n");
}

TEST_CASE("the paging line says which items show and how to see more", "[cli][table]") {
  CHECK(page_footer("jobs", 0, 20, 31) == "jobs 1-20 of 31 (--offset 20 for more)\n");
  CHECK(page_footer("sweeps", 20, 11, 31) == "sweeps 21-31 of 31\n");
  CHECK(page_footer("jobs", 0, 5, 5) == "");
}
