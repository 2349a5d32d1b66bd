#pragma once
// Every kind of membrane force term once (force_term.hpp is what a term does; this is what each
// kind is), with what the rest of the house asks of it: whether a membrane has it, how to build it
// on a capsule, its part of the explicit time-step limit (an in-plane stiffness, whose limit
// scales as h, or a bending one, as h^3) and the relaxation time it sets, the energy column of the
// `energy` observable it adds into, and whether the paper's published values describe a membrane
// with it. MembraneForces, dt auto and its rule of thumb, the energy observable and the paper gate
// read this table, never a list of their own: a new term is one file and one row.
#include "sim/membrane/force_term.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/scene.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace ghostflow::sim {

struct ForceTermKind {
  const char* name;  // the term's name() ("elastic", "bending", ...)
  bool (*applies)(const MembraneSpec& m);
  // The term of a capsule of rest mesh `reference` whose node n is the run's node first_node + n.
  std::unique_ptr<ForceTerm> (*build)(const TriMesh& reference, const MembraneSpec& m, int threads,
                                      std::size_t first_node);
  // Its stiffness, in units of eta gamma_dot a (in-plane) and eta gamma_dot a^3 (bending): the
  // explicit limit of a step is about 41 h / (sum of in-plane ones) and 11 h^3 / (sum of bending
  // ones), the measured laws of time_step_choice.hpp.
  double (*in_plane_stiffness)(const MembraneSpec& m);
  double (*bending_stiffness)(const MembraneSpec& m);
  // The membrane time scale it sets, in units of 1/gamma_dot (infinity: none).
  double (*time_scale)(const MembraneSpec& m);
  const char* energy_column;  // of the `energy` observable
  bool paper_values_apply;    // the paper's membranes have this term
};

// In the order the terms are built and summed.
const std::vector<ForceTermKind>& force_term_kinds();
// The kinds a membrane has, in that order.
std::vector<const ForceTermKind*> kinds_of(const MembraneSpec& m);

// For tests: a kind of their own, seen by everything that reads the table from then on. Not
// thread-safe: before any run.
void add_force_term_kind(const ForceTermKind& kind);

}  // namespace ghostflow::sim
