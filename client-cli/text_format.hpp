#pragma once
// How numbers and durations read in the terminal: short, and the same everywhere in the client.
#include <string>

namespace ghostflow::cli {

std::string format_number(double v, int significant = 4);  // "0.01234", "1.5e+04"
std::string format_count(double v);                         // "12345"
std::string format_percent(double fraction, int decimals = 1);  // 0.4213 -> "42.1 %"
// Seconds as "0.42 s", "42 s", "3:07", "1:02:03": precise when short, readable when long.
std::string format_duration(double seconds);
// Seconds as a plain number for columns headed "(s)" and for comparing runs: "0.0421", "12.3",
// "1234" (three significant digits, but no exponent for long runs).
std::string format_seconds(double seconds);

}  // namespace ghostflow::cli
