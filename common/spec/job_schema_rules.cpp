#include "job_schema_rules.hpp"

#include "field_reader.hpp"
#include "job_spec.hpp"
#include "sim/time/integrator_traits.hpp"

namespace ghostflow::spec {

const std::vector<SchemaRule>& schema_rules() {
  static const std::vector<SchemaRule> rules = {
      // check_name (job_checks.cpp): invalid_name.
      {"/name", R"({"pattern": "^[A-Za-z0-9 ._+=,:()-]+$"})"},
      // read_capsule and read_quadratic: wrong_type unless exactly three numbers.
      {"/capsule/center", R"({"minItems": 3})"},
      {"/capsule/membrane/alpha", R"({"minItems": 3})"},
      // read_domain: odd_grid.
      {"/domain/grid", R"({"multipleOf": 2})"},
      // read_flow: the imposed driver sets the walls' velocity, which only the Stokes solve does.
      {"/flow", R"({"allOf": [{
          "description": "incompatible_fields at /flow/driver: imposed shear is Stokes-only",
          "if": {"required": ["driver"], "properties": {"driver": {"const": "imposed"}}},
          "then": {"properties": {"reynolds": {"maximum": 0}}}}]})"},
      // check_box (job_checks.cpp): the necessary half of box_too_small.
      {"", R"({"allOf": [{
          "description": "box_too_small (necessary condition): every capsule spans at least 2a (a sphere exactly 2a), and the box must exceed the extent plus 4 grid spacings",
          "properties": {"domain": {"properties": {"box": {"exclusiveMinimum": 2}}}}}]})"},
      // read_outputs (job_spec.cpp): linear theory is of one stress-free sphere.
      {"", R"({"allOf": [{
          "description": "incompatible_fields at /outputs/reference: linear_theory is a perturbation of one stress-free (uninflated) sphere and compares taylor_D",
          "if": {"required": ["outputs"], "properties": {"outputs": {"required": ["reference"], "properties": {"reference": {"const": "linear_theory"}}}}},
          "then": {
            "not": {"required": ["capsules"]},
            "properties": {
              "capsule": {"properties": {"shape": {"properties": {"type": {"const": "sphere"}}}, "membrane": {"properties": {"inflation": {"const": 0}}}}},
              "outputs": {"required": ["series"], "properties": {"series": {"contains": {"const": "taylor"}}}}}}}]})"},
      // expand_sweep (sweep.cpp): its keys are dotted paths into the job, each with values to try;
      // priority is one for the whole sweep.
      {"/sweep", R"({
          "minProperties": 1,
          "propertyNames": {"pattern": "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)*$", "not": {"const": "priority"}},
          "additionalProperties": {"type": "array", "minItems": 1, "uniqueItems": true}})"},
  };
  return rules;
}

const std::vector<std::string>& daemon_only_checks() {
  static const std::vector<std::string> checks = {
      "outputs.every >= time.dt",
      "output times <= time.end",
      "time.end/time.dt <= " + format_number(max_steps) + " steps",
      "time.end/outputs.every <= " + format_number(max_samples) + " samples",
      "snapshot times x mesh nodes <= " + format_number(max_snapshot_nodes),
      "numerics.integrator " + sim::integrator_names_where([](const sim::IntegratorTraits& t) { return t.stokes_only; }) +
          " only with flow.reynolds 0",
      "numerics.implicit_* only with " + sim::integrator_names_where([](const sim::IntegratorTraits& t) { return t.linearly_implicit; }),
      "quadratic alpha a3 > 0 and a2 + a3 > 0",
      "the exact box size (box > capsule extent + 4 box/grid; here only box > 2)",
      "that capsules moved by center do not overlap (periodic images included) or reach the force planes",
  };
  return checks;
}

}  // namespace ghostflow::spec
