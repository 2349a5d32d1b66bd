#pragma once
// Whether an SVG document is well-formed XML, checked by a real XML parser (Python's, in Debian's
// python3), so that a plot we write opens in any viewer.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace ghostflow::test {

inline bool svg_well_formed(const std::string& svg) {
  // Unique per process and call: ctest -j runs test cases side by side.
  static int calls = 0;
  const auto file = std::filesystem::temp_directory_path() /
                    ("ghostflow_test_svg_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".svg");
  std::ofstream(file) << svg;
  const std::string cmd = "/usr/bin/python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' " +
                          file.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::filesystem::remove(file);
  return rc == 0;
}

}  // namespace ghostflow::test
