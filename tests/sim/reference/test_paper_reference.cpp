// The paper's published numbers are attached to exactly the scene they belong to, and to no other.
#include "sim/reference/paper_reference.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace ghostflow::sim;

namespace {

Scene oblate_ghost(double beta, int grid) {
  Scene s;
  s.capsule().shape.type = ShapeType::spheroid;
  s.capsule().shape.aspect = 0.5;
  s.capsule().shape.tilt_deg = 45;
  s.capsule().shape.reference_radius = ReferenceRadius::equal_area;
  s.capsule().membrane.law = LawType::evans_skalak;
  s.capsule().membrane.G = 0.03;
  s.capsule().membrane.beta = beta;
  s.domain.grid = grid;
  return s;
}

const PaperValue* find(const std::vector<PaperValue>& v, const std::string& quantity) {
  const auto it = std::find_if(v.begin(), v.end(), [&](const PaperValue& p) { return p.quantity == quantity; });
  return it == v.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("the beta-60 oblate ghost on 64^3 gets Table III, IV and V's numbers", "[paper_reference]") {
  const auto v = paper_values_for(oblate_ghost(60, 64));
  REQUIRE(v.size() == 6);
  REQUIRE(find(v, "tank_treading_period"));
  CHECK(find(v, "tank_treading_period")->value == Approx(18.7));
  CHECK(find(v, "area_change")->value == Approx(0.0013));
  CHECK(find(v, "element_area_min_change")->value == Approx(0.9754 - 1));
  CHECK(find(v, "strain_fraction_within_0.75pct")->value == Approx(0.8629));
  CHECK(find(v, "volume_change")->source == "Table III, beta 60, 64^3");
  CHECK(find(v, "area_change")->steady_after > 0);  // a steady value: only for a run that reached it
}

TEST_CASE("grid, beta, reference radius and shape must all match", "[paper_reference]") {
  CHECK(find(paper_values_for(oblate_ghost(60, 128)), "tank_treading_period")->value == Approx(16.5));
  CHECK(paper_values_for(oblate_ghost(60, 48)).empty());
  CHECK(paper_values_for(oblate_ghost(50, 64)).empty());
  Scene volume_radius = oblate_ghost(60, 64);
  volume_radius.capsule().shape.reference_radius = ReferenceRadius::equal_volume;  // another G for the same cell
  CHECK(paper_values_for(volume_radius).empty());
  Scene box8 = oblate_ghost(60, 64);
  box8.domain.box = 8;
  CHECK(paper_values_for(box8).empty());
  Scene fine_mesh = oblate_ghost(60, 64);
  fine_mesh.capsule().mesh.n = 100;
  CHECK(paper_values_for(fine_mesh).empty());
  // Membrane models the paper did not have: a global area penalty, the nodal area term.
  Scene penalised = oblate_ghost(60, 64);
  penalised.capsule().membrane.global_area_modulus = 100;
  CHECK(paper_values_for(penalised).empty());
  Scene nodal = oblate_ghost(60, 64);
  nodal.capsule().membrane.area_discretisation = AreaDiscretisation::node;
  CHECK(paper_values_for(nodal).empty());
}

TEST_CASE("Table IV's misprinted '10, 64^3' row is beta 100 on 64^3", "[paper_reference]") {
  CHECK(find(paper_values_for(oblate_ghost(100, 64)), "strain_fraction_within_0.75pct")->value == Approx(0.7204));
  CHECK(find(paper_values_for(oblate_ghost(10, 64)), "strain_fraction_within_0.75pct")->value == Approx(0.6725));
}

TEST_CASE("Fig 6's steady D: 0.3865 on 64^3, 3.1 % lower on 32^3, Fig 5's D(0.7) at G 0.1", "[paper_reference]") {
  Scene s;
  s.capsule().shape.type = ShapeType::spheroid;
  s.capsule().shape.aspect = 0.5;
  s.capsule().shape.reference_radius = ReferenceRadius::equal_volume;
  s.capsule().shape.tilt_deg = 45;
  s.capsule().membrane.law = LawType::quadratic;
  s.capsule().membrane.G = 0.025;
  s.domain.grid = 64;
  CHECK(find(paper_values_for(s), "taylor_D")->value == Approx(0.3865));
  {
    Scene other = s;
    other.capsule().membrane.alpha = {0, 1.0, 0.5};  // not the neo-Hookean coefficients of eq 23
    CHECK(paper_values_for(other).empty());
    other = s;
    other.capsule().shape.tilt_deg = 0;  // the transient, and the paper's run, started at 45 degrees
    CHECK(paper_values_for(other).empty());
    other = s;
    other.flow.reynolds = 0.5;  // not the paper's Stokes-like flow
    CHECK(paper_values_for(other).empty());
  }
  s.domain.grid = 32;
  CHECK(find(paper_values_for(s), "taylor_D")->value == Approx(0.3865 * 0.969));
  s.domain.grid = 64;
  s.capsule().membrane.G = 0.1;
  const auto v = paper_values_for(s);
  REQUIRE(v.size() == 1);
  CHECK(v[0].t == Approx(0.7));
  CHECK(v[0].value == Approx(0.45));
}

TEST_CASE("the neo-Hookean sphere of Fig 2 carries the paper's own error against linear theory", "[paper_reference]") {
  Scene s;
  s.capsule().membrane.law = LawType::neo_hookean;
  s.capsule().membrane.G = 0.0125;
  s.domain.grid = 32;
  const auto v = paper_values_for(s);
  REQUIRE(v.size() == 1);
  CHECK(v[0].quantity == "linear_theory_error");
  CHECK(v[0].value == Approx(0.030));
  s.capsule().membrane.G = 0.05;  // no published number
  CHECK(paper_values_for(s).empty());
}
