#pragma once
// FFTW plan creation is not thread-safe; every planner call in the engine goes through this lock.
// Wisdom (load/save) lets the daemon keep MEASURE-quality plans between runs.
#include "sim/scene.hpp"

#include <mutex>
#include <string>

namespace ghostflow::sim {

std::mutex& fftw_planner_mutex();
unsigned fftw_flags(FftPlanning p);
// Bounds the planner's search (FFTW then keeps the best plan found so far): a job cannot be
// cancelled while its plans are being made, so that window must stay short. Call with the planner
// lock held, just before planning.
void fftw_bound_planning_time(FftPlanning p);
// Initialises FFTW's OpenMP threading once per process.
void fftw_init_threads_once();
bool fftw_load_wisdom(const std::string& path);
bool fftw_save_wisdom(const std::string& path);

}  // namespace ghostflow::sim
