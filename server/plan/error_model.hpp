#pragma once
// The planner's model of a job's relative discretisation error in one final quantity,
//     e(h, n, dt) = C_h h + C_n n^-2 + C_dt,p (dt / tau)^p
// with h = box/N the grid spacing (in units of a), n the cubed-sphere subdivision, dt the time
// step, tau the membrane's fastest time scale (sim::membrane_time_scale) and p the integrator's
// order (1: euler, semi_implicit; 2: rk2, ros2): the method's formal orders, each axis's part
// added as a sweep table's additive model does.
//
// Each constant is fitted on its own from this daemon's observations of similar scenes (a
// companion run gives one axis's error at one resolution; a refinement sweep's children, their
// errors against its Richardson extrapolation): the least-squares fit in log space of a single
// constant, i.e. C = exp(mean(log(e_i / basis_i))), the geometric mean of the observations.
// Similar: the same shape, law and quantity, and a capillary number within a factor 2.
// Without an observation a constant falls back on the method's orders calibrated as follows:
//   C_h = 0.56        the neo-Hookean sphere's grid error, +6-8 % at h = a/8 (docs/results.md#validation)
//   C_n = 0.45        the oblate ghost of Fig 6: n = 36 -> 100 moves D by 0.03 %
//   C_dt,1 = 0.018    the first-order steps' D(2) error, 1.8 % x dt/tau (time_step_choice.hpp)
//   C_dt,2 = 0.0002   the second-order ones', 0.02 % x (dt/tau)^2 (the same runs)
#include <string>
#include <vector>

namespace ghostflow::server {

enum class ErrorAxis { grid, mesh, dt };
const char* to_string(ErrorAxis axis);

// What makes two scenes alike for the model.
struct SceneClass {
  std::string shape;     // sphere, spheroid, biconcave
  std::string law;       // neo_hookean, ...
  double Ca = 0;
  std::string quantity;  // a final-value key
};
bool similar(const SceneClass& a, const SceneClass& b);
// What SceneClass::shape holds: the shape type, with the membrane's inflation when it has one
// ("sphere inflated 0.05"), so that prestressed and stress-free membranes, whose errors differ,
// learn apart; "" stays "" (not a one-capsule scene).
std::string shape_class(const std::string& shape_type, double inflation);

// One measured (or estimated) error of one axis at one resolution.
struct ErrorObservation {
  ErrorAxis axis = ErrorAxis::grid;
  double basis = 0;      // h, n^-2 or (dt/tau)^p at that resolution
  double order = 1;      // p, for the dt axis (the constant depends on it)
  double rel_error = 0;
};

struct FittedTerm {
  double constant = 0;
  int observations = 0;  // 0: the fallback
};

struct ErrorModel {
  FittedTerm grid, mesh, dt1, dt2;
  const FittedTerm& dt(double order) const { return order >= 2 ? dt2 : dt1; }
};

ErrorModel fit_error_model(const std::vector<ErrorObservation>& observations);

// The basis of each axis at a resolution.
double grid_basis(double h);
double mesh_basis(int n);
double dt_basis(double dt, double tau, double order);

struct PredictedError {
  double grid = 0, mesh = 0, dt = 0;
  double total() const { return grid + mesh + dt; }
  ErrorAxis dominant() const;
  std::string source;  // "data", "fallback" or "data+fallback": where its constants came from
};

PredictedError predict_error(const ErrorModel& m, double h, int n, double dt, double tau, double order);

}  // namespace ghostflow::server
