#pragma once
// The names of the spec's enums, in one place for reading a job (read_enum) and for writing the
// normalised spec (name_of).
#include "field_reader.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/scene.hpp"

#include <span>
#include <utility>
#include <vector>

namespace ghostflow::spec {

template <class E>
struct Names;
#define GHOSTFLOW_NAMES(E, ...)                                                   \
  template <>                                                                     \
  struct Names<E> {                                                               \
    static constexpr std::pair<E, const char*> list[] = {__VA_ARGS__};            \
    static std::span<const std::pair<E, const char*>> entries() { return list; } \
  }
GHOSTFLOW_NAMES(sim::ShapeType, {sim::ShapeType::sphere, "sphere"}, {sim::ShapeType::spheroid, "spheroid"},
                {sim::ShapeType::biconcave, "biconcave"});
GHOSTFLOW_NAMES(sim::ReferenceRadius, {sim::ReferenceRadius::equal_volume, "equal_volume"},
                {sim::ReferenceRadius::equal_area, "equal_area"});
GHOSTFLOW_NAMES(sim::MeshType, {sim::MeshType::cubed_sphere, "cubed_sphere"});
GHOSTFLOW_NAMES(sim::LawType, {sim::LawType::neo_hookean, "neo_hookean"}, {sim::LawType::evans_skalak, "evans_skalak"},
                {sim::LawType::skalak, "skalak"}, {sim::LawType::quadratic, "quadratic"});
GHOSTFLOW_NAMES(sim::AreaDiscretisation, {sim::AreaDiscretisation::element, "element"},
                {sim::AreaDiscretisation::node, "node"});
GHOSTFLOW_NAMES(sim::Driver, {sim::Driver::force_planes, "force_planes"}, {sim::Driver::imposed, "imposed"});
GHOSTFLOW_NAMES(sim::Symbols, {sim::Symbols::finite_difference, "finite_difference"}, {sim::Symbols::spectral, "spectral"});
GHOSTFLOW_NAMES(sim::KernelType, {sim::KernelType::cosine, "cosine"}, {sim::KernelType::peskin4, "peskin4"});
GHOSTFLOW_NAMES(sim::FftPlanning, {sim::FftPlanning::estimate, "estimate"}, {sim::FftPlanning::measure, "measure"},
                {sim::FftPlanning::patient, "patient"});
GHOSTFLOW_NAMES(sim::Reference, {sim::Reference::none, "none"}, {sim::Reference::linear_theory, "linear_theory"});
GHOSTFLOW_NAMES(sim::CompanionAxis, {sim::CompanionAxis::grid, "grid"}, {sim::CompanionAxis::dt, "dt"},
                {sim::CompanionAxis::mesh, "mesh"});
#undef GHOSTFLOW_NAMES
// The integrators' names are their rows' (sim/integrator_traits.hpp), a test's own row included.
template <>
struct Names<sim::Integrator> {
  static std::vector<std::pair<sim::Integrator, const char*>> entries() {
    std::vector<std::pair<sim::Integrator, const char*>> out;
    for (const auto& row : sim::integrator_table()) out.emplace_back(row.id, row.name);
    return out;
  }
};

template <class E>
const char* name_of(E e) {
  for (const auto& [value, name] : Names<E>::entries())
    if (value == e) return name;
  return "?";
}

// Reads an enum-valued field into `out`; leaves `out` (the default) alone when absent or invalid,
// and returns whether a valid value is there.
template <class E>
bool read_enum(FieldReader& r, const FieldDoc& f, E& out) {
  const auto s = r.string(f);
  if (!s) return false;
  for (const auto& [value, name] : Names<E>::entries())
    if (*s == name) {
      out = value;
      return true;
    }
  return false;  // unreachable: the reader checked the choices
}

}  // namespace ghostflow::spec
