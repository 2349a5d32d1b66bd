#include "final_values.hpp"

#include "sim/diagnostics/observables.hpp"

#include <cmath>

namespace ghostflow::wire {

namespace {

void put(FinalValues& f, const std::string& key, double v) {
  if (std::isfinite(v)) f.values[key] = v;
}

}  // namespace

std::optional<double> strain_fraction_within(const sim::StrainHistogram& h, double bound) {
  if (!(h.bin_width > 0)) return std::nullopt;
  const double edges = bound / h.bin_width - 0.5;  // bins |k| <= edges lie inside the bound
  if (std::abs(edges - std::round(edges)) > 1e-6) return std::nullopt;
  double inside = 0;
  for (std::size_t i = 0; i < h.centres.size() && i < h.weights.size(); ++i)
    if (std::abs(h.centres[i]) < bound) inside += h.weights[i];
  return inside;
}

std::optional<double> series_value_at(const sim::MemorySink& sink, const std::string& column, double t) {
  const auto& s = sink.samples;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (t < s[i].t || t > s[i + 1].t) continue;
    const auto a = s[i].values.find(column), b = s[i + 1].values.find(column);
    if (a == s[i].values.end() || b == s[i + 1].values.end()) return std::nullopt;
    const double w = s[i + 1].t > s[i].t ? (t - s[i].t) / (s[i + 1].t - s[i].t) : 0.0;
    return a->second + w * (b->second - a->second);
  }
  if (!s.empty() && std::abs(s.back().t - t) < 1e-9) {
    const auto v = s.back().values.find(column);
    if (v != s.back().values.end()) return v->second;
  }
  return std::nullopt;
}

FinalValues final_values(const sim::RunSummary& summary, const sim::MemorySink& sink, std::size_t capsule) {
  FinalValues f;
  if (!sink.samples.empty()) {
    const auto& last = sink.samples.back();
    f.t = last.t;
    // Each observable's final values (sim/observables.cpp), from the columns the run recorded.
    for (const auto& o : sim::observables())
      for (const auto& rule : o.finals)
        if (const auto it = last.values.find(sim::capsule_column(rule.column, capsule)); it != last.values.end())
          put(f, rule.key, it->second - rule.offset);
  } else {
    f.t = summary.final_t;
  }
  const auto& tt = capsule == 0 ? summary.tank_treading
                   : capsule < summary.capsules.size() ? summary.capsules[capsule].tank_treading
                                                        : std::optional<sim::TankTreading>();
  if (tt) put(f, "tank_treading_period", tt->period);
  // The last histogram, when it is the end's: one of outputs.histograms.times before the end is no
  // final value (nor comparable with Table IV's steady one).
  for (auto h = sink.histograms.rbegin(); h != sink.histograms.rend(); ++h)
    if (std::size_t(h->second.capsule) == capsule) {
      const bool at_end = std::abs(h->first - summary.final_t) <= 1e-9 * std::max(1.0, std::abs(summary.final_t));
      if (const auto within = strain_fraction_within(h->second, 0.0075); within && at_end)
        put(f, "strain_fraction_within_0.75pct", *within);
      break;
    }
  return f;
}

}  // namespace ghostflow::wire
