#include "sim/reference/paper_reference.hpp"

#include "sim/membrane/force_term_kinds.hpp"

#include <cmath>
#include <optional>

namespace ghostflow::sim {

namespace {

// The scene a published number belongs to. Only what changes the answer is matched.
struct PaperScene {
  ShapeType shape;
  LawType law;
  double G;
  std::optional<double> beta;  // Evans-Skalak only
  int grid;
  int mesh_n = 36;             // the paper's 7,778-node mesh
  double box = 4.0;
  ReferenceRadius radius = ReferenceRadius::equal_volume;
  std::vector<PaperValue> values;
  std::optional<double> tilt_deg = std::nullopt;  // where the value depends on the initial angle
};

// The paper's flows are Stokes-like (Re ~ 5e-4 for ghosts); its quadratic law is eq 15 with the
// neo-Hookean coefficients of eq 23.
constexpr double max_paper_reynolds = 1e-2;

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

bool matches(const PaperScene& p, const Scene& s) {
  if (s.capsules.size() != 1) return false;  // the paper simulates one cell
  const CapsuleSpec& c = s.capsule();
  if (c.shape.type != p.shape || c.membrane.law != p.law || !same(c.membrane.G, p.G)) return false;
  if (p.beta && !same(c.membrane.beta, *p.beta)) return false;
  if (s.domain.grid != p.grid || c.mesh.n != p.mesh_n || !same(s.domain.box, p.box)) return false;
  if (s.flow.reynolds > max_paper_reynolds) return false;
  // The paper's membranes have only the terms its equations describe (no bending stiffness, no
  // global area penalty, the area term on the elements, eq 12), and no prestress.
  for (const ForceTermKind* kind : kinds_of(c.membrane))
    if (!kind->paper_values_apply) return false;
  if (c.membrane.inflation > 0) return false;
  if (p.tilt_deg && !same(c.shape.tilt_deg, *p.tilt_deg)) return false;
  if (p.law == LawType::quadratic &&
      !(std::abs(c.membrane.alpha[0]) < 1e-12 && same(c.membrane.alpha[1], 2.0 / 3) && same(c.membrane.alpha[2], 1.0 / 3)))
    return false;
  // The paper's spheroids are 2:1 oblate; a sphere's reference radius is the same either way.
  if (p.shape == ShapeType::spheroid && (!same(c.shape.aspect, 0.5) || c.shape.reference_radius != p.radius))
    return false;
  return true;
}

std::string grid_text(int n) { return std::to_string(n) + "^3"; }

// Table II: the Evans-Skalak sphere, beta 10, 64^3, at five G.
// Their steady state: Fig 4 shows every G settled by gd*t ~ 2.
void add_table_ii(std::vector<PaperScene>& t) {
  struct Row { double G, A, emax, emin, V; };
  for (const Row r : {Row{0.01, 1.0002, 1.007, 0.9917, 1.000}, Row{0.05, 1.006, 1.033, 0.9764, 0.9994},
                      Row{0.1, 1.019, 1.048, 0.9907, 0.9987}, Row{0.2, 1.042, 1.078, 1.006, 0.9984},
                      Row{0.5, 1.087, 1.158, 1.024, 0.9986}}) {
    const std::string src = "Table II, G " + std::to_string(r.G).substr(0, 4);
    t.push_back({ShapeType::sphere, LawType::evans_skalak, r.G, 10.0, 64, 36, 4.0, ReferenceRadius::equal_volume,
                 {{"area_change", r.A - 1, -1, src, 2.0},
                  {"element_area_max_change", r.emax - 1, -1, src, 2.0},
                  {"element_area_min_change", r.emin - 1, -1, src, 2.0},
                  {"volume_change", r.V - 1, -1, src, 2.0}}});
  }
}

// Tables III, IV (first column) and V: the 2:1 oblate ghost, G 0.03, radius of equal area.
// A row without a grid in the paper is 64^3.
void add_tables_iii_to_v(std::vector<PaperScene>& t) {
  struct Row { double beta; int grid; double A, emax, emin, V, within, period; };
  const Row rows[] = {
      {10, 64, 1.0046, 1.0317, 0.9761, 0.998, 0.6725, 22.9},  {20, 64, 1.0029, 1.0372, 0.9730, 0.998, 0.7731, 21.7},
      {40, 64, 1.0018, 1.0330, 0.9698, 0.998, 0.8263, 19.6},  {60, 32, 1.0012, 1.0339, 0.9738, 0.998, 0.7627, 20.2},
      {60, 64, 1.0013, 1.0290, 0.9754, 0.998, 0.8629, 18.7},  {60, 128, 1.0016, 1.0133, 0.9880, 0.999, 0.9897, 16.5},
      {80, 64, 1.0010, 1.0240, 0.9783, 0.998, 0.9023, 18.0},  {100, 32, 1.0008, 1.0300, 0.9731, 0.998, 0.7953, 18.6},
      {100, 64, 1.0007, 1.0425, 0.9554, 0.998, 0.7204, 17.4}, {100, 128, 1.0010, 1.0243, 0.9762, 0.998, 0.9577, 16.1},
  };
  constexpr double steady = 5.0;  // the ghosts settle by gd*t ~ 3 (Fig 7a)
  for (const Row& r : rows) {
    const std::string at = ", beta " + std::to_string(int(r.beta)) + ", " + grid_text(r.grid);
    t.push_back({ShapeType::spheroid, LawType::evans_skalak, 0.03, r.beta, r.grid, 36, 4.0, ReferenceRadius::equal_area,
                 {{"area_change", r.A - 1, -1, "Table III" + at, steady},
                  {"element_area_max_change", r.emax - 1, -1, "Table III" + at, steady},
                  {"element_area_min_change", r.emin - 1, -1, "Table III" + at, steady},
                  {"volume_change", r.V - 1, -1, "Table III" + at, steady},
                  {"strain_fraction_within_0.75pct", r.within, -1, "Table IV" + at, steady},
                  {"tank_treading_period", r.period, -1, "Table V" + at, steady}}});
  }
}

// Figs 5 and 6: the 2:1 oblate with the quadratic law and neo-Hookean coefficients (radius of equal
// volume). The steady D on 64^3 is 0.3865; 32^3 is 3.1 % lower, the 100-mesh 0.15 % higher.
void add_figs_5_6(std::vector<PaperScene>& t) {
  constexpr double d64 = 0.3865, steady = 1.0;  // D levels off by gd*t ~ 0.8 (Fig 6)
  t.push_back({ShapeType::spheroid, LawType::quadratic, 0.025, std::nullopt, 64, 36, 4.0, ReferenceRadius::equal_volume,
               {{"taylor_D", d64, -1, "Fig 6, steady D on 64^3", steady}}, 45.0});
  t.push_back({ShapeType::spheroid, LawType::quadratic, 0.025, std::nullopt, 32, 36, 4.0, ReferenceRadius::equal_volume,
               {{"taylor_D", d64 * (1 - 0.031), -1, "Fig 6, 32^3: 3.1 % below 0.3865", steady}}, 45.0});
  t.push_back({ShapeType::spheroid, LawType::quadratic, 0.025, std::nullopt, 64, 100, 4.0, ReferenceRadius::equal_volume,
               {{"taylor_D", d64 * (1 + 0.0015), -1, "Fig 6, 60,002-node mesh: 0.15 % above 0.3865", steady}}, 45.0});
  t.push_back({ShapeType::spheroid, LawType::quadratic, 0.1, std::nullopt, 64, 36, 4.0, ReferenceRadius::equal_volume,
               {{"taylor_D", 0.45, 0.7, "Fig 5, G 0.1 at gd*t 0.7 (boundary elements: 0.50)"}}, 45.0});
}

// Figs 2 and 3: the paper's own difference of D from linear theory at the end of the run.
void add_linear_theory_errors(std::vector<PaperScene>& t) {
  t.push_back({ShapeType::sphere, LawType::neo_hookean, 0.0125, std::nullopt, 32, 36, 4.0, ReferenceRadius::equal_volume,
               {{"linear_theory_error", 0.030, -1, "Fig 2, G 0.0125, 32^3"}}});
  t.push_back({ShapeType::sphere, LawType::neo_hookean, 0.025, std::nullopt, 32, 36, 4.0, ReferenceRadius::equal_volume,
               {{"linear_theory_error", 0.0021, -1, "Fig 2, G 0.025, 32^3"}}});
  t.push_back({ShapeType::sphere, LawType::evans_skalak, 0.01, 10.0, 32, 36, 4.0, ReferenceRadius::equal_volume,
               {{"linear_theory_error", 0.061, 0.292, "Fig 3, 32^3 at gd*t 0.292"}}});
  t.push_back({ShapeType::sphere, LawType::evans_skalak, 0.01, 10.0, 64, 36, 4.0, ReferenceRadius::equal_volume,
               {{"linear_theory_error", 0.0020, 0.292, "Fig 3, 64^3 at gd*t 0.292"}}});
}

const std::vector<PaperScene>& table() {
  static const std::vector<PaperScene> t = [] {
    std::vector<PaperScene> v;
    add_table_ii(v);
    add_tables_iii_to_v(v);
    add_figs_5_6(v);
    add_linear_theory_errors(v);
    return v;
  }();
  return t;
}

}  // namespace

std::vector<PaperValue> paper_values_for(const Scene& scene) {
  std::vector<PaperValue> out;
  for (const auto& p : table())
    if (matches(p, scene)) out.insert(out.end(), p.values.begin(), p.values.end());
  return out;
}

}  // namespace ghostflow::sim
