#pragma once
// The quantities a run ends with, read off what it sent to its sink: the last sample of each series
// column, the tank-treading period, the last strain histogram. They are the "final" block of a
// result, the columns of a sweep's table and what the accuracy block compares with its references.
// Only what the job asked for is there: a job without an area series has no area_change. The
// rules for series columns are declared with the observables (sim/observables.hpp):
//   taylor_D, inclination_deg                      last sample
//   area_change, volume_change                     A/A0 - 1, V/V0 - 1 (a change, so that a relative
//   element_area_max_change, _min_change           error means something: 1.0012 vs 1.0013 is 8 %)
//   tank_treading_period                           gd*tau, eqs 35-37
//   strain_fraction_within_0.75pct                 area fraction with |E/E0 - 1| < 0.75 % (Table IV)
#include "sim/run/result_sink.hpp"
#include "sim/run/simulation.hpp"

#include <map>
#include <optional>
#include <string>

namespace ghostflow::wire {

struct FinalValues {
  double t = 0;                          // gd*t of the last sample
  std::map<std::string, double> values;  // finite values only
};

// Capsule `capsule`'s final values (0: the only one of a one-capsule job).
FinalValues final_values(const sim::RunSummary& summary, const sim::MemorySink& sink, std::size_t capsule = 0);

// A series column (its stored name: capsule_column) at time t, linearly interpolated between
// samples; nothing outside the samples.
std::optional<double> series_value_at(const sim::MemorySink& sink, const std::string& column, double t);

// The area fraction of a histogram with |E/E0 - 1| below `bound`, when its bin edges fall on the
// bound (bins are centred at zero: edges at (k + 1/2) w); nothing otherwise.
std::optional<double> strain_fraction_within(const sim::StrainHistogram& h, double bound);

}  // namespace ghostflow::wire
