#pragma once
/// \file
/// \brief Typed description of a flow case: everything a run needs, with defaults. Parsed from
///        YAML only in apps/ (apps/case_config.*), echoed back complete into case.resolved.yaml.

#include "dynamics/body_settings.hpp"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace redyn::dynamics {

/// \brief Ideal gas.
struct GasSettings {
  double gamma = 1.4;

  friend bool operator==(const GasSettings&, const GasSettings&) = default;
};

/// \brief Reference (free-stream) state, non-dimensional by default: density 1, pressure
///        1/gamma, so that the speed of sound is 1 and velocity magnitude equals the Mach number.
struct FreestreamSettings {
  double mach = 0.5;
  double alpha_deg = 0.0;  ///< angle of attack: rotation of the velocity in the x-y plane
  double beta_deg = 0.0;   ///< sideslip (3-D): rotation towards +z
  double density = 1.0;
  double pressure = 1.0 / 1.4;  ///< replaced by 1/gamma unless given
  bool pressure_given = false;

  friend bool operator==(const FreestreamSettings&, const FreestreamSettings&) = default;
};

/// \brief A uniform primitive state given in a case file.
struct StateSettings {
  double density = 1.0;
  std::array<double, 3> velocity{0.0, 0.0, 0.0};
  double pressure = 1.0;

  friend bool operator==(const StateSettings&, const StateSettings&) = default;
};

/// \brief Initial condition.
struct InitialSettings {
  enum class Kind { Freestream, Riemann, IsentropicVortex, Solution };
  Kind kind = Kind::Freestream;
  /// Solution: node fields (Density, VelocityX/Y[/Z], Pressure) of a ReDyn solution.cgns of the
  /// same mesh (same nodes in the same order; dynamics/initial_solution.hpp), absolute path.
  std::string file;
  // Riemann problem: left state for x_axis < position, right state beyond.
  int axis = 0;  ///< 0 = x, 1 = y, 2 = z
  double position = 0.5;
  StateSettings left;
  StateSettings right;
  // Isentropic vortex (Yee, Sandham & Djomehri 1999) superposed on the free stream.
  std::array<double, 3> vortex_center{5.0, 5.0, 0.0};
  double vortex_strength = 5.0;  ///< epsilon
  double vortex_radius = 1.0;

  friend bool operator==(const InitialSettings&, const InitialSettings&) = default;
};

/// \brief Boundary condition of one patch (by name).
struct BoundarySettings {
  enum class Kind {
    SlipWall,
    Farfield,
    SupersonicInflow,
    SupersonicOutflow,
    PressureOutlet,
    Symmetry,
    /// Set by the Chimera set-up on coupled patches, never read from a case file: the
    /// extrapolating interface (the interior state's flux, eq. (1) after each update) and the
    /// conservative one (no boundary flux; the interface fluxes are added to the residual).
    ChimeraExtrapolation,
    ChimeraFlux
  };
  Kind kind = Kind::SlipWall;
  double pressure = 0.0;  ///< PressureOutlet: static pressure
  bool pressure_given = false;

  friend bool operator==(const BoundarySettings&, const BoundarySettings&) = default;
};

/// \brief Spatial discretisation.
struct NumericsSettings {
  enum class Flux { Roe, Hllc, AusmPlusUp };
  enum class Gradient { GreenGauss, GreenGaussPlain, LeastSquares };
  enum class Limiter { None, BarthJespersen, Venkatakrishnan, VenkatakrishnanWang, VanAlbada };
  enum class WallPressure { Interior, Reflection };
  Flux flux = Flux::Roe;
  double entropy_fix = 0.1;  ///< Roe: Harten entropy-fix fraction of the spectral radius
  /// Roe: the same fix on the entropy and shear waves (Harten & Hyman 1983); 0 = none.
  double linear_wave_fix = 0.0;
  int order = 2;  ///< 1 or 2 (MUSCL)
  Gradient gradient = Gradient::GreenGauss;
  Limiter limiter = Limiter::Venkatakrishnan;
  /// Venkatakrishnan's K in eps^2 = (K L)^3; also van Albada's eps^2 (the same form).
  double venkatakrishnan_k = 5.0;
  /// Venkatakrishnan length L in eps^2 = (K L)^3: 0 = each node's dual-cell size (the original
  /// definition), > 0 = that length everywhere (SU2's reference-length form).
  double venkatakrishnan_length = 0.0;
  bool positivity_safeguard = true;  ///< first order on edges whose reconstruction is not positive
  /// Explicit stages: first-order HLLC fluxes on the edges of nodes whose update is not
  /// physical, and the update redone there (kernels/admissibility_fallback.hpp).
  bool a_posteriori_fallback = true;
  /// Steps run at first order before switching to `order` (start-up of strong-shock cases,
  /// where an impulsive start at second order can overshoot to negative pressure).
  int first_order_steps = 0;
  /// Steady runs: keep the limiter values of this step from then on (0: never). Limiters that
  /// switch at every step stall the residual of strong-shock cases; frozen, the scheme can
  /// converge (SU2's LIMITER_ITER does the same).
  int freeze_limiter_after = 0;
  /// venkatakrishnan_wang: eps = wang_epsilon (W_max - W_min) per primitive, the range over the
  /// grid (Wang 1996, doi:10.2514/6.1996-2091; SU2's VENKATAKRISHNAN_WANG).
  double wang_epsilon = 0.05;
  /// Pressure of slip walls and symmetry planes: the wall node's own (interior) or that of the
  /// reflection (mirror-state) Riemann problem (kernels/boundary_flux.hpp).
  WallPressure wall_pressure = WallPressure::Interior;

  friend bool operator==(const NumericsSettings&, const NumericsSettings&) = default;
};

/// \brief Time integration.
struct TimeSettings {
  enum class Mode { Steady, Unsteady };
  /// Steady pseudo-time scheme: explicit 3-stage local stepping, or the matrix-free implicit
  /// step (kernels/implicit_smoother.hpp), which takes CFL numbers of 10-1000.
  enum class SteadyScheme { Multistage, Implicit };
  Mode mode = Mode::Steady;
  SteadyScheme steady_scheme = SteadyScheme::Multistage;
  int implicit_sweeps = 2;  ///< symmetric Gauss-Seidel sweeps per implicit step
  /// Implicit steps: the off-diagonal flux-Jacobian blocks kept from the assembly (true: one
  /// nvar x nvar block per node-edge slot, the sweeps are block products) or applied by a
  /// directional finite difference of the flux in every sweep (false: nothing stored).
  bool implicit_jacobian_stored = true;
  double max_relative_change = 0.5;  ///< implicit step: |d rho|/rho, |d p|/p bound per node
  /// How an implicit correction that breaks max_relative_change is scaled: PerNode halves it
  /// at each such node only; Uniform scales the whole correction by the smallest of those
  /// factors, which keeps the Newton direction (a damped Newton step; with cfl_adapt the
  /// factor also sets the next CFL number, see cfl_adapt).
  enum class Relaxation { PerNode, Uniform };
  Relaxation relaxation = Relaxation::PerNode;
  /// Implicit steps and inner iterations: per-node CFL factors, halved at a node whose
  /// correction was relaxed and regrown by 1.25 a step otherwise (kernels::ImplicitOptions::
  /// adapt_local_cfl).
  bool local_cfl_adaptation = true;
  /// Steady implicit step: 0 = defect correction (the symmetric Gauss-Seidel sweeps on the
  /// first-order Jacobian give the update); N > 0 = Newton-Krylov, at most N (F)GMRES
  /// iterations on the Jacobian of the case's own residual (matrix-free finite differences),
  /// preconditioned by those sweeps.
  int krylov_iterations = 0;
  double krylov_tolerance = 0.1;  ///< Newton-Krylov: linear residual drop that ends the GMRES
  double cfl = 0.8;
  double cfl_start = 0.0;  ///< CFL ramp: from cfl_start (0: no ramp) to cfl over cfl_ramp_steps
  int cfl_ramp_steps = 0;
  /// Steady runs: switched evolution relaxation (Mulder & van Leer, J. Comput. Phys. 59,
  /// 232-246, 1985, doi:10.1016/0021-9991(85)90144-5) instead of the ramp: the CFL number of
  /// step n is cfl_start r_ref / r_{n-1} within [cfl_start, cfl] (r the density residual,
  /// r_ref the first step's, taken again at the switch to second order). With Newton-Krylov
  /// steps also bounded as SU2's CFL_ADAPT does: a step whose linear residual fell by less than
  /// half bounds the next CFL numbers by half its own, a bound that then grows 10 % per step.
  /// With relaxation Uniform the CFL number follows the update instead (pseudo-transient
  /// continuation with a physicality check, as SU2's CFL_ADAPT with its under-relaxation
  /// factor; Ceze & Fidkowski, Int. J. Numer. Meth. Eng. 102, 2015): from cfl_start, times
  /// 1.5 after a full step (factor 1) whose linear solve halved its residual, times 0.1 after a
  /// factor below 0.1, times 0.5 after a linear solve that did not halve it, kept otherwise;
  /// within [cfl_start, cfl].
  bool cfl_adapt = false;
  double end_time = 0.0;  ///< unsteady: physical end time
  int max_steps = 10000;
  double residual_drop_orders = 8.0;  ///< steady: stop when the density residual dropped this much
  /// Steady: stop as diverged when the density residual rose this many orders above the first
  /// step's (an impulsive start's is the largest a converging run sees), naming the node with
  /// the largest density residual. Catches an iteration that blows up while every state stays
  /// physical, which the non-physical state check cannot see.
  double divergence_orders = 3.0;
  /// Every run: stop as diverged when some node's density or total energy exceeds this
  /// multiple of the initial state's largest (the free stream, or the case's initial states),
  /// naming that node. Behind a Mach 20 shock density and energy are about 6 and 5 times the
  /// free stream's; a run whose states grow 1000-fold is garbage even while every state stays
  /// positive, e.g. a dual-time run that blows up.
  double divergence_growth_factor = 1000.0;
  double coefficient_tolerance = 0.0;  ///< steady: and/or coefficients vary less than this ...
  int coefficient_window = 100;        ///< ... over this many steps (0 tolerance: not used)

  /// Unsteady scheme: explicit SSP-RK3 with the global (CFL) step, or dual time stepping:
  /// BDF2 physical steps (BDF1 first step), each solved by inner pseudo-time iterations of the
  /// implicit step with local pseudo-time steps (Jameson 1991, AIAA 91-1596).
  enum class UnsteadyScheme { Rk3, DualTime };
  UnsteadyScheme unsteady_scheme = UnsteadyScheme::Rk3;
  /// Physical step: required for dual time; RK3 uses it when > 0 (else the CFL step).
  double time_step = 0.0;
  int inner_iterations = 40;  ///< dual time: at most this many inner iterations per step
  double inner_tolerance =
      3.0;  ///< dual time: stop when the unsteady residual dropped this many orders
  double inner_cfl = 100.0;  ///< dual time: pseudo-time CFL of the inner iterations
  /// Dual time: start the inner iterations from the linear extrapolation of the last two steps
  /// (off: from U^n).
  bool inner_extrapolation = false;
  /// Dual time: the implicit blocks of the inner iterations formed at the first inner
  /// iteration of a step and kept (frozen, a chord iteration: cheaper), or formed at every
  /// inner iteration (updated: robust when the state changes much within a step, e.g. the
  /// transonic capsule, where the frozen blocks let the inner iterations diverge).
  bool inner_jacobian_updated = false;

  friend bool operator==(const TimeSettings&, const TimeSettings&) = default;
};

/// \brief Wall-load integration and coefficients.
struct LoadSettings {
  std::vector<std::string> patches;  ///< empty: every slip-wall patch
  double reference_area = 1.0;       ///< 2-D: reference length times unit span
  double reference_length = 1.0;
  std::array<double, 3> moment_point{0.25, 0.0, 0.0};
  /// Set by the Chimera set-up for a grid that carries none of the load patches (an empty
  /// `patches` list would mean every slip wall).
  bool none = false;

  friend bool operator==(const LoadSettings&, const LoadSettings&) = default;
};

/// \brief What is written and how often.
struct OutputSettings {
  int history_interval = 1;
  int solution_interval = 0;  ///< 0: only at the end
  bool surface = true;
  enum class Progress { Auto, Always, Never };
  Progress progress = Progress::Auto;  ///< progress line on a terminal, plain log lines otherwise

  friend bool operator==(const OutputSettings&, const OutputSettings&) = default;
};

/// \brief Forced harmonic motion in the form the derivatives analysis reads (docs/derivatives.md):
///        pitch alpha = mean_alpha_deg + amplitude_deg sin(omega t + phase_deg) about the body
///        reference point, and/or plunge y = plunge_amplitude sin(omega t + plunge_phase_deg);
///        omega given, or from the reduced frequency k = omega L_ref / (2 V_inf).
/// \brief When a forced-oscillation run is periodic enough to stop (motion.periodicity): at
///        every whole period from startup_periods + analysis_periods on, the harmonics of the
///        last period are compared with those of the period before (the periodic change of
///        dynamics/harmonic_analysis.hpp); the run stops at the first period where the change
///        is below the tolerance, else at time.end_time. The derivatives are those of the last
///        analysis_periods periods.
struct PeriodicitySettings {
  bool enabled = false;
  double tolerance = 1e-2;  ///< largest change of offset or harmonic part, relative to A1
  int startup_periods = 1;  ///< periods never analysed
  int analysis_periods = 3;

  friend bool operator==(const PeriodicitySettings&, const PeriodicitySettings&) = default;
};

/// \brief A prescribed harmonic motion (dynamics/forced_oscillation.hpp for the analysis):
///        pitch about the pivot (the body's z axis), plunge along y, both together, or yaw (3-D)
///        about the body's vertical axis at the mean angle of attack (nose right positive; the
///        yaw amplitude is amplitude_deg).
struct ForcedMotionSettings {
  enum class Kind { Pitch, Plunge, PitchPlunge, Yaw };
  Kind kind = Kind::Pitch;
  double omega = 0.0;
  double k = 0.0;
  bool k_given = false;
  double amplitude_deg = 0.0;
  double mean_alpha_deg = 0.0;  ///< effective mean angle of attack (free-stream alpha included)
  double phase_deg = 0.0;
  double plunge_amplitude = 0.0;
  double plunge_phase_deg = 0.0;
  PeriodicitySettings periodicity;

  friend bool operator==(const ForcedMotionSettings&, const ForcedMotionSettings&) = default;
};

/// \brief A moving body carrying the grid: its 6-DOF description, how it couples with the flow,
///        and an optional hold-then-release start.
struct MovingBodySettings {
  bool enabled = false;  ///< a `body:` or `motion:` section was given
  BodySettings body;     ///< dofs, laws and integrator scheme resolved from the case
  bool forced_given = false;
  ForcedMotionSettings forced;
  /// Dual time: strong coupling (loads handed to the BDF2 body every inner iteration) or loose
  /// (one predictor-corrector exchange per step).
  enum class Coupling { Strong, Loose };
  Coupling coupling = Coupling::Strong;
  /// Hold-then-release: the body is held at its initial state while steady implicit iterations
  /// (local time steps, CFL ramped from hold_cfl / 25 to `hold_cfl` over 100 steps) converge
  /// the flow; the release controller
  /// (dynamics/release_controller.hpp) lets it go when the density residual dropped
  /// `hold_residual_drop_orders` or the coefficients vary less than `hold_coefficient_tolerance`
  /// over `hold_coefficient_window` steps, or after `hold_max_steps`.
  bool hold = false;
  int hold_max_steps = 3000;
  double hold_cfl = 50.0;
  double hold_residual_drop_orders = 6.0;
  double hold_coefficient_tolerance = 0.0;
  int hold_coefficient_window = 50;

  friend bool operator==(const MovingBodySettings&, const MovingBodySettings&) = default;
};

/// \brief One grid of a Chimera case: its mesh, the conditions of its own patches and whether it
///        moves with the case's body.
struct GridSettings {
  std::string name;
  std::string mesh;  ///< mesh file or generator spec
  std::map<std::string, BoundarySettings> boundaries;
  bool moves_with_body = false;  ///< `motion: body` (else `fixed`)

  friend bool operator==(const GridSettings&, const GridSettings&) = default;
};

/// \brief A common-surface interface between patch `patch_a` of grid `grid_a` and `patch_b` of
///        `grid_b` (docs/chimera.md): the seed paper's extrapolating coupling, eq. (1), or the
///        conservative sliding-interface fluxes.
struct InterfaceSettings {
  enum class Coupling { Extrapolation, Conservative };
  /// Partner states of eq. (1): nodal (the paper's), carried to the receiving point with the
  /// partner's limited primitive gradient, or corrected by the pair's mean conservative
  /// gradient (chimera::PartnerStates).
  enum class PartnerStates { Nodal, Gradient, MeanGradient };
  std::string name;
  std::string grid_a, patch_a, grid_b, patch_b;
  Coupling coupling = Coupling::Extrapolation;
  PartnerStates partner_states = PartnerStates::Nodal;
  double gap_tolerance = 0.5;          ///< in piece sizes (chimera::OverlapSettings)
  double min_normal_opposition = 0.5;  ///< -n_a . n_b of partnering pieces

  friend bool operator==(const InterfaceSettings&, const InterfaceSettings&) = default;
};

/// \brief One grid of the classical overlapping pair: its wall patches cut holes in the other
///        grid, its outer patches make its outer fringe.
struct OversetGridEntry {
  std::string grid;
  std::vector<std::string> wall;
  std::vector<std::string> outer;

  friend bool operator==(const OversetGridEntry&, const OversetGridEntry&) = default;
};

/// \brief Classical overlapping Chimera of two grids (chimera::OversetSettings).
struct OversetCaseSettings {
  bool enabled = false;
  std::array<OversetGridEntry, 2> grids;
  double hole_offset = 0.0;
  bool fringe_donors = true;
  int max_walk_steps = 64;

  friend bool operator==(const OversetCaseSettings&, const OversetCaseSettings&) = default;
};

/// \brief How the grids of a Chimera case are coupled.
struct ChimeraSettings {
  std::vector<InterfaceSettings> interfaces;
  OversetCaseSettings overset;

  friend bool operator==(const ChimeraSettings&, const ChimeraSettings&) = default;
};

/// \brief A complete flow case.
struct FlowCase {
  std::string name = "case";
  std::string source;  ///< the case file (for messages)
  std::string mesh;    ///< mesh file or generator spec
  /// The Chimera grid a per-grid case integrates (dynamics/chimera_flow.hpp grid_case), named
  /// in the solver's messages; empty for a single-grid case.
  std::string grid_name;
  bool renumber = true;
  GasSettings gas;
  FreestreamSettings freestream;
  InitialSettings initial;
  std::map<std::string, BoundarySettings> boundaries;  ///< patch name -> condition
  /// Where `boundaries` comes from, for messages: "boundaries", or "grids.<name>.boundaries"
  /// for one grid of a Chimera case (dynamics/chimera_flow.hpp).
  std::string boundaries_key = "boundaries";
  NumericsSettings numerics;
  TimeSettings time;
  LoadSettings loads;
  OutputSettings output;
  MovingBodySettings motion;
  /// Chimera case: several grids (then `mesh` and `boundaries` are unused) and their coupling.
  std::vector<GridSettings> grids;
  ChimeraSettings chimera;

  friend bool operator==(const FlowCase&, const FlowCase&) = default;
};

/// \brief Free-stream speed V = M a_inf of the case (non-dimensional by default: density 1,
///        pressure 1/gamma, so a_inf = 1 and V = Mach).
inline double freestream_speed(const FlowCase& c) {
  const double pressure = c.freestream.pressure_given ? c.freestream.pressure : 1.0 / c.gas.gamma;
  return c.freestream.mach * std::sqrt(c.gas.gamma * pressure / c.freestream.density);
}

}  // namespace redyn::dynamics
