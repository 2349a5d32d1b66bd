#pragma once
// Everything the engine needs to run one job, in dimensionless units: lengths in the capsule's
// reference radius a, times in 1/gamma_dot, viscosity eta = 1. The spec layer (common/spec) builds
// a Scene from JSON; the engine never sees JSON.
#include <array>
#include <string>
#include <vector>

namespace ghostflow::sim {

enum class ShapeType { sphere, spheroid, biconcave };
enum class ReferenceRadius { equal_volume, equal_area };
enum class MeshType { cubed_sphere };
enum class LawType { neo_hookean, evans_skalak, skalak, quadratic };
enum class Driver { force_planes, imposed };
enum class Symbols { finite_difference, spectral };
enum class KernelType { cosine, peskin4 };
// The built-in time integrators; what each is and does is its row of integrator_traits.hpp.
enum class Integrator { euler, rk2, semi_implicit, ros2 };
enum class FftPlanning { estimate, measure, patient };
enum class Reference { none, linear_theory };
// The refinement axis of a companion run (companion_run.hpp): none, or the one coarsened.
enum class CompanionAxis { none, grid, dt, mesh };
// Time series a job may record; their names, columns and computation are declared once in
// observables.hpp.
enum class Observable { taylor, inclination, area, volume, element_area, energy, centroid, membrane_phase };

struct ShapeSpec {
  ShapeType type = ShapeType::sphere;
  double aspect = 1.0;    // spheroid: short/long axis
  double tilt_deg = 0.0;  // rotation about the vorticity axis z
  ReferenceRadius reference_radius = ReferenceRadius::equal_volume;
};

struct MeshSpec {
  MeshType type = MeshType::cubed_sphere;
  int n = 36;  // 6 n^2 + 2 nodes
};

// Helfrich bending: kb = kappa / (M a^2) with M the law's modulus, so that kb is dimensionless like
// G; c0 the spontaneous curvature in units of 1/a (a sphere of radius R has 2H = 2/R). kb = 0: no
// bending term.
struct BendingSpec {
  double modulus = 0.0;
  double spontaneous_curvature = 0.0;
};

// Strain-energy law. Moduli are given through G = eta*gamma_dot*a / M, with M the law's own
// modulus: Eh (neo-Hookean, quadratic preset), mu (Evans-Skalak), G_s (Skalak), or the modulus
// the quadratic alphas are expressed in.
// Where the law's area-dilation energy is evaluated: per triangle (the law as written) or on node
// patches (nodal_area.hpp, Evans-Skalak only), which does not lock a stiff membrane.
enum class AreaDiscretisation { element, node };

struct MembraneSpec {
  LawType law = LawType::neo_hookean;
  double G = 0.0;
  double beta = 3.0;                        // Evans-Skalak K/mu
  double C = 1.0;                           // Skalak area constant
  std::array<double, 3> alpha{0, 2.0 / 3, 1.0 / 3};  // quadratic, in units of M
  BendingSpec bending;
  // k_A / M of a penalty (k_A/2) (A - A0)^2 / A0 on the capsule's total area (global_area.hpp);
  // 0: none.
  double global_area_modulus = 0.0;
  AreaDiscretisation area_discretisation = AreaDiscretisation::element;
  // alpha: the capsule starts (1 + alpha) times the size of its stress-free membrane (an isotropic
  // prestress, as inflated capsules are); the force terms take the stress-free shape, the initial
  // shape shrunk by 1/(1 + alpha) about its centroid (rest_shapes in initial_mesh.hpp). 0: none.
  double inflation = 0.0;
};

struct FlowSpec {
  Driver driver = Driver::force_planes;
  double reynolds = 0.0;  // rho*gamma_dot*a^2/eta; 0 = steady Stokes
  double shear_rate = 1.0;  // dimensionless, 1 by the choice of time scale
};

struct DomainSpec {
  double box = 4.0;  // side of the periodic cube in units of a
  int grid = 32;     // N: N^3 nodes, even
};

struct NumericsSpec {
  Symbols symbols = Symbols::finite_difference;
  KernelType kernel = KernelType::cosine;
  Integrator integrator = Integrator::euler;
  // The linearly implicit steps' Krylov solves (semi_implicit, ros2): relative residual reached, and the most iterations
  // before the step counts as failed.
  double implicit_tolerance = 1e-4;
  int implicit_max_iterations = 500;
  FftPlanning planning = FftPlanning::measure;
  int threads = 1;  // FFTW and loop threads for this job
};

struct TimeSpec {
  double dt = 0.001;
  double end = 0.5;
  // `"dt": "auto"`: the run picks dt (time_step_choice.hpp); until then dt holds the prediction
  // the dry run and the admission checks use.
  bool dt_auto = false;
};

struct OutputSpec {
  double every = 0.01;  // sample interval of the time series
  std::vector<Observable> series;  // in the registry's order, each once
  bool wants(Observable o) const {
    for (const Observable s : series)
      if (s == o) return true;
    return false;
  }
  void add(Observable o) {
    if (!wants(o)) series.push_back(o);
  }
  std::vector<double> histogram_times;  // strain histograms at these times (end if <0)
  double histogram_bin_width = 0.005;
  std::vector<double> profile_times;    // shear-plane profiles
  std::vector<double> snapshot_times;   // VTK snapshots
  bool tank_treading = false;           // period at the end of the run
  Reference reference = Reference::none;
  // outputs.error_estimate: a coarser companion run along `companion`, and the relative tolerance
  // (0: none) that `quantity` (a final value) is checked against.
  CompanionAxis companion = CompanionAxis::none;
  double tolerance = 0;
  std::string tolerance_quantity = "taylor_D";
};

// One capsule: its undeformed shape, mesh and membrane, and where it starts: `center` in units of a
// relative to the one-capsule placement point (the box centre, on the driver's zero-velocity plane).
struct CapsuleSpec {
  ShapeSpec shape;
  MeshSpec mesh;
  MembraneSpec membrane;
  std::array<double, 3> center{0, 0, 0};
};

struct Scene {
  std::string name;
  std::vector<CapsuleSpec> capsules = std::vector<CapsuleSpec>(1);  // at least one; their nodes share one array
  // The first capsule: the only one of a one-capsule job (linear theory, the paper's scenes).
  CapsuleSpec& capsule() { return capsules.front(); }
  const CapsuleSpec& capsule() const { return capsules.front(); }
  FlowSpec flow;
  DomainSpec domain;
  NumericsSpec numerics;
  TimeSpec time;
  OutputSpec outputs;
};

// Surface shear modulus of the law in units of the modulus G is based on: Ca = G / this.
double shear_modulus_in_law_units(const MembraneSpec& m);
// Small-strain area-dilation modulus in the same units.
double area_modulus_in_law_units(const MembraneSpec& m);

}  // namespace ghostflow::sim
