#pragma once
// The reproduction record: from the results of the paper's scenes (schema/examples/paper, run by
// ghostflow_reproduce), one Markdown table of the paper's number, ours, the difference and our
// wall time for every figure and table entry we could run. The rows come from each result's
// accuracy comparisons against the paper, plus the entries that need two runs (Table I's box
// effect, Fig 3's time-step halving) and the trends the paper states (Tables II, III, V).
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace ghostflow::validation {

struct RecordRow {
  std::string entry;     // "Table III, beta 60, 64^3"
  std::string quantity;  // "area_change"
  std::string paper;     // as printed, e.g. "0.0013"
  std::string ours;
  std::string difference;  // "+12 %" or "+0.0003" (absolute where the paper's value is 0)
  double wall_s = -1;      // our run(s); < 0: not measured
  std::string job;         // example file stem(s)
};

// Results keyed by the example's file stem (e.g. "fig7_oblate_es_beta60_64"); a job that was not
// run is absent, and its entries are left out.
std::vector<RecordRow> record_rows(const std::map<std::string, nlohmann::json>& results);

// The Markdown table of the rows, one line per row under a header and separator.
std::string record_markdown(const std::vector<RecordRow>& rows);

}  // namespace ghostflow::validation
