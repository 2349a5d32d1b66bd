#pragma once
// A run's resumable state as bytes (checkpoint.hpp): what each stateful part of a run writes and
// reads back, in the same order. Doubles go bit for bit in the machine's byte order, so a resumed
// run continues from exactly the numbers it stopped at; a checkpoint is read back by the daemon
// that wrote it, and the header's format version and the run's shape (checkpoint.cpp) turn any
// other bytes into an error instead of a wrong state. The reader checks every length against what
// is left before it allocates.
#include "sim/types.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ghostflow::sim {

class StateWriter {
 public:
  void integer(std::int64_t v);
  void real(double v);
  void reals(const std::vector<double>& v);
  void positions(const Positions& x);
  void text(std::string_view s);
  void optional_real(const std::optional<double>& v);
  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* p, std::size_t n);
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}
  std::int64_t integer();
  double real();
  std::vector<double> reals();
  Positions positions();
  std::string text();
  std::optional<double> optional_real();
  // Throws unless every byte was read (a state written by another layout).
  void expect_end() const;

 private:
  void raw(void* p, std::size_t n);
  std::size_t count(std::size_t element_bytes);
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace ghostflow::sim
