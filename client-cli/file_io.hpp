#pragma once
#include <string>

namespace ghostflow::cli {

// Whole file, or stdin for "-".
std::string read_input(const std::string& file);
// Writes `text` to `file`, or to stdout when `file` is empty.
void write_output(const std::string& file, const std::string& text);

}  // namespace ghostflow::cli
