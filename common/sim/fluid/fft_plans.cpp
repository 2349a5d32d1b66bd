#include "sim/fluid/fft_plans.hpp"

#include <fftw3.h>

namespace ghostflow::sim {

std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

unsigned fftw_flags(FftPlanning p) {
  switch (p) {
    case FftPlanning::estimate: return FFTW_ESTIMATE;
    case FftPlanning::measure: return FFTW_MEASURE;
    case FftPlanning::patient: return FFTW_PATIENT;
  }
  return FFTW_MEASURE;
}

void fftw_bound_planning_time(FftPlanning p) {
  switch (p) {
    case FftPlanning::estimate: fftw_set_timelimit(FFTW_NO_TIMELIMIT); break;
    case FftPlanning::measure: fftw_set_timelimit(5.0); break;
    case FftPlanning::patient: fftw_set_timelimit(30.0); break;
  }
}

void fftw_init_threads_once() {
  static std::once_flag once;
  std::call_once(once, [] { fftw_init_threads(); });
}

bool fftw_load_wisdom(const std::string& path) {
  std::lock_guard lock(fftw_planner_mutex());
  return fftw_import_wisdom_from_filename(path.c_str()) != 0;
}

bool fftw_save_wisdom(const std::string& path) {
  std::lock_guard lock(fftw_planner_mutex());
  return fftw_export_wisdom_to_filename(path.c_str()) != 0;
}

}  // namespace ghostflow::sim
