// The table of force-term kinds (common/sim/membrane/force_term_kinds): every row builds the term it names,
// and a term of a test's own, added through its row alone, is seen by dt auto's rule of thumb,
// the energy observable and the paper gate.
#include "sim/membrane/force_term_kinds.hpp"

#include "sim/membrane/initial_mesh.hpp"
#include "sim/run/simulation.hpp"
#include "sim/membrane/membrane_forces.hpp"
#include "sim/diagnostics/observables.hpp"
#include "sim/reference/paper_reference.hpp"
#include "sim/time/time_step_choice.hpp"
#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace ghostflow::sim;

namespace {

// k/2 sum |x - x0|^2 over the capsule's nodes: a tether to the rest shape, as a wall or a trap
// would bring.
class Tether final : public ForceTerm {
 public:
  Tether(const TriMesh& rest, double k, std::size_t first) : k_(k), first_(first) {
    for (const auto& n : rest.nodes) x0_.push_back(n);
  }
  std::string name() const override { return "test_tether"; }
  void add_forces(const Positions& x, std::vector<Vec3>& f) override {
    for (std::size_t n = 0; n < x0_.size(); ++n) f[first_ + n] -= k_ * (x[first_ + n] - x0_[n]);
  }
  double energy(const Positions& x) const override {
    double E = 0;
    for (std::size_t n = 0; n < x0_.size(); ++n) E += 0.5 * k_ * (x[first_ + n] - x0_[n]).squaredNorm();
    return E;
  }

 private:
  double k_;
  std::size_t first_;
  std::vector<Vec3> x0_;
};

bool tether_on = false;  // the test's kind applies only while its test runs
constexpr double tether_k = 7.0;

void add_tether_kind_once() {
  static bool added = false;
  if (added) return;
  add_force_term_kind({"test_tether", [](const MembraneSpec&) { return tether_on; },
                       [](const TriMesh& mesh, const MembraneSpec&, int, std::size_t first) -> std::unique_ptr<ForceTerm> {
                         return std::make_unique<Tether>(mesh, tether_k, first);
                       },
                       [](const MembraneSpec&) { return tether_k; }, [](const MembraneSpec&) { return 0.0; },
                       [](const MembraneSpec&) { return 1 / tether_k; }, "energy", false});
  added = true;
}

}  // namespace

TEST_CASE("every force-term kind builds the term it names, and a membrane with all of them gets each", "[sim]") {
  Scene sc = ghostflow::test::sphere_scene(LawType::evans_skalak, 0.05, 16, 0.001, 0.01);
  sc.capsule().mesh.n = 8;
  MembraneSpec& m = sc.capsule().membrane;
  m.area_discretisation = AreaDiscretisation::node;
  m.bending.modulus = 0.01;
  m.global_area_modulus = 10;
  const auto meshes = build_capsule_meshes(sc);
  const MembraneForces forces(meshes, sc.capsules, 1);
  std::set<std::string> built;
  for (const ForceTerm* t : forces.capsule(0).terms()) built.insert(t->name());
  for (const auto& kind : force_term_kinds()) {
    INFO(kind.name);
    CHECK(kind.applies != nullptr);
    CHECK(kind.build != nullptr);
    CHECK(kind.time_scale(m) > 0);
    CHECK(kind.in_plane_stiffness(m) >= 0);
    CHECK(kind.bending_stiffness(m) >= 0);
    if (kind.applies(m)) CHECK(built.count(kind.name) == 1);
  }
  CHECK(built == std::set<std::string>{"elastic", "nodal_area", "bending", "global_area"});
  // The energy columns: the in-plane terms add into "energy", bending into its own.
  CHECK(energy_columns(forces.capsule(0).terms()) == std::vector<std::string>{"energy", "bending_energy"});
}

TEST_CASE("a force term added through its kind's row alone is seen by dt auto, the energy observable and the paper gate",
          "[sim]") {
  add_tether_kind_once();
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.001, 0.01);
  sc.capsule().mesh.n = 8;
  const double h = sc.domain.box / sc.domain.grid;
  const double without = rule_of_thumb_explicit_limit(sc);
  const double tau_without = membrane_time_scale(sc);
  tether_on = true;
  // dt auto's rule: its stiffness adds to the law's (41 h over the sum), and its time scale counts.
  const double shear = shear_modulus_in_law_units(sc.capsule().membrane) / sc.capsule().membrane.G;
  const double area = area_modulus_in_law_units(sc.capsule().membrane) / sc.capsule().membrane.G;
  CHECK(rule_of_thumb_explicit_limit(sc) == Approx(41 * h / (area + shear + tether_k)));
  CHECK(rule_of_thumb_explicit_limit(sc) < without);
  CHECK(membrane_time_scale(sc) == Approx(std::min(tau_without, 1 / tether_k)));

  // The energy observable: its energy is in the "energy" column with the law's.
  const auto meshes = build_capsule_meshes(sc);
  const MembraneForces forces(meshes, sc.capsules, 1);
  const Capsule& capsule = forces.capsule(0);
  REQUIRE(capsule.term("test_tether") != nullptr);
  Positions x(meshes[0].nodes.begin(), meshes[0].nodes.end());
  for (auto& p : x) p *= 1.01;  // stretched: both the law and the tether store energy
  const double law = capsule.term("elastic")->energy(x), tether = capsule.term("test_tether")->energy(x);
  CHECK(tether > 0);
  CHECK(capsule.energy(x, "energy") == Approx(law + tether));

  // The paper gate: its values describe no membrane with this term.
  Scene paper;
  paper.capsule().shape.type = ShapeType::spheroid;
  paper.capsule().shape.aspect = 0.5;
  paper.capsule().shape.tilt_deg = 45;
  paper.capsule().shape.reference_radius = ReferenceRadius::equal_area;
  paper.capsule().membrane.law = LawType::evans_skalak;
  paper.capsule().membrane.G = 0.03;
  paper.capsule().membrane.beta = 60;
  paper.domain.grid = 64;
  CHECK(paper_values_for(paper).empty());
  tether_on = false;
  CHECK_FALSE(paper_values_for(paper).empty());
  CHECK(rule_of_thumb_explicit_limit(sc) == without);
}
