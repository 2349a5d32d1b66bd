#include "jobs/wisdom_file.hpp"

#include "store/fft_plan_table.hpp"

#include "sim/fluid/fft_plans.hpp"

#include <spdlog/spdlog.h>

namespace ghostflow::server {

bool load_wisdom(const std::filesystem::path& file) {
  // Wisdom records the planner's set of algorithms; the threaded ones exist only after
  // fftw_init_threads, and wisdom saved with them does not import into a planner without them.
  sim::fftw_init_threads_once();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    spdlog::info("fftw.wisdom none yet file={}", file.string());
    return false;
  }
  if (sim::fftw_load_wisdom(file.string())) {
    spdlog::info("fftw.wisdom loaded file={}", file.string());
    return true;
  }
  spdlog::warn("fftw.wisdom unreadable, ignored (it is rewritten after the next job) file={}", file.string());
  return false;
}

void forget_fft_plans_unless(Database& db, bool wisdom_usable, const std::filesystem::path& wisdom_file) {
  if (wisdom_usable) return;
  forget_fft_plans(db);
  spdlog::info("fftw.planned_grids_forgotten file={} (no usable wisdom file)", wisdom_file.string());
}

void save_wisdom(const std::filesystem::path& file, const std::string& writer) {
  auto tmp = file;
  tmp += ".tmp-" + writer;
  std::error_code ec;
  sim::fftw_init_threads_once();
  if (std::filesystem::exists(file, ec)) sim::fftw_load_wisdom(file.string());  // FFTW adds it to its own
  if (sim::fftw_save_wisdom(tmp.string())) std::filesystem::rename(tmp, file, ec);
  else ec = std::make_error_code(std::errc::io_error);
  if (ec) {
    spdlog::warn("fftw.wisdom not saved file={} error=\"{}\"", file.string(), ec.message());
    std::filesystem::remove(tmp, ec);
  }
}

}  // namespace ghostflow::server
