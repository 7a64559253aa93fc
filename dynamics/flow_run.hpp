#pragma once
/// \file
/// \brief The time loop of a flow case: steps, residual history, coefficients, stopping rules,
///        progress, and what it reports to the outputs.

#include "chimera/chimera_report.hpp"
#include "dynamics/flow_case.hpp"
#include "dynamics/run_control.hpp"
#include "mesh/prepared_zone.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace redyn::dynamics {

/// \brief Named coefficients in a fixed order: 2-D CL, CD, CM, CX, CY; 3-D CX, CY, CZ, Cl, Cm,
///        Cn, CL, CD, CS.
///
/// CX, CY, CZ: force along the axes of the flow's frame (the mesh axes as read: x downstream, y
/// up; a moving grid turns, these axes do not). CL, CD, CS: wind axes from alpha and beta (CS
/// positive to the right, along l x d). Moments about loads.moment_point, about the
/// flight-mechanics axes of the flow's frame (forward -x, right -z, down -y), so that each is
/// the negative of the mesh-axis moment: Cl = -M_x, Cm = -M_z (CM in 2-D), Cn = -M_y, over
/// q S L: rolling right wing down, pitching nose up, yawing nose right are positive.
using Coefficients = std::vector<std::pair<std::string, double>>;

/// \brief One row of the history.
struct StepRecord {
  int step = 0;
  double time = 0.0;
  double dt = 0.0;
  double cfl = 0.0;
  std::vector<double> residual;           ///< L2 of R/V per equation
  std::vector<double> residual_relative;  ///< divided by the first step's
  Coefficients coefficients;
  mesh::Index first_order_edges = 0;  ///< positivity safeguard: edges set to first order
  mesh::Index relaxed_nodes = 0;      ///< implicit step: nodes whose correction was scaled down
  mesh::Index fallback_nodes = 0;  ///< explicit step: stage updates the a-posteriori fallback redid
  // Steady Newton-Krylov steps (history columns linear_iterations, linear_drop, relaxation).
  bool newton_krylov = false;
  int linear_iterations = 0;  ///< FGMRES iterations of the step
  double linear_drop = 0.0;   ///< final linear residual / initial one
  double relaxation = 1.0;    ///< time.relaxation uniform: the factor of the update (else 1)
  // Dual time stepping (history columns inner_iterations, inner_residual_drop).
  bool dual_time = false;
  int inner_iterations = 0;
  double inner_residual_drop = 0.0;  ///< orders the unsteady residual dropped in the step
  // Moving body (history columns held, alpha_deg, x, y, z, u, v, w, phi_deg, theta_deg,
  // psi_deg, p, q, r).
  bool has_body = false;
  bool held = false;
  double alpha_deg = 0.0;             ///< effective: free-stream alpha + the body's pitch
  std::array<double, 3> position{};   ///< centre of mass, inertial
  std::array<double, 3> velocity{};   ///< centre of mass, inertial
  std::array<double, 3> euler_deg{};  ///< ZYX phi, theta, psi
  std::array<double, 3> rates{};      ///< body rates p, q, r
  // Chimera (history columns hole_nodes, receivers, orphans, unpartnered, coverage_min,
  // defect_mass, defect_momentum, defect_energy): the step's report summed over grids and
  // interfaces; defects are the sums of |sum W V after - before| of eq. (1) over the step's
  // couplings.
  bool chimera = false;
  mesh::Index hole_nodes = 0;
  mesh::Index receivers = 0;
  mesh::Index orphans = 0;
  mesh::Index unpartnered = 0;
  double coverage_min = 1.0;
  double defect_mass = 0.0;
  double defect_momentum = 0.0;  ///< summed over the components
  double defect_energy = 0.0;
};

/// \brief Node solution for output: primitives (rho, u..., p) of every node of the zone.
struct SolutionSnapshot {
  int step = 0;
  double time = 0.0;
  int dimension = 2;
  /// Moving grid: node coordinates at `time` (x, y, z per node); empty on a fixed grid.
  std::vector<std::array<double, 3>> coordinates;
  std::vector<double> density, pressure, mach;
  std::array<std::vector<double>, 3> velocity;
};

/// \brief What the loop tells its outputs, as it happens.
struct RunObserver {
  std::function<void(const StepRecord&)> on_step;
  std::function<void(const SolutionSnapshot&)> on_solution;
  std::function<void(const std::string&)> on_progress;  ///< a progress line (without newline)
  /// User intervention after every step (dynamics/run_control.hpp); several may be chained.
  std::vector<StepCallback> on_control;
  /// Every Runge-Kutta stage or inner iteration (observation).
  StageCallback on_stage;
  /// Chimera cases: the solution of every grid (instead of on_solution), in the case's order.
  std::function<void(const std::vector<SolutionSnapshot>&)> on_grid_solutions;
};

/// \brief The outcome of a run.
/// \brief A forced-oscillation run's periodicity verdict at one period end
///        (motion.periodicity, dynamics/periodicity_monitor.hpp).
struct PeriodicityCheck {
  int periods = 0;  ///< whole periods of motion completed
  std::optional<double> change;
  bool periodic = false;
};

struct RunResult {
  int iterations = 0;
  double time = 0.0;
  double residual_drop_orders = 0.0;
  double wall_seconds = 0.0;
  mesh::Index nodes = 0;
  double node_stage_updates_per_second = 0.0;
  Coefficients coefficients;
  bool converged = false;
  std::string stop_reason;
  long long positivity_fallbacks = 0;    ///< sum over steps of the safeguard's first-order edges
  long long a_posteriori_fallbacks = 0;  ///< sum over steps of the stage updates redone
  long long a_posteriori_vacuum_floors = 0;  ///< of those, the ones given the vacuum floor
  std::string error;  ///< divergence message when the run stopped on a non-physical state
  double freestream_pressure = 0.0;  ///< p_inf, for Cp = (p - p_inf) / q_ref
  double dynamic_pressure = 0.0;  ///< q_ref = rho V^2 / 2 (p_inf when the free stream is at rest)
  // Cost of the coupling (moving bodies): host seconds in the 6-DOF calls and the per-stage
  // load reductions, seconds in the grid-motion kernels, and the residual evaluations (RK
  // stages or inner iterations) they accompany.
  double coupling_seconds = 0.0;
  double grid_motion_seconds = 0.0;
  long long residual_evaluations = 0;
  long long total_inner_iterations = 0;
  int held_steps = 0;
  double held_seconds = 0.0;  ///< wall seconds of the held (steady) steps
  // Chimera cases: seconds in the Chimera work (overlaps, hole cut and donor search, eq. (1),
  // fringe interpolation, interface fluxes) and the last step's report.
  double chimera_seconds = 0.0;
  double residual_seconds = 0.0;  ///< Chimera cases: seconds in the grids' residual evaluations
  chimera::ChimeraStepReport chimera_report;
  std::optional<PeriodicityCheck> periodicity;  ///< the last check (motion.periodicity)
};

/// \brief Runs a case on its prepared (single) zone, on Kokkos' default execution space.
RunResult run_flow_case(const FlowCase& flow_case, const mesh::PreparedZone& zone,
                        const RunObserver& observer);

/// \brief Runs a Chimera case (`flow_case.grids`, `zones[g]` grid g prepared) on Kokkos'
///        default execution space (dynamics/chimera_run.cpp).
RunResult run_chimera_case(const FlowCase& flow_case, const std::vector<mesh::PreparedZone>& zones,
                           const RunObserver& observer);

}  // namespace redyn::dynamics
