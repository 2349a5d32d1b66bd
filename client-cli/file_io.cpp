#include "file_io.hpp"

#include "commands.hpp"

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

namespace ghostflow::cli {

std::string read_input(const std::string& file) {
  std::ostringstream text;
  if (file == "-") {
    text << std::cin.rdbuf();
    return text.str();
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LocalError("cannot read '" + file + "': " + std::strerror(errno));
  text << in.rdbuf();
  return text.str();
}

void write_output(const std::string& file, const std::string& text) {
  if (file.empty()) {
    std::cout << text;
    std::cout.flush();
    return;
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw LocalError("cannot write '" + file + "': " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw LocalError("writing '" + file + "' failed: " + std::strerror(errno));
}

}  // namespace ghostflow::cli
