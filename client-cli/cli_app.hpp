#pragma once
// The command line of `ghostflow`: subcommands, their options and checks, declared with CLI11.
// Kept apart from main() so that tests can parse argument lists without running anything.
#include "cli_options.hpp"

#include <iostream>

namespace ghostflow::cli {

inline constexpr int parsed_ok = -1;

// Fills `o` from argv. Returns parsed_ok when a command should run; otherwise the exit status to
// leave with (0 after --help, exit_code::usage after a mistake, reported on `err`).
int parse_command_line(int argc, const char* const* argv, CliOptions& o, std::ostream& out = std::cout,
                       std::ostream& err = std::cerr);

}  // namespace ghostflow::cli
