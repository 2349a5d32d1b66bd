#pragma once
// The numbers Eggleton & Popel (1998) print for their scenes, so that a job which runs one of the
// paper's scenes can report its difference from the published value (the `paper` reference of a
// result's accuracy block) and the reproduction record can be built from the same table.
//
// A published number belongs to a scene: shape, law, G, beta, grid, membrane mesh and box must all
// agree (the time step need not: the paper does not print it for its stiffest ghosts). Quantities
// are named as in a result's "final" block (wire/final_values.hpp):
//   taylor_D, area_change (A/A0 - 1), volume_change (V/V0 - 1), element_area_max_change and
//   element_area_min_change ((E/E0)max - 1, (E/E0)min - 1), strain_fraction_within_0.75pct (the
//   area fraction with |E/E0 - 1| < 0.75 %, Table IV's first column), tank_treading_period, and
//   linear_theory_error: the paper's own relative difference of D from linear theory at the end of
//   the run (Figs 2 and 3), to set beside ours.
#include "sim/scene.hpp"

#include <string>
#include <vector>

namespace ghostflow::sim {

struct PaperValue {
  std::string quantity;
  double value = 0;
  double t = -1;       // gamma_dot*t the value belongs to; < 0: the steady state, read at the end
  std::string source;  // "Table III, beta 60, 64^3"
  // A steady value is only compared with a run that lasted at least this long (the paper's runs
  // reached their steady state by then; a shorter run of the same scene is still transient).
  double steady_after = 0;
};

// Every published value for this scene (empty when the paper has none).
std::vector<PaperValue> paper_values_for(const Scene& scene);

// What the paper's printed text gets wrong or leaves out for these values, once, for docs/results.md
// and a result's note.
inline constexpr const char* paper_reference_caveats =
    "Table IV's row printed '10, 64^3' is beta 100 on 64^3 (the rows run 60 at 32/64/128, 80, 100 at "
    "32/64/128); the paper's 'steady' values are compared with ours at the end of the run; Fig 6's "
    "128^3 difference (printed 20.15 %, at gd*t = 0.5) is not used: it is not a steady value.";

}  // namespace ghostflow::sim
