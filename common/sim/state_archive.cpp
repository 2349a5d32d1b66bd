#include "sim/state_archive.hpp"

#include <cstring>
#include <stdexcept>

namespace ghostflow::sim {

void StateWriter::raw(const void* p, std::size_t n) {
  if (n > 0) bytes_.append(static_cast<const char*>(p), n);
}
void StateWriter::integer(std::int64_t v) { raw(&v, sizeof v); }
void StateWriter::real(double v) { raw(&v, sizeof v); }

void StateWriter::reals(const std::vector<double>& v) {
  integer(std::int64_t(v.size()));
  raw(v.data(), v.size() * sizeof(double));
}

void StateWriter::positions(const Positions& x) {
  integer(std::int64_t(x.size()));
  for (const Vec3& p : x) raw(p.data(), 3 * sizeof(double));
}

void StateWriter::text(std::string_view s) {
  integer(std::int64_t(s.size()));
  raw(s.data(), s.size());
}

void StateWriter::optional_real(const std::optional<double>& v) {
  integer(v ? 1 : 0);
  if (v) real(*v);
}

void StateReader::raw(void* p, std::size_t n) {
  if (n > bytes_.size() - at_) throw std::runtime_error("checkpoint state is truncated");
  if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not get
  std::memcpy(p, bytes_.data() + at_, n);
  at_ += n;
}

std::int64_t StateReader::integer() {
  std::int64_t v = 0;
  raw(&v, sizeof v);
  return v;
}

double StateReader::real() {
  double v = 0;
  raw(&v, sizeof v);
  return v;
}

std::size_t StateReader::count(std::size_t element_bytes) {
  const std::int64_t n = integer();
  if (n < 0 || std::uint64_t(n) > (bytes_.size() - at_) / element_bytes)
    throw std::runtime_error("checkpoint state is truncated (a length past its end)");
  return std::size_t(n);
}

std::vector<double> StateReader::reals() {
  std::vector<double> v(count(sizeof(double)));
  raw(v.data(), v.size() * sizeof(double));
  return v;
}

Positions StateReader::positions() {
  Positions x(count(3 * sizeof(double)));
  for (Vec3& p : x) raw(p.data(), 3 * sizeof(double));
  return x;
}

std::string StateReader::text() {
  std::string s(count(1), '\0');
  raw(s.data(), s.size());
  return s;
}

std::optional<double> StateReader::optional_real() {
  if (integer() == 0) return std::nullopt;
  return real();
}

void StateReader::expect_end() const {
  if (at_ != bytes_.size()) throw std::runtime_error("checkpoint state has trailing bytes (written by another layout)");
}

}  // namespace ghostflow::sim
