#pragma once
// The time-series observables of a run, declared once: the name a job lists in outputs.series, the
// sample columns it records, their unit and meaning, how they are computed from the membrane at a
// sample time (record_observable), and the final values they give (the result's `final` block,
// the sweep table's quantities). The spec layer (outputs.series and its help), the diagnostics,
// the series endpoint, the final block and the sweep table all read this table; the job schema
// agrees with the spec layer's declarations (tests/schema). Adding an observable is one entry
// here and its case in record_observable.
#include "sim/membrane/capsule.hpp"
#include "sim/diagnostics/cross_section.hpp"
#include "sim/run/result_sink.hpp"
#include "sim/scene.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ghostflow::sim {

// The final value `key` is the last sample of `column` minus `offset` (a change for ratios, so
// that a relative error means something: 1.0012 vs 1.0013 is 8 %).
struct FinalValueRule {
  std::string column;
  std::string key;
  double offset = 0;
};

struct ObservableInfo {
  Observable id;
  std::string name;                  // in outputs.series
  std::vector<std::string> columns;  // sample fields, in order (some only where they apply)
  std::string unit;                  // of the columns; "" when dimensionless
  std::string help;                  // one line
  std::vector<FinalValueRule> finals;
  bool needs_section = false;        // cut from the shear-plane section through the centroid
};

const std::vector<ObservableInfo>& observables();
const ObservableInfo& info(Observable o);
std::optional<Observable> observable_named(std::string_view name);

// Columns capsule `capsule` of a scene records, in the registry's order (bending_energy only with
// bending), with their plain names.
std::vector<std::string> series_columns(const Scene& sc, std::size_t capsule = 0);

// The name of a column of capsule c in a sample: the plain name for capsule 0 (every one-capsule
// job), "name@c" otherwise; and back.
std::string capsule_column(const std::string& column, std::size_t capsule);
struct CapsuleColumn {
  std::string column;
  std::size_t capsule = 0;
};
CapsuleColumn split_capsule_column(const std::string& stored);
// A value of the result's `final` block: its key, what it is, and its range where it has one.
struct FinalValueInfo {
  std::string key;
  std::string help;
  std::optional<double> min, max;
};
// Every final value a result may carry: the observables' (the last sample of a column, as a change
// for ratios) and those of other outputs (tank_treading_period, strain_fraction_within_0.75pct), in
// a fixed order; and their keys.
const std::vector<FinalValueInfo>& final_values();
const std::vector<std::string>& final_value_keys();

// What a sample is computed from.
struct SampleContext {
  const Positions& x;
  const Capsule& capsule;             // triangles, reference areas, its terms
  double V0 = 0, A0 = 0;              // initial volume and reference area
  const SectionShape* section = nullptr;  // when some requested observable needs it
  std::vector<double>* scratch = nullptr; // element areas
  double membrane_phase_deg = 0;          // the membrane phase at this sample (membrane_phase.hpp)
};

// The columns of the energy observable that `terms` add into (force_term_kinds.hpp), in the order
// of the terms.
std::vector<std::string> energy_columns(const std::vector<const ForceTerm*>& terms);

// Adds the columns of observable `o` to `s`.
void record_observable(Observable o, const SampleContext& c, Sample& s);

}  // namespace ghostflow::sim
