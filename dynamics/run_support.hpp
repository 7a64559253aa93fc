#pragma once
/// \file
/// \brief What the single-grid and the Chimera time loops share: coefficients from loads,
///        the reference dynamic pressure, solution snapshots, body loads and ETA text.

#include "dynamics/body_motion.hpp"
#include "dynamics/flow_case.hpp"
#include "dynamics/flow_run.hpp"
#include "dynamics/periodicity_monitor.hpp"
#include "kernels/riemann/ausm_plus_up.hpp"
#include "kernels/riemann/hllc.hpp"
#include "kernels/riemann/roe.hpp"
#include "kernels/wall_loads.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace redyn::dynamics {

/// \brief Reference dynamic pressure: rho V^2 / 2, or p_inf for a free stream at rest (Sod,
///        vortex without convection), where coefficients are then force / (p_inf S).
double reference_dynamic_pressure(const FlowCase& c, double rho, double p);

/// \brief Named coefficients of a wrench (run_flow.hpp's Coefficients order).
Coefficients coefficients_of(const kernels::Wrench& w, int dimension, const FlowCase& c, double q);

/// \brief hh:mm:ss.
std::string format_duration(double seconds);

/// \brief Fills record.residual_relative from record.residual and the first step's residual
///        (taken from this record when `first` is empty); returns the orders the density
///        residual dropped (infinity for an exact zero).
double relative_residuals(StepRecord& record, std::vector<double>& first);

/// \brief True when an iteration's density residual rose at least time.divergence_orders
///        above its first step's (`drop` is relative_residuals()'s, negative for a rise).
bool residual_diverged(double drop, const TimeSettings& time);

/// \brief The message of a run stopped by time.divergence_growth_factor: the density or energy
///        at `where` grew to `growth` times the initial state's largest (`rho_ref`, `energy_ref`).
std::string state_growth_message(double growth, double rho_ref, double energy_ref,
                                 const TimeSettings& time, const std::string& where);

/// \brief The message of residual_diverged(), naming `where` the largest density residual is.
std::string residual_growth_message(double drop, const TimeSettings& time,
                                    const std::string& where);

/// \brief The start of a progress line: step, time, density residual and its drop, the first
///        two coefficients.
std::string progress_head(const StepRecord& record, double drop);

/// \brief The steady stopping rule's coefficient test: true when time.coefficient_tolerance
///        is 0, or every coefficient varied less than it over the last coefficient_window
///        steps.
class CoefficientWindow {
 public:
  explicit CoefficientWindow(const TimeSettings& time) : m_time(time) {}
  bool settled(const Coefficients& latest);

 private:
  TimeSettings m_time;
  std::deque<Coefficients> m_window;
};

/// \brief The stopping rule after a step that is not held: an unsteady run stops at its end
///        time, or earlier once a forced oscillation is periodic (motion.periodicity,
///        dynamics/periodicity_monitor.hpp); a steady one when the density residual dropped
///        time.residual_drop_orders and the coefficients settled.
class StoppingRule {
 public:
  explicit StoppingRule(const FlowCase& c);
  /// \brief After a step that is not held: true to stop, with `result`'s stop reason,
  ///        `converged` and periodicity verdict set.
  bool stop_after(const StepRecord& record, double drop, RunResult& result);

 private:
  std::optional<std::string> reason_after(const StepRecord& record, double drop);
  std::optional<PeriodicityCheck> periodicity() const;

  TimeSettings m_time;
  CoefficientWindow m_window;
  int m_first_order_steps = 0;  ///< steady runs do not stop on their residual before these end
  std::optional<PeriodicityMonitor> m_periodicity;
};

/// \brief Node solution of a solver for output (coordinates when its grid moves).
template <int Dim, class Solver>
SolutionSnapshot snapshot_of(const Solver& solver, int step) {
  SolutionSnapshot s;
  s.step = step;
  s.time = solver.time();
  s.dimension = Dim;
  const auto w = solver.primitives_on_host();
  const std::size_t n = w.size();
  if (solver.grid_moving()) s.coordinates = solver.coordinates_on_host();
  s.density.resize(n);
  s.pressure.resize(n);
  s.mach.resize(n);
  for (int k = 0; k < 3; ++k) s.velocity[k].assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    s.density[i] = w[i][0];
    s.pressure[i] = w[i][Dim + 1];
    double u2 = 0.0;
    for (int k = 0; k < Dim; ++k) {
      s.velocity[k][i] = w[i][1 + k];
      u2 += w[i][1 + k] * w[i][1 + k];
    }
    s.mach[i] = std::sqrt(u2) / solver.gas().sound_speed(w[i][0], w[i][Dim + 1]);
  }
  return s;
}

/// \brief Loads of the flow for the body: force and moment about the solver's current moment
///        point.
template <class Solver>
Loads body_loads(const Solver& solver, const kernels::Wrench& w) {
  return Loads::from_arrays(w.force, w.moment, solver.moment_point());
}

/// \brief `run(flux)` with the case's Riemann flux functor (numerics.flux): the one place that
///        maps the setting to the kernels' types.
template <class Run>
auto with_case_flux(const FlowCase& c, const Run& run) {
  switch (c.numerics.flux) {
    case NumericsSettings::Flux::Roe:
      return run(kernels::RoeFlux{c.numerics.entropy_fix, c.numerics.linear_wave_fix});
    case NumericsSettings::Flux::Hllc:
      return run(kernels::HllcFlux{});
    case NumericsSettings::Flux::AusmPlusUp: {
      kernels::AusmPlusUpFlux flux;
      flux.mach_infinity = std::max(c.freestream.mach, 1e-3);
      return run(flux);
    }
  }
  throw std::logic_error("unknown flux scheme");
}

}  // namespace redyn::dynamics
