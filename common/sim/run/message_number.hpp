#pragma once
// A number as the run's messages print it: three significant digits ("0.0735", "1.2e+03").
#include <sstream>
#include <string>

namespace ghostflow::sim {

inline std::string message_number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace ghostflow::sim
