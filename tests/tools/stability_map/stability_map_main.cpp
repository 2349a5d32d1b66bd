// ghostflow_stability_map: runs every cell of the stability map and prints the table of docs/results.md#the-stability-map,
// one row as each cell ends. A tool, not a test (the long test runs a sample of its cells).
#include "stability_map.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <string>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"the stability map: shape x beta x G x integrator on 32^3, dt auto"};
  double end = 0.5;
  long max_steps = 20000;
  int threads = 1;
  std::string shape;
  double reynolds = 0;
  app.add_option("--end", end, "gd*t each cell runs to");
  app.add_option("--max-steps", max_steps, "cells whose auto dt needs more steps are reported as refused");
  app.add_option("--threads", threads, "threads per cell");
  app.add_option("--reynolds", reynolds, "every cell at this Reynolds number (> 0: only euler runs)")->check(CLI::NonNegativeNumber);
  app.add_option("--shape", shape, "only this shape's cells")->check(CLI::IsMember({"sphere", "oblate", "biconcave"}));
  CLI11_PARSE(app, argc, argv);
  using namespace ghostflow::validation;
  const auto t0 = std::chrono::steady_clock::now();
  std::cout << markdown_header() << std::flush;
  const auto wanted = [&](ghostflow::sim::ShapeType t) {
    using ghostflow::sim::ShapeType;
    return shape.empty() || (shape == "sphere" && t == ShapeType::sphere) || (shape == "oblate" && t == ShapeType::spheroid) ||
           (shape == "biconcave" && t == ShapeType::biconcave);
  };
  for (const auto& cell : stability_map_cells(reynolds))
    if (wanted(cell.shape)) std::cout << markdown_row(cell, run_cell(cell, end, max_steps, threads)) << std::flush;
  std::cerr << "total " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  return 0;
}
