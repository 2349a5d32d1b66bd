#include "sim/diagnostics/observables.hpp"

#include "sim/membrane/force_term_kinds.hpp"
#include "sim/membrane/geometry.hpp"

#include <algorithm>
#include <stdexcept>

namespace ghostflow::sim {

const std::vector<ObservableInfo>& observables() {
  static const std::vector<ObservableInfo> table = {
      {Observable::taylor, "taylor", {"taylor_D"}, "",
       "Taylor deformation (L - B)/(L + B) of the shear-plane section (eq 12, inertia ellipse)",
       {{"taylor_D", "taylor_D", 0}}, true},
      {Observable::inclination, "inclination", {"inclination_deg"}, "deg",
       "angle of the section's long axis to the flow direction", {{"inclination_deg", "inclination_deg", 0}}, true},
      {Observable::area, "area", {"area_ratio"}, "", "total membrane area A/A0", {{"area_ratio", "area_change", 1}}},
      {Observable::volume, "volume", {"volume_ratio"}, "", "enclosed volume V/V0", {{"volume_ratio", "volume_change", 1}}},
      {Observable::element_area,
       "element_area",
       {"element_area_min", "element_area_max"},
       "",
       "smallest and largest element area ratio E/E0",
       {{"element_area_max", "element_area_max_change", 1}, {"element_area_min", "element_area_min_change", 1}}},
      {Observable::energy, "energy", {"energy", "bending_energy"}, "eta gamma_dot a^3",
       "in-plane energy of the membrane (its law, with its area term on node patches and a global area penalty when "
       "it has them), and its bending energy when it has a bending modulus", {}},
      {Observable::centroid, "centroid", {"centroid_x", "centroid_y", "centroid_z"}, "a",
       "volume centroid of the capsule in box coordinates, never wrapped",
       {{"centroid_x", "centroid_x", 0}, {"centroid_y", "centroid_y", 0}, {"centroid_z", "centroid_z", 0}}},
      // Cut with the section: the phase is read against the inclination (the motion block).
      {Observable::membrane_phase, "membrane_phase", {"membrane_phase_deg"}, "deg",
       "unwrapped angle about the vorticity axis of the chord between two material points that start at the ends of "
       "the shear-plane section's long axis: it turns with the membrane",
       {{"membrane_phase_deg", "membrane_phase_deg", 0}}, true},
  };
  return table;
}

const ObservableInfo& info(Observable o) {
  for (const auto& i : observables())
    if (i.id == o) return i;
  throw std::invalid_argument("unknown observable");
}

std::optional<Observable> observable_named(std::string_view name) {
  for (const auto& i : observables())
    if (i.name == name) return i.id;
  return std::nullopt;
}

std::vector<std::string> series_columns(const Scene& sc, std::size_t capsule) {
  std::vector<std::string> out;
  for (const auto& i : observables()) {
    if (!sc.outputs.wants(i.id)) continue;
    if (i.id != Observable::energy) {
      out.insert(out.end(), i.columns.begin(), i.columns.end());
      continue;
    }
    // The energy columns its terms add into, in the observable's order.
    std::vector<std::string> have;
    for (const ForceTermKind* kind : kinds_of(sc.capsules.at(capsule).membrane)) have.push_back(kind->energy_column);
    for (const auto& c : i.columns)
      if (std::find(have.begin(), have.end(), c) != have.end()) out.push_back(c);
  }
  return out;
}

std::vector<std::string> energy_columns(const std::vector<const ForceTerm*>& terms) {
  std::vector<std::string> out;
  for (const ForceTerm* t : terms)
    for (const auto& kind : force_term_kinds())
      if (t->name() == kind.name && std::find(out.begin(), out.end(), kind.energy_column) == out.end())
        out.push_back(kind.energy_column);
  return out;
}

std::string capsule_column(const std::string& column, std::size_t capsule) {
  return capsule == 0 ? column : column + "@" + std::to_string(capsule);
}

CapsuleColumn split_capsule_column(const std::string& stored) {
  const auto at = stored.rfind('@');
  if (at == std::string::npos) return {stored, 0};
  return {stored.substr(0, at), std::size_t(std::stoul(stored.substr(at + 1)))};
}

const std::vector<FinalValueInfo>& final_values() {
  static const std::vector<FinalValueInfo> values = [] {
    std::vector<FinalValueInfo> v;
    for (const auto& i : observables())
      for (const auto& f : i.finals) {
        std::string help = "the last " + f.column;
        if (f.offset != 0) help += " - " + std::to_string(int(f.offset));
        if (!i.unit.empty()) help += " (unit: " + i.unit + ")";
        v.push_back({f.key, help + "; outputs.series " + i.name, std::nullopt, std::nullopt});
      }
    v.push_back({"tank_treading_period", "gamma_dot tau, the tank-treading period at the end (eqs 35-37); outputs.tank_treading",
                 std::nullopt, std::nullopt});
    // A sum of area fractions: 1 up to its rounding.
    v.push_back({"strain_fraction_within_0.75pct",
                 "area fraction of the last histogram with |E/E0 - 1| < 0.75 % (Table IV); outputs.histograms", 0.0, 1.000001});
    return v;
  }();
  return values;
}

const std::vector<std::string>& final_value_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& v : final_values()) k.push_back(v.key);
    return k;
  }();
  return keys;
}

void record_observable(Observable o, const SampleContext& c, Sample& s) {
  const auto& tris = c.capsule.triangles();
  switch (o) {
    case Observable::taylor: s.values["taylor_D"] = c.section->taylor_D; break;
    case Observable::inclination: s.values["inclination_deg"] = c.section->inclination_deg; break;
    case Observable::area: s.values["area_ratio"] = surface_area(c.x, tris) / c.A0; break;
    case Observable::volume: s.values["volume_ratio"] = enclosed_volume(c.x, tris) / c.V0; break;
    case Observable::element_area: {
      element_areas(c.x, tris, *c.scratch);
      double lo = 1e300, hi = 0;
      const auto& A0 = c.capsule.reference_areas();
      for (std::size_t e = 0; e < c.scratch->size(); ++e) {
        lo = std::min(lo, (*c.scratch)[e] / A0[e]);
        hi = std::max(hi, (*c.scratch)[e] / A0[e]);
      }
      s.values["element_area_min"] = lo;
      s.values["element_area_max"] = hi;
      break;
    }
    case Observable::energy:
      // Each column the sum of the capsule's terms whose kind adds into it (force_term_kinds.hpp):
      // "energy" the in-plane ones (the law, its area term on node patches, a global area
      // penalty), "bending_energy" the bending one.
      for (const auto& column : energy_columns(c.capsule.terms())) s.values[column] = c.capsule.energy(c.x, column);
      break;
    case Observable::membrane_phase: s.values["membrane_phase_deg"] = c.membrane_phase_deg; break;
    case Observable::centroid: {
      const Vec3 g = volume_centroid(c.x, tris);
      s.values["centroid_x"] = g.x();
      s.values["centroid_y"] = g.y();
      s.values["centroid_z"] = g.z();
      break;
    }
  }
}

}  // namespace ghostflow::sim
