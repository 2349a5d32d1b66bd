#pragma once
// One capsule of a run as every consumer sees it: where its nodes sit in the run's global node
// array, its triangles (in that numbering) and reference geometry, and its force terms. The
// diagnostics, the stability and contact watches, the warnings and the snapshots ask a Capsule,
// never a term for geometry.
#include "sim/membrane/elastic_fem.hpp"
#include "sim/membrane/force_term.hpp"

#include <span>
#include <string_view>
#include <vector>

namespace ghostflow::sim {

class Capsule {
 public:
  // `elastic`: its elastic term, the owner of the reference shape every element rests in.
  Capsule(const ElasticFem& elastic, std::vector<const ForceTerm*> terms) : elastic_(&elastic), terms_(std::move(terms)) {}

  std::size_t first_node() const { return elastic_->first_node(); }
  std::size_t node_count() const { return elastic_->node_count(); }
  const std::vector<Triangle>& triangles() const { return elastic_->triangles(); }
  // Each element's area at rest, and their sum.
  const std::vector<double>& reference_areas() const { return elastic_->reference_areas(); }
  double reference_area() const { return elastic_->reference_area(); }
  // Each element's area ratio J = A/A0 from the last force evaluation (the stability watch's).
  std::span<const double> area_ratio() const { return elastic_->area_ratio(); }

  const std::vector<const ForceTerm*>& terms() const { return terms_; }
  // Its term of that name (force_term_kinds.hpp), or null.
  const ForceTerm* term(std::string_view name) const;
  // Its energy at x: the terms whose kind adds into `column` of the energy observable.
  double energy(const Positions& x, std::string_view column) const;

 private:
  const ElasticFem* elastic_;
  std::vector<const ForceTerm*> terms_;
};

}  // namespace ghostflow::sim
