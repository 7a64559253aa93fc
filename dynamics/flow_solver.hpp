#pragma once
/// \file
/// \brief The explicit flow solver of one zone: device state, residual evaluation, stage and
///        step updates, residual norms and wall loads. The time loop with its outputs and
///        stopping rules is in flow_run.hpp; this is what one step needs.

#include "dynamics/end_time.hpp"
#include "dynamics/equation_norms.hpp"
#include "dynamics/flow_case.hpp"
#include "dynamics/initial_solution.hpp"
#include "dynamics/rigid_transform.hpp"
#include "kernels/admissibility_fallback.hpp"
#include "kernels/deterministic_sum.hpp"
#include "kernels/flow_residual.hpp"
#include "kernels/gradients.hpp"
#include "kernels/grid_motion.hpp"
#include "kernels/implicit_smoother.hpp"
#include "kernels/limiters.hpp"
#include "kernels/reconstruction.hpp"
#include "kernels/small_kernels.hpp"
#include "kernels/time_integration.hpp"
#include "kernels/wall_loads.hpp"
#include "mesh/node_colouring.hpp"
#include "mesh/prepared_zone.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace redyn::dynamics {

using mesh::Index;

/// \brief Thrown when the state stops being physical; names the node, where it is and when.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief Result of one time step.
struct StepReport {
  double dt = 0.0;         ///< global step (time-accurate), smallest local one (steady)
  EquationNorms residual;  ///< L2 over nodes of R/V per equation
  kernels::Wrench loads;
  Index first_order_edges = 0;  ///< edges the positivity safeguard set to first order (last stage)
  /// Nodes whose stage update the a-posteriori fallback redid (summed over the stages)
  Index fallback_nodes = 0;
  Index relaxed_nodes = 0;    ///< implicit step: nodes whose correction was scaled down
  double relaxation = 1.0;    ///< implicit step, time.relaxation uniform: the update's factor
  int linear_iterations = 0;  ///< Newton-Krylov step: GMRES iterations taken
  double linear_drop = 0.0;   ///< Newton-Krylov step: linear residual / initial one
};

/// \brief What a time-accurate explicit step tells a moving body and asks of it, stage by
///        stage (dynamics/flow_coupling.hpp fills these). Any may be empty.
struct StageHooks {
  std::function<void(int stage)> before_stage;  ///< move the grid to stage `stage` (0, 1, 2)
  std::function<void(double dt)> begin_step;    ///< the step's dt, known after stage 0's residual
  /// Stage `stage`'s residual is evaluated (primitives and grid of the stage state), before its
  /// update: the time to take the stage's loads (loads()).
  std::function<void(int stage)> stage_loads;
  std::function<void()> end_step;  ///< move the grid to the new time, before the step's loads
};

/// \brief Result of one inner (pseudo-time) iteration of dual time stepping.
struct InnerReport {
  EquationNorms residual;  ///< L2 over nodes of R*/V, R* = R + V dU/dt (BDF)
  kernels::Wrench loads;   ///< on the iterate before the update (its grid)
  Index relaxed_nodes = 0;
};

/// \brief The free-stream primitive state of a case (non-dimensional: by default density 1,
///        pressure 1/gamma, so sound speed 1 and |u| = Mach).
template <int Dim>
kernels::Primitive<Dim> freestream_state(const FlowCase& c) {
  const double pi = std::acos(-1.0);
  const double a = c.freestream.alpha_deg * pi / 180.0;
  const double b = c.freestream.beta_deg * pi / 180.0;
  kernels::Primitive<Dim> w;
  w.rho = c.freestream.density;
  w.p = c.freestream.pressure_given ? c.freestream.pressure : 1.0 / c.gas.gamma;
  const double speed = freestream_speed(c);
  const double direction[3] = {std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)};
  for (int k = 0; k < Dim; ++k) w.u[k] = speed * direction[k];
  return w;
}

/// \brief Explicit solver of one zone with the flux scheme `Flux` (a functor, see
///        kernels/riemann/) and first-order or MUSCL edge states (numerics.order).
template <int Dim, class ExecSpace, class Flux>
class FlowSolver {
 public:
  static constexpr int nvar = kernels::variable_count<Dim>;

  FlowSolver(const FlowCase& flow_case, const mesh::PreparedZone& zone, Flux flux)
      : m_case(flow_case),
        m_zone(zone),
        m_mesh(mesh::make_device_mesh<Dim, ExecSpace>(zone.zone, zone.metrics)),
        m_work(kernels::make_flow_workspace(m_mesh)),
        m_flux(flux),
        m_second_order(flow_case.numerics.order == 2),
        m_gradient(kernels::make_gradient_operator(m_mesh, gradient_method(flow_case.numerics))),
        m_limiter(kernels::make_limiter(m_mesh, limiter_type(flow_case.numerics),
                                        limiter_options(flow_case.numerics))),
        m_states(kernels::make_muscl_edge_states<Dim, ExecSpace>(
            m_mesh,
            m_second_order ? kernels::ReconstructionOrder::Second
                           : kernels::ReconstructionOrder::First,
            m_work.gradients, m_work.limiter, m_work.first_order_edges,
            m_limiter.type == kernels::LimiterType::VanAlbada
                ? Kokkos::View<const double*, typename ExecSpace::memory_space>(m_limiter.epsilon2)
                : Kokkos::View<const double*, typename ExecSpace::memory_space>())),
        m_gas{flow_case.gas.gamma},
        m_freestream(freestream_state<Dim>(flow_case)),
        m_node_sum("flow::node_sum", m_mesh.node_count),
        m_load_sum("flow::load_sum", m_mesh.boundary_entry_count) {
    m_moment_point = flow_case.loads.moment_point;
    m_states.positivity_safeguard = flow_case.numerics.positivity_safeguard;
    build_patch_conditions();
    if (node_limiter_constant()) {
      // phi = 1 at every node, set once: no limiter or van Albada's edge limiter.
      kernels::compute_limiters(m_limiter, m_mesh, m_work.primitive, m_work.gradients,
                                m_work.limiter);
    }
    m_implicit = kernels::make_implicit_smoother(
        m_mesh, mesh::colour_nodes(m_mesh.node_count, zone.metrics.edges), m_patches,
        implicit_options(flow_case));
    if (flow_case.numerics.a_posteriori_fallback) {
      m_fallback = kernels::make_admissibility_fallback<Dim, ExecSpace>(
          m_mesh.node_count, m_implicit.entry_patch, m_implicit.patch_parameters);
    }
    initialise();
  }

  const mesh::DeviceMesh<Dim, ExecSpace>& device_mesh() const { return m_mesh; }
  const kernels::FlowWorkspace<Dim, ExecSpace>& workspace() const { return m_work; }
  const kernels::Primitive<Dim>& freestream() const { return m_freestream; }
  const kernels::IdealGas& gas() const { return m_gas; }
  double time() const { return m_time; }

  /// \brief Switches between first-order and MUSCL edge states (only to first order when the
  ///        case asks for order 1).
  void use_second_order(bool on) {
    m_second_order = on && m_case.numerics.order == 2;
    m_states.order =
        m_second_order ? kernels::ReconstructionOrder::Second : kernels::ReconstructionOrder::First;
  }

  /// \brief Whether the workspace's gradients and limiter are those of the last residual
  ///        evaluation (second order then; false before the first one and for first order).
  bool gradients_current() const { return m_gradients_current; }

  /// \brief Keeps the current limiter values from now on (true) or recomputes them (false).
  ///        Frozen, the a-posteriori fallback is persistent too (a node it redoes keeps its
  ///        replaced fluxes: kernels/admissibility_fallback.hpp), so that the scheme stops
  ///        switching and a steady residual can converge.
  void freeze_limiter(bool frozen) { m_limiter_frozen = frozen; }
  /// \brief The node limiter values are 1 throughout (limiter none, or van Albada's limiting
  ///        per edge): set at construction, not recomputed per residual.
  bool node_limiter_constant() const {
    return m_limiter.type == kernels::LimiterType::None ||
           m_limiter.type == kernels::LimiterType::VanAlbada;
  }

  /// \brief Evaluates R(U) into the workspace, and the local time steps unless told to keep
  ///        the previous ones.
  void evaluate_residual(double cfl, bool update_time_step = true) {
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
    m_gradients_current = m_second_order;
    if (m_second_order) {
      if (m_limiter_frozen || node_limiter_constant()) {
        kernels::compute_gradients(m_gradient, m_mesh, m_work.primitive, m_work.gradients);
      } else {
        kernels::compute_gradients_and_limiters(m_gradient, m_limiter, m_mesh, m_work.primitive,
                                                m_work.gradients, m_work.limiter);
      }
    }
    kernels::compute_edge_fluxes(m_mesh, m_work, m_flux, m_states, m_gas, update_time_step);
    kernels::compute_boundary_fluxes(m_mesh, m_work, m_patches, m_gas, update_time_step);
    kernels::gather_residual(m_mesh, m_work, cfl, update_time_step);
    if (m_blanking.extent(0) > 0) {
      // Classical Chimera: hole and fringe nodes are not computed (their residual is zero, so
      // explicit updates leave them; the driver restores holes and interpolates fringes).
      const auto r = m_work.residual;
      const auto status = m_blanking;
      Kokkos::parallel_for(
          REDYN_LABEL("flow::blank_residual"), Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count),
          KOKKOS_LAMBDA(const Index i) {
            if (status(i) != 0) {
              for (int k = 0; k < nvar; ++k) r(i, k) = 0.0;
            }
          });
    }
  }

  /// \brief Classical Chimera: nodes whose `status` (one int per node, 0 = computed) is not 0
  ///        get a zero residual from now on; an empty View switches blanking off.
  void set_blanking(const Kokkos::View<int*, typename ExecSpace::memory_space>& status) {
    m_blanking = status;
  }

  // Stage by stage, for drivers that advance several grids together (dynamics/chimera_run.cpp):
  // start_step(), then per stage evaluate_residual() and update_stage(), then end_step().

  /// \brief Keeps the state at the start of the step (the RK base, and what holes go back to).
  void start_step() { copy_state(m_work.stage_start, m_work.conservative); }

  /// \brief Smallest local time step of the last residual evaluation.
  double smallest_time_step() const { return kernels::min_time_step(m_work, m_mesh.node_count); }

  /// \brief U = a U0 + b U - c dt R / V, dt the global step (> 0) or the local ones (0).
  ///        Where the new state is not physical, the a-posteriori fallback redoes the update
  ///        with first-order HLLC fluxes (numerics.a_posteriori_fallback); a node still not
  ///        physical then stops the run (DivergenceError) at this stage. Once the limiter is
  ///        frozen the fallback is persistent (freeze_limiter()). Returns the nodes the fallback
  ///        redid.
  Index update_stage(double a, double b, double c, double dt) {
    const Index suspect = kernels::update_stage(m_mesh, m_work, a, b, c, dt);
    const bool fallback = m_case.numerics.a_posteriori_fallback;
    const bool persistent = fallback && m_limiter_frozen;
    if (suspect == 0 && !(persistent && m_fallback_kept)) return 0;
    const kernels::FallbackCounts counts =
        fallback ? kernels::apply_admissibility_fallback(m_mesh, m_work, m_fallback, m_blanking,
                                                         m_gas, a, b, c, dt, persistent)
                 : kernels::FallbackCounts{};
    const Index redone = counts.redone;
    m_vacuum_floors += counts.floored;
    if (persistent && redone > 0) m_fallback_kept = true;
    if (suspect > 0 || redone > 0) check_state();
    return redone;
  }

  /// \brief Checks the state, advances the time by dt and refreshes the primitives; returns
  ///        the edges the positivity safeguard set to first order.
  Index end_step(double dt) {
    check_state();
    m_time += dt;
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
    return fallback_edges();
  }

  /// \brief Primitives from the current conservative state (after a coupling changed it).
  void refresh_primitives() { kernels::compute_primitives(m_work, m_mesh.node_count, m_gas); }

  /// \brief Node count of the grid.
  Index node_count() const { return m_mesh.node_count; }

  /// \brief Allocates the reference (t = 0) metrics of a moving grid on the device: call
  ///        once, before the time loop. The grid then moves only through move_grid().
  void enable_grid_motion() {
    if (m_moving) return;
    m_grid = kernels::make_grid_motion_metrics(
        m_mesh, mesh::build_dual_face_moments(m_zone.zone, m_zone.metrics), m_gradient);
    m_moving = true;
  }
  bool grid_moving() const { return m_moving; }

  /// \brief Puts the grid where `t` says (coordinates, normals, grid fluxes, gradient
  ///        operator; kernels/grid_motion.hpp) and takes moments about the moment point carried
  ///        with it. Only the transform's numbers cross to the device.
  void move_grid(const RigidTransform& t) {
    kernels::RigidMotion m;
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) m.rotation[k][l] = t.rotation(k, l);
      m.translation[k] = t.translation[k];
      m.reference[k] = t.mesh_reference[k];
      m.velocity[k] = t.velocity[k];
      m.angular_velocity[k] = t.angular_velocity[k];
    }
    kernels::move_grid(m_mesh, m_grid, m_gradient, m);
    const auto& p = m_case.loads.moment_point;
    const Eigen::Vector3d moved = t.apply(Eigen::Vector3d(p[0], p[1], p[2]));
    for (int k = 0; k < 3; ++k) m_moment_point[k] = moved[k];
    if (Dim == 2) m_moment_point[2] = p[2];
  }

  /// \brief The inertial point moments are taken about (loads.moment_point carried with the
  ///        grid).
  const std::array<double, 3>& moment_point() const { return m_moment_point; }

  /// \brief Sets the physical time (e.g. to 0 when a held body is released).
  void set_time(double t) { m_time = t; }

  /// \brief One SSP-RK3 step with the global time step (limited to reach `end_time`), or the
  ///        fixed step `fixed_dt` when > 0; `hooks` move the grid and take the loads of every
  ///        stage (body and flow advance with the same stages).
  StepReport step_time_accurate(double cfl, double end_time, double fixed_dt = 0.0,
                                const StageHooks& hooks = {}) {
    copy_state(m_work.stage_start, m_work.conservative);
    if (hooks.before_stage) hooks.before_stage(0);
    evaluate_residual(cfl);
    double dt = fixed_dt > 0.0 ? fixed_dt : kernels::min_time_step(m_work, m_mesh.node_count);
    dt = step_to_end_time(m_time, dt, end_time);
    if (hooks.begin_step) hooks.begin_step(dt);
    StepReport report;
    report.residual = residual_norms();
    constexpr double stages[3][3] = {
        {0.0, 1.0, 1.0}, {0.75, 0.25, 0.25}, {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}};
    for (int s = 0; s < 3; ++s) {
      if (s > 0) {
        if (hooks.before_stage) hooks.before_stage(s);
        // The later stages use the step's dt, not local steps: no wave speeds needed (the
        // local steps stay those of the step's start state).
        evaluate_residual(cfl, !(dt > 0.0));
      }
      if (hooks.stage_loads) hooks.stage_loads(s);
      const Index redone = update_stage(stages[s][0], stages[s][1], stages[s][2], dt);
      report.fallback_nodes += redone;
      // The residual of the operator the step applies: with the fallback's replaced fluxes.
      if (s == 0 && redone > 0) report.residual = residual_norms();
    }
    check_state();
    report.first_order_edges = fallback_edges();
    m_time += dt;
    report.dt = dt;
    if (hooks.end_step) hooks.end_step();
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
    report.loads = loads();
    return report;
  }

  /// \brief One multistage step with local time steps (steady state). Coefficients for
  ///        second-order upwind schemes from Blazek (2015), table 6.1: (0.1481, 0.4, 1.0).
  StepReport step_local(double cfl) {
    copy_state(m_work.stage_start, m_work.conservative);
    evaluate_residual(cfl);
    StepReport report;
    report.residual = residual_norms();
    report.dt = kernels::min_time_step(m_work, m_mesh.node_count);
    constexpr double alpha[3] = {0.1481, 0.4, 1.0};
    // The local steps of the first stage are kept for all stages of the step.
    for (int s = 0; s < 3; ++s) {
      if (s > 0) evaluate_residual(cfl, false);
      report.fallback_nodes += update_stage(1.0, 0.0, alpha[s], 0.0);
    }
    // Where the fallback acted, the residual of U0 is not that of the operator the step
    // applied: a node it redoes at every step holds its scheme's residual there for ever. The
    // last stage's residual (with the replaced fluxes) is: U = U0 - dt R / V, so U stops
    // changing exactly when it vanishes.
    if (report.fallback_nodes > 0) report.residual = residual_norms();
    check_state();
    report.first_order_edges = fallback_edges();
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
    report.loads = loads();
    return report;
  }

  /// \brief One implicit pseudo-time step with local time steps (steady state): the
  ///        Gauss-Seidel correction of kernels/implicit_smoother.hpp, relaxed where it would
  ///        change density or pressure by more than the case's bound.
  StepReport step_implicit(double cfl) {
    StepReport report = implicit_residual(cfl);
    if (m_case.time.krylov_iterations > 0) {
      newton_krylov_update(report);
    } else {
      implicit_update(report);
    }
    return report;
  }

  /// \brief The update of a Newton-Krylov step (time.krylov_iterations > 0), after
  ///        implicit_residual(): (V_i/dt_i I + dR/dU) dU = -R(U) solved by right-preconditioned
  ///        FGMRES (Saad, SIAM J. Sci. Comput. 14, 461-469, 1993, doi:10.1137/0914028) with
  ///        matrix-free products dR/dU z ~ (R(U + eps z) - R(U)) / eps of the case's own
  ///        residual (second order, limiter and boundary conditions included; Knoll & Keyes
  ///        2004, doi:10.1016/j.jcp.2003.08.010), preconditioned by the symmetric Gauss-Seidel
  ///        sweeps on the first-order Jacobian that the defect correction uses alone. The
  ///        defect correction loses stability at large CFL numbers wherever the first-order
  ///        Jacobian does not bound the second-order operator (docs/design.md); the Newton step
  ///        linearises the operator it solves. SU2's NEWTON_KRYLOV option is the same scheme.
  ///        The GMRES ends at time.krylov_iterations or when the linear residual has dropped by
  ///        time.krylov_tolerance; the correction is then relaxed as in the defect correction.
  void newton_krylov_update(StepReport& report) {
    const int m = m_case.time.krylov_iterations;
    const Index n = m_mesh.node_count;
    if (static_cast<int>(m_krylov_z.size()) != m) {
      m_krylov_v.clear();
      m_krylov_z.clear();
      for (int j = 0; j <= m; ++j) m_krylov_v.emplace_back("flow::krylov_v", n);
      for (int j = 0; j < m; ++j) m_krylov_z.emplace_back("flow::krylov_z", n);
      m_krylov_r0 = StateView("flow::krylov_r0", n);
      // The small dense arrays of the least-squares problem, sized once (no host allocation
      // in the time loop).
      m_krylov_h.assign(static_cast<std::size_t>(m + 1) * m, 0.0);
      m_krylov_g.assign(m + 1, 0.0);
      m_krylov_cs.assign(m, 0.0);
      m_krylov_sn.assign(m, 0.0);
      m_krylov_y.assign(m, 0.0);
    }
    prepare_implicit_blocks(false, true);
    copy_state(m_krylov_r0, m_work.residual);
    const double beta = std::sqrt(dot(m_krylov_r0, m_krylov_r0));
    report.linear_iterations = 0;
    report.linear_drop = 1.0;
    if (!(beta > 0.0)) return finish_newton_krylov(report, false);
    scale_into(m_krylov_v[0], m_krylov_r0, -1.0 / beta);
    const double u_norm = std::sqrt(dot(m_work.stage_start, m_work.stage_start));
    std::fill(m_krylov_h.begin(), m_krylov_h.end(), 0.0);
    std::fill(m_krylov_g.begin(), m_krylov_g.end(), 0.0);
    std::vector<double>& g = m_krylov_g;
    std::vector<double>& cs = m_krylov_cs;
    std::vector<double>& sn = m_krylov_sn;
    // H(i, j), (m + 1) x m, row-major.
    const auto h = [&](int i, int j) -> double& {
      return m_krylov_h[static_cast<std::size_t>(i) * m + j];
    };
    g[0] = beta;
    int k = 0;
    for (int j = 0; j < m; ++j) {
      // z_j = P^-1 v_j: the sweeps solve P dU = -r for the residual r, so r = -v_j.
      scale_into(m_krylov_z[j], m_krylov_v[j], -1.0);
      kernels::implicit_solve(m_mesh, m_work, m_implicit, m_krylov_z[j], m_flux, m_gas);
      copy_state(m_krylov_z[j], m_implicit.correction);
      apply_newton_operator(m_krylov_z[j], m_krylov_v[j + 1], u_norm);
      for (int i = 0; i <= j; ++i) {
        h(i, j) = dot(m_krylov_v[j + 1], m_krylov_v[i]);
        axpy(m_krylov_v[j + 1], -h(i, j), m_krylov_v[i]);
      }
      h(j + 1, j) = std::sqrt(dot(m_krylov_v[j + 1], m_krylov_v[j + 1]));
      for (int i = 0; i < j; ++i) {
        const double t = cs[i] * h(i, j) + sn[i] * h(i + 1, j);
        h(i + 1, j) = -sn[i] * h(i, j) + cs[i] * h(i + 1, j);
        h(i, j) = t;
      }
      const double r = std::hypot(h(j, j), h(j + 1, j));
      cs[j] = r > 0.0 ? h(j, j) / r : 1.0;
      sn[j] = r > 0.0 ? h(j + 1, j) / r : 0.0;
      const double next = h(j + 1, j);
      h(j, j) = r;
      h(j + 1, j) = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      k = j + 1;
      if (!(next > 0.0) || std::abs(g[j + 1]) <= m_case.time.krylov_tolerance * beta) break;
      scale_into(m_krylov_v[j + 1], m_krylov_v[j + 1], 1.0 / next);
    }
    // y = H^-1 g (upper triangular k x k), dU = sum_j y_j z_j.
    std::vector<double>& y = m_krylov_y;
    for (int i = k - 1; i >= 0; --i) {
      double t = g[i];
      for (int l = i + 1; l < k; ++l) t -= h(i, l) * y[l];
      y[i] = h(i, i) != 0.0 ? t / h(i, i) : 0.0;
    }
    kernels::fill_view<ExecSpace>(REDYN_LABEL("flow::krylov_zero"), m_implicit.correction, 0.0);
    for (int j = 0; j < k; ++j) axpy(m_implicit.correction, y[j], m_krylov_z[j]);
    report.linear_iterations = k;
    report.linear_drop = std::abs(g[k]) / beta;
    finish_newton_krylov(report, true);
  }

  /// \brief The first half of step_implicit(): the state kept, the residual, its norms and
  ///        the local steps. A driver may change the residual and the steps (Chimera
  ///        interfaces) before implicit_update().
  StepReport implicit_residual(double cfl) {
    copy_state(m_work.stage_start, m_work.conservative);
    evaluate_residual(cfl);
    local_implicit_steps(cfl);
    StepReport report;
    report.residual = residual_norms();
    report.dt = kernels::min_time_step(m_work, m_mesh.node_count);
    report.first_order_edges = fallback_edges();
    return report;
  }

  /// \brief The second half of step_implicit(): blocks, sweeps, relaxed update, loads.
  void implicit_update(StepReport& report) {
    prepare_implicit_blocks(false, true);
    const kernels::CorrectionReport correction = solve_implicit();
    report.relaxed_nodes = correction.relaxed_nodes;
    report.relaxation = correction.factor;
    report.loads = loads();
  }

  /// \brief The blocks of an implicit step: formed (steady steps, and the first inner iteration
  ///        of a dual-time step; kept uninverted in the smoother's `diagonal` when `invert` is
  ///        false, for a driver to change before invert_implicit_blocks()), or, at the later
  ///        inner iterations, only the slot fluxes (unless time.inner_jacobian is updated).
  ///        Returns whether the blocks were formed.
  bool prepare_implicit_blocks(bool dual, bool invert) {
    const bool form = !dual || m_inner_count == 0 || m_case.time.inner_jacobian_updated;
    // Allocated at the first implicit step, so that an explicit run holds no implicit arrays.
    kernels::allocate_implicit_storage(m_implicit, m_mesh);
    m_time_derivative_coefficient = dual ? m_bdf[0] / m_dual_dt : 0.0;
    if (form) {
      kernels::assemble_implicit_diagonal(m_mesh, m_work, m_implicit, m_flux, m_gas,
                                          m_time_derivative_coefficient, invert);
    } else {
      kernels::update_implicit_slot_fluxes(m_mesh, m_work, m_implicit, m_flux, m_gas);
    }
    if (dual) ++m_inner_count;
    return form;
  }
  /// \brief Marks the nodes whose state a coupling sets after every update (Chimera eq. (1)
  ///        entries): the implicit sweeps leave their corrections out of their neighbours'
  ///        (kernels::ImplicitSmoother::coupled).
  void set_coupled_nodes(const std::vector<Index>& nodes) {
    Kokkos::View<int*, typename ExecSpace::memory_space> flags("implicit::coupled",
                                                               m_mesh.node_count);
    auto host = Kokkos::create_mirror_view(flags);
    for (const Index i : nodes) host(i) = 1;
    Kokkos::deep_copy(flags, host);
    m_implicit.coupled = flags;
    m_coupled_count = 0;
    for (Index i = 0; i < m_mesh.node_count; ++i) m_coupled_count += host(i);
  }
  void invert_implicit_blocks() {
    kernels::invert_implicit_diagonal(m_implicit, m_mesh.node_count);
  }
  /// \brief The uninverted blocks (after prepare_implicit_blocks(..., false)).
  const auto& implicit_blocks() const { return m_implicit.diagonal; }

  /// \brief Sweeps, relaxed update, check, primitives; returns what the relaxation did. The
  ///        point-explicit step takes the dual-time term of the blocks prepare_implicit_blocks()
  ///        last formed (0 for a steady step), whichever driver (single grid or Chimera) calls.
  kernels::CorrectionReport solve_implicit() {
    kernels::implicit_solve(m_mesh, m_work, m_implicit, m_work.residual, m_flux, m_gas);
    const kernels::CorrectionReport correction =
        kernels::apply_implicit_correction(m_work, m_implicit, m_mesh.node_count, m_gas,
                                           point_explicit_step(m_time_derivative_coefficient));
    check_state();
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
    return correction;
  }

  /// \brief Starts a BDF2 physical step of size dt (BDF1 on the first): U^{n-1} <- U^n <- U.
  ///        Variable-step coefficients, r = dt / dt_previous:
  ///        dU/dt = (a0 U^{n+1} + a1 U^n + a2 U^{n-1}) / dt, a0 = (1 + 2r)/(1 + r),
  ///        a1 = -(1 + r), a2 = r^2/(1 + r).
  void begin_dual_step(double dt) {
    if (m_u_n.extent(0) == 0) {
      m_u_n = decltype(m_u_n)("flow::u_n", m_mesh.node_count);
      m_u_nm1 = decltype(m_u_nm1)("flow::u_nm1", m_mesh.node_count);
    }
    if (m_dual_steps > 0) copy_state(m_u_nm1, m_u_n);
    copy_state(m_u_n, m_work.conservative);
    m_dual_dt = dt;
    m_inner_count = 0;
    if (m_dual_steps == 0) {
      m_bdf = {1.0, -1.0, 0.0};
    } else {
      const double r = dt / m_dual_dt_previous;
      m_bdf = {(1.0 + 2.0 * r) / (1.0 + r), -(1.0 + r), r * r / (1.0 + r)};
      if (m_case.time.inner_extrapolation) {
        // First iterate U^n + r (U^n - U^{n-1}): an O(dt^2) start, kept only if physical.
        const auto u = m_work.conservative;
        const auto un = m_u_n;
        const auto unm1 = m_u_nm1;
        Kokkos::parallel_for(
            REDYN_LABEL("flow::extrapolate_iterate"),
            Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count), KOKKOS_LAMBDA(const Index i) {
              for (int k = 0; k < nvar; ++k) u(i, k) = un(i, k) + r * (un(i, k) - unm1(i, k));
            });
        if (kernels::first_invalid_node(m_work, m_mesh.node_count, m_gas) >= 0) {
          copy_state(m_work.conservative, m_u_n);
        }
        kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
      }
    }
  }

  /// \brief One inner iteration of dual time stepping on the current grid: R* = R(U) + V (a0 U
  ///        + a1 U^n + a2 U^{n-1}) / dt, then the implicit step with the diagonal V (1/dtau_i +
  ///        a0/dt) (local pseudo-time steps dtau_i at `inner_cfl`), its blocks formed at the
  ///        step's first inner iteration and kept for the others.
  InnerReport inner_iteration(double inner_cfl) {
    InnerReport report = inner_residual(inner_cfl);
    inner_update(report);
    return report;
  }

  /// \brief The first half of inner_iteration(): the unsteady residual R*, its norms, the
  ///        loads of the iterate and the local pseudo-time steps. A driver may change R* and
  ///        the steps (Chimera interfaces) before inner_update().
  InnerReport inner_residual(double inner_cfl) {
    copy_state(m_work.stage_start, m_work.conservative);
    evaluate_residual(inner_cfl);
    local_implicit_steps(inner_cfl);
    InnerReport report;
    report.loads = loads();
    {
      constexpr int n = nvar;
      const auto r = m_work.residual;
      const auto u = m_work.conservative;
      const auto un = m_u_n;
      const auto unm1 = m_u_nm1;
      const auto v = m_mesh.dual_volumes;
      const double a0 = m_bdf[0] / m_dual_dt, a1 = m_bdf[1] / m_dual_dt, a2 = m_bdf[2] / m_dual_dt;
      Kokkos::parallel_for(
          REDYN_LABEL("flow::unsteady_residual"),
          Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count), KOKKOS_LAMBDA(const Index i) {
            for (int k = 0; k < n; ++k) {
              r(i, k) += v(i) * (a0 * u(i, k) + a1 * un(i, k) + a2 * unm1(i, k));
            }
          });
    }
    report.residual = residual_norms(true);
    return report;
  }

  /// \brief The second half of inner_iteration(): blocks (first inner iteration of the step),
  ///        sweeps and the relaxed update.
  void inner_update(InnerReport& report) {
    // The diagonal blocks are formed at the first inner iteration of a step and kept (chord
    // iteration; forming them costs five flux evaluations per edge slot, the rest one), or
    // formed at every inner iteration (time.inner_jacobian: updated).
    prepare_implicit_blocks(true, true);
    report.relaxed_nodes = solve_implicit().relaxed_nodes;
  }

  /// \brief Accepts the iterate as U^{n+1}; the time advances by the step.
  void end_dual_step() {
    m_time += m_dual_dt;
    m_dual_dt_previous = m_dual_dt;
    ++m_dual_steps;
  }

  /// \brief How many nodes residual_norms(without_coupled) averages over.
  Index residual_norm_nodes(bool without_coupled) const {
    return without_coupled && m_implicit.coupled.extent(0) > 0 ? m_mesh.node_count - m_coupled_count
                                                               : m_mesh.node_count;
  }
  /// \brief L2 norm over nodes of R_i / V_i for each equation (deterministic); without the
  ///        coupled nodes (set_coupled_nodes()) when `without_coupled`: the dual-time inner
  ///        iterations measure their convergence so, because the residual of an eq. (1) entry
  ///        does not vanish at a converged non-matching interface (its state is the merged
  ///        volume's average, not the one its own residual gives), as overset codes leave the
  ///        interpolated fringe out of their residuals.
  EquationNorms residual_norms(bool without_coupled = false) const {
    const auto r = m_work.residual;
    const auto v = m_mesh.dual_volumes;
    const auto coupled = m_implicit.coupled;
    const bool skip = without_coupled && coupled.extent(0) > 0;
    const auto sums = m_node_sum(
        "flow::residual_norm", 0, m_mesh.node_count,
        KOKKOS_LAMBDA(const Index i, double(&out)[nvar]) {
          if (skip && coupled(i) != 0) return;
          for (int k = 0; k < nvar; ++k) {
            const double x = r(i, k) / v(i);
            out[k] += x * x;
          }
        });
    const Index counted = residual_norm_nodes(without_coupled);
    EquationNorms norms(nvar);
    for (int k = 0; k < nvar; ++k) norms[k] = counted > 0 ? std::sqrt(sums[k] / counted) : 0.0;
    return norms;
  }

  /// \brief The node with the largest density residual per unit volume of the last residual
  ///        evaluation (kernels::largest_density_residual).
  kernels::NodeValue largest_density_residual() const {
    return kernels::largest_density_residual(m_work, m_mesh.dual_volumes, m_mesh.node_count);
  }
  /// \brief The largest density and total energy of the current state.
  std::pair<double, double> largest_density_and_energy() const {
    return kernels::largest_density_and_energy(m_work, m_mesh.node_count);
  }
  /// \brief The node where max(rho / rho_ref, E / E_ref) is largest, and that value
  ///        (kernels::largest_state_growth).
  kernels::NodeValue largest_state_growth(double rho_ref, double energy_ref) const {
    return kernels::largest_state_growth(m_work, m_mesh.node_count, rho_ref, energy_ref);
  }
  /// \brief "[grid G, ]node N (x = .., y = .., z = ..)": where a diagnostic points (the
  ///        Chimera grid, the solver's node index and the node's coordinates).
  std::string describe_node(Index node) const {
    const auto& x = m_zone.zone.coordinates[node];
    return (m_case.grid_name.empty() ? "" : "grid " + m_case.grid_name + ", ") + "node " +
           std::to_string(node) + " (x = " + std::to_string(x.x) + ", y = " + std::to_string(x.y) +
           ", z = " + std::to_string(x.z) + ")";
  }

  /// \brief Pressure force and moment over the load patches (primitives must be current).
  kernels::Wrench loads() const {
    return kernels::integrate_wall_loads(m_mesh, m_work, m_load_ranges, m_freestream.p,
                                         m_moment_point, m_load_sum, m_load_weight);
  }
  /// \brief Per boundary entry, the share of the loads integral (empty: 1 everywhere); set by
  ///        a Chimera driver whose overlapping grids both hold a piece of one wall.
  void set_load_weights(const Kokkos::View<double*, typename ExecSpace::memory_space>& weight) {
    m_load_weight = weight;
  }
  /// \brief Names of the patches whose loads are integrated (case `loads.patches`).
  const std::vector<std::string>& load_patches() const { return m_load_patches; }

  /// \brief Node primitives on the host (for output).
  std::vector<std::array<double, nvar>> primitives_on_host() const {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m_work.primitive);
    std::vector<std::array<double, nvar>> out(m_mesh.node_count);
    for (Index i = 0; i < m_mesh.node_count; ++i) {
      for (int k = 0; k < nvar; ++k) out[i][k] = h(i, k);
    }
    return out;
  }

  /// \brief Current node coordinates on the host (moving grids, for output).
  std::vector<std::array<double, 3>> coordinates_on_host() const {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m_mesh.coordinates);
    std::vector<std::array<double, 3>> out(m_mesh.node_count, {0.0, 0.0, 0.0});
    for (Index i = 0; i < m_mesh.node_count; ++i) {
      for (int k = 0; k < Dim; ++k) out[i][k] = h(i, k);
    }
    return out;
  }

  /// \brief Changes the static pressure of a pressure_outlet patch (run control; copies the
  ///        patch parameters of the implicit step to the device).
  void set_boundary_pressure(const std::string& name, double pressure) {
    const auto& patches = m_zone.metrics.patches;
    for (std::size_t p = 0; p < patches.size(); ++p) {
      if (patches[p].name != name) continue;
      if (m_patches[p].parameters.kind != kernels::BoundaryKind::PressureOutlet) {
        throw std::runtime_error("set_boundary_pressure: patch '" + name +
                                 "' is not a pressure outlet");
      }
      m_patches[p].parameters.pressure = pressure;
      auto h =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m_implicit.patch_parameters);
      h(p) = m_patches[p].parameters;
      Kokkos::deep_copy(m_implicit.patch_parameters, h);
      return;
    }
    throw std::runtime_error("set_boundary_pressure: no patch '" + name + "'");
  }

  /// \brief Puts back the state of the start of the last step (the last physical one).
  void restore_last_good_state() {
    copy_state(m_work.conservative, m_work.stage_start);
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
  }

  /// \brief Node updates the a-posteriori fallback gave the vacuum floor so far
  ///        (kernels::floor_rounding_vacuum()).
  long long vacuum_floors() const { return m_vacuum_floors; }

  /// \brief The load patches' boundary entries, as [begin, end) ranges of the device arrays.
  const std::vector<std::array<Index, 2>>& load_ranges() const { return m_load_ranges; }

 private:
  Index fallback_edges() const {
    return m_second_order ? kernels::count_first_order_edges<ExecSpace>(m_work.first_order_edges,
                                                                        m_mesh.edge_count)
                          : 0;
  }

  void build_patch_conditions() {
    const auto& patches = m_zone.metrics.patches;
    for (std::size_t p = 0; p < patches.size(); ++p) {
      const auto it = m_case.boundaries.find(patches[p].name);
      if (it == m_case.boundaries.end()) {
        throw std::runtime_error(m_case.source + ": " + m_case.boundaries_key +
                                 ": no condition for patch '" + patches[p].name + "' of the mesh");
      }
      kernels::PatchCondition<Dim> c;
      c.begin = m_mesh.boundary_patch_offsets(p);
      c.end = m_mesh.boundary_patch_offsets(p + 1);
      c.parameters.freestream = m_freestream;
      c.parameters.pressure = it->second.pressure;
      c.parameters.kind = to_kernel_kind(it->second.kind);
      c.parameters.wall_pressure =
          m_case.numerics.wall_pressure == NumericsSettings::WallPressure::Reflection
              ? kernels::WallPressure::Reflection
              : kernels::WallPressure::Interior;
      m_patches.push_back(c);
      const bool listed = std::find(m_case.loads.patches.begin(), m_case.loads.patches.end(),
                                    patches[p].name) != m_case.loads.patches.end();
      const bool default_wall = !m_case.loads.none && m_case.loads.patches.empty() &&
                                it->second.kind == BoundarySettings::Kind::SlipWall;
      if (!m_case.loads.none && (listed || default_wall)) {
        m_load_ranges.push_back({c.begin, c.end});
        m_load_patches.push_back(patches[p].name);
      }
    }
    for (const auto& [name, settings] : m_case.boundaries) {
      (void)settings;
      bool found = false;
      for (const auto& p : patches) found = found || p.name == name;
      if (!found) {
        throw std::runtime_error(m_case.source + ": boundaries." + name +
                                 ": the mesh has no patch of that name");
      }
    }
    for (const auto& name : m_case.loads.patches) {
      if (!m_case.boundaries.count(name)) {
        throw std::runtime_error(m_case.source + ": loads.patches: no patch '" + name + "'");
      }
    }
  }

  static kernels::GradientMethod gradient_method(const NumericsSettings& n) {
    switch (n.gradient) {
      case NumericsSettings::Gradient::GreenGauss:
        return kernels::GradientMethod::CorrectedGreenGauss;
      case NumericsSettings::Gradient::GreenGaussPlain:
        return kernels::GradientMethod::PlainGreenGauss;
      case NumericsSettings::Gradient::LeastSquares:
        return kernels::GradientMethod::WeightedLeastSquares;
    }
    return kernels::GradientMethod::CorrectedGreenGauss;
  }

  static kernels::LimiterType limiter_type(const NumericsSettings& n) {
    switch (n.limiter) {
      case NumericsSettings::Limiter::None:
        return kernels::LimiterType::None;
      case NumericsSettings::Limiter::BarthJespersen:
        return kernels::LimiterType::BarthJespersen;
      case NumericsSettings::Limiter::Venkatakrishnan:
        return kernels::LimiterType::Venkatakrishnan;
      case NumericsSettings::Limiter::VenkatakrishnanWang:
        return kernels::LimiterType::VenkatakrishnanWang;
      case NumericsSettings::Limiter::VanAlbada:
        return kernels::LimiterType::VanAlbada;
    }
    return kernels::LimiterType::None;
  }

  static kernels::LimiterOptions limiter_options(const NumericsSettings& n) {
    kernels::LimiterOptions o;
    o.venkatakrishnan_k = n.venkatakrishnan_k;
    o.venkatakrishnan_length = n.venkatakrishnan_length;
    o.wang_epsilon = n.wang_epsilon;
    return o;
  }

  using StateView = typename kernels::FlowWorkspace<Dim, ExecSpace>::StateView;

  /// \brief sum over nodes and variables of a(i, v) b(i, v), in a deterministic order.
  double dot(const StateView& a, const StateView& b) const {
    return m_node_sum(
        "flow::krylov_dot", 0, m_mesh.node_count, KOKKOS_LAMBDA(const Index i, double(&out)[nvar]) {
          for (int v = 0; v < nvar; ++v) out[0] += a(i, v) * b(i, v);
        })[0];
  }
  /// \brief y <- x (a labelled kernel: Kokkos::deep_copy of large host Views launches a kernel
  ///        whose label it builds, an allocation per call).
  void copy_state(const StateView& y, const StateView& x) const {
    Kokkos::parallel_for(
        REDYN_LABEL("flow::copy_state"), Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count),
        KOKKOS_LAMBDA(const Index i) {
          for (int v = 0; v < nvar; ++v) y(i, v) = x(i, v);
        });
  }
  /// \brief y <- y + a x.
  void axpy(const StateView& y, double a, const StateView& x) const {
    Kokkos::parallel_for(
        REDYN_LABEL("flow::krylov_axpy"), Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count),
        KOKKOS_LAMBDA(const Index i) {
          for (int v = 0; v < nvar; ++v) y(i, v) += a * x(i, v);
        });
  }
  /// \brief y <- a x (y may be x).
  void scale_into(const StateView& y, const StateView& x, double a) const {
    Kokkos::parallel_for(
        REDYN_LABEL("flow::krylov_scale"), Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count),
        KOKKOS_LAMBDA(const Index i) {
          for (int v = 0; v < nvar; ++v) y(i, v) = a * x(i, v);
        });
  }

  /// \brief w = V_i/dt_i z + (R(U + eps z) - R(U)) / eps at the step's state U (stage_start,
  ///        residual R(U) in m_krylov_r0, local steps kept), with eps = 1e-7 (1 + |U|) / |z|
  ///        (Knoll & Keyes 2004, eq. 11). Leaves U and its primitives as they were.
  void apply_newton_operator(const StateView& z, const StateView& w, double u_norm) {
    const double z_norm = std::sqrt(dot(z, z));
    const auto u = m_work.conservative;
    const auto u0 = m_work.stage_start;
    const auto r = m_work.residual;
    const auto r0 = m_krylov_r0;
    const auto volumes = m_mesh.dual_volumes;
    const auto dt = m_work.time_step;
    if (!(z_norm > 0.0)) {
      kernels::fill_view<ExecSpace>(REDYN_LABEL("flow::krylov_zero"), w, 0.0);
      return;
    }
    const double eps = 1e-7 * (1.0 + u_norm) / z_norm;
    Kokkos::parallel_for(
        REDYN_LABEL("flow::krylov_perturb"), Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count),
        KOKKOS_LAMBDA(const Index i) {
          for (int v = 0; v < nvar; ++v) u(i, v) = u0(i, v) + eps * z(i, v);
        });
    evaluate_residual(0.0, false);
    Kokkos::parallel_for(
        REDYN_LABEL("flow::krylov_product"), Kokkos::RangePolicy<ExecSpace>(0, m_mesh.node_count),
        KOKKOS_LAMBDA(const Index i) {
          const double d = volumes(i) / dt(i);
          for (int v = 0; v < nvar; ++v) w(i, v) = d * z(i, v) + (r(i, v) - r0(i, v)) / eps;
        });
    copy_state(m_work.conservative, m_work.stage_start);
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
  }

  /// \brief The end of a Newton-Krylov step: the residual of the step's state back in the
  ///        workspace, the relaxed update (when `update`), check, primitives, loads.
  void finish_newton_krylov(StepReport& report, bool update) {
    copy_state(m_work.residual, m_krylov_r0);
    if (update) {
      const kernels::CorrectionReport correction = kernels::apply_implicit_correction(
          m_work, m_implicit, m_mesh.node_count, m_gas, point_explicit_step(0.0));
      report.relaxed_nodes = correction.relaxed_nodes;
      report.relaxation = correction.factor;
      check_state();
    }
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
    report.loads = loads();
  }

  /// \brief The local steps of an implicit step or inner iteration at CFL number `cfl` (just
  ///        computed by evaluate_residual()) times the nodes' local CFL factors, and `cfl` kept
  ///        for the point-explicit step. Allocates the implicit arrays at the first implicit
  ///        step (so an explicit run holds none).
  void local_implicit_steps(double cfl) {
    m_implicit_cfl = cfl;
    kernels::allocate_implicit_storage(m_implicit, m_mesh);
    kernels::scale_implicit_time_steps(m_work, m_implicit, m_mesh.node_count);
  }

  /// \brief The point-explicit step of nodes whose implicit correction cannot be applied
  ///        (kernels::PointExplicitStep), with the dual-time term c = 3/(2 dt) (0 steady).
  kernels::PointExplicitStep<ExecSpace> point_explicit_step(
      double time_derivative_coefficient) const {
    kernels::PointExplicitStep<ExecSpace> p;
    p.volumes = m_mesh.dual_volumes;
    p.step_ratio = kernels::point_explicit_cfl / m_implicit_cfl;
    p.time_derivative_coefficient = time_derivative_coefficient;
    return p;
  }

  static kernels::ImplicitOptions implicit_options(const FlowCase& c) {
    kernels::ImplicitOptions o;
    o.sweeps = c.time.implicit_sweeps;
    o.deferred_storage = true;
    o.jacobian = c.time.implicit_jacobian_stored ? kernels::ImplicitJacobian::Stored
                                                 : kernels::ImplicitJacobian::MatrixFree;
    o.max_relative_change = c.time.max_relative_change;
    o.uniform_relaxation = c.time.relaxation == TimeSettings::Relaxation::Uniform;
    o.adapt_local_cfl = c.time.local_cfl_adaptation;
    // Extrapolating Chimera interfaces merge the interface nodes' blocks before inversion.
    for (const auto& [name, b] : c.boundaries) {
      o.keep_blocks = o.keep_blocks || b.kind == BoundarySettings::Kind::ChimeraExtrapolation;
    }
    return o;
  }

  static kernels::BoundaryKind to_kernel_kind(BoundarySettings::Kind k) {
    switch (k) {
      case BoundarySettings::Kind::SlipWall:
        return kernels::BoundaryKind::SlipWall;
      case BoundarySettings::Kind::Farfield:
        return kernels::BoundaryKind::Farfield;
      case BoundarySettings::Kind::SupersonicInflow:
        return kernels::BoundaryKind::SupersonicInflow;
      case BoundarySettings::Kind::SupersonicOutflow:
        return kernels::BoundaryKind::SupersonicOutflow;
      case BoundarySettings::Kind::PressureOutlet:
        return kernels::BoundaryKind::PressureOutlet;
      case BoundarySettings::Kind::Symmetry:
        return kernels::BoundaryKind::Symmetry;
      case BoundarySettings::Kind::ChimeraExtrapolation:
        return kernels::BoundaryKind::SupersonicOutflow;
      case BoundarySettings::Kind::ChimeraFlux:
        return kernels::BoundaryKind::Coupled;
    }
    return kernels::BoundaryKind::SlipWall;
  }

  void initialise() {
    auto h = Kokkos::create_mirror_view(m_work.conservative);
    const auto& x = m_zone.zone.coordinates;
    const InitialSettings& ic = m_case.initial;
    const auto from_settings = [&](const StateSettings& s) {
      kernels::Primitive<Dim> w;
      w.rho = s.density;
      w.p = s.pressure;
      for (int k = 0; k < Dim; ++k) w.u[k] = s.velocity[k];
      return w;
    };
    // initial.type solution: node primitives of an earlier run on the same mesh.
    const std::vector<std::array<double, 5>> restart =
        ic.kind == InitialSettings::Kind::Solution ? read_initial_solution(m_case, m_zone.zone)
                                                   : std::vector<std::array<double, 5>>{};
    for (Index i = 0; i < m_mesh.node_count; ++i) {
      kernels::Primitive<Dim> w = m_freestream;
      const double xi[3] = {x[i].x, x[i].y, x[i].z};
      if (ic.kind == InitialSettings::Kind::Riemann) {
        w = from_settings(xi[ic.axis] < ic.position ? ic.left : ic.right);
      } else if (ic.kind == InitialSettings::Kind::IsentropicVortex) {
        w = vortex_state(xi);
      } else if (ic.kind == InitialSettings::Kind::Solution) {
        const auto& r = restart[static_cast<std::size_t>(i)];
        w.rho = r[0];
        for (int k = 0; k < Dim; ++k) w.u[k] = r[1 + k];
        w.p = r[4];
      }
      const kernels::Conservative<Dim> q = kernels::to_conservative(w, m_gas);
      h(i, 0) = q.rho;
      for (int k = 0; k < Dim; ++k) h(i, 1 + k) = q.m[k];
      h(i, Dim + 1) = q.E;
    }
    Kokkos::deep_copy(m_work.conservative, h);
    kernels::compute_primitives(m_work, m_mesh.node_count, m_gas);
  }

  /// Isentropic vortex (Yee, Sandham & Djomehri 1999, doi:10.1006/jcph.1999.6176) on the free
  /// stream: du = eps/(2 pi) e^((1-r^2)/2) (-dy, dx), dT = -(g-1) eps^2/(8 g pi^2) e^(1-r^2),
  /// isentropic (p/rho^g of the free stream); lengths in units of the core radius.
  kernels::Primitive<Dim> vortex_state(const double (&x)[3]) const {
    const InitialSettings& ic = m_case.initial;
    const double pi = std::acos(-1.0);
    const double g = m_gas.gamma;
    const double dx = (x[0] - ic.vortex_center[0]) / ic.vortex_radius;
    const double dy = (x[1] - ic.vortex_center[1]) / ic.vortex_radius;
    const double r2 = dx * dx + dy * dy;
    const double eps = ic.vortex_strength;
    const kernels::Primitive<Dim>& inf = m_freestream;
    const double t_inf = inf.p / inf.rho;
    const double t = t_inf - (g - 1.0) * eps * eps / (8.0 * g * pi * pi) * std::exp(1.0 - r2);
    const double entropy = inf.p / std::pow(inf.rho, g);
    kernels::Primitive<Dim> w = inf;
    w.rho = std::pow(t / (entropy), 1.0 / (g - 1.0));
    w.p = w.rho * t;
    const double amplitude = eps / (2.0 * pi) * std::exp(0.5 * (1.0 - r2)) * std::sqrt(g * t_inf);
    w.u[0] += -amplitude * dy;
    w.u[1] += amplitude * dx;
    return w;
  }

  void check_state() const {
    const Index bad = kernels::first_invalid_node(m_work, m_mesh.node_count, m_gas);
    if (bad < 0) return;
    throw DivergenceError("non-physical state (NaN, or density or pressure <= 0) at " +
                          describe_node(bad));
  }

  FlowCase m_case;
  const mesh::PreparedZone& m_zone;
  mesh::DeviceMesh<Dim, ExecSpace> m_mesh;
  kernels::FlowWorkspace<Dim, ExecSpace> m_work;
  Flux m_flux;
  bool m_second_order;
  bool m_gradients_current = false;
  bool m_limiter_frozen = false;
  kernels::GradientOperator<Dim, ExecSpace> m_gradient;
  kernels::Limiter<Dim, ExecSpace> m_limiter;
  kernels::MusclEdgeStates<Dim, ExecSpace> m_states;
  kernels::IdealGas m_gas;
  kernels::Primitive<Dim> m_freestream;
  kernels::DeterministicSum<nvar, ExecSpace> m_node_sum;
  kernels::DeterministicSum<6, ExecSpace> m_load_sum;
  kernels::AdmissibilityFallback<Dim, ExecSpace> m_fallback;
  bool m_fallback_kept = false;   ///< the persistent fallback holds nodes
  long long m_vacuum_floors = 0;  ///< node updates the fallback gave the vacuum floor
  kernels::ImplicitSmoother<Dim, ExecSpace> m_implicit;
  Index m_coupled_count = 0;    ///< nodes flagged in m_implicit.coupled
  double m_implicit_cfl = 1.0;  ///< CFL number of the last implicit step or inner iteration
  /// The dual-time term a0/dt of the last prepare_implicit_blocks() (0: steady step).
  double m_time_derivative_coefficient = 0.0;
  std::vector<typename kernels::FlowWorkspace<Dim, ExecSpace>::StateView> m_krylov_v, m_krylov_z;
  typename kernels::FlowWorkspace<Dim, ExecSpace>::StateView m_krylov_r0;
  std::vector<double> m_krylov_h, m_krylov_g, m_krylov_cs, m_krylov_sn, m_krylov_y;
  std::vector<kernels::PatchCondition<Dim>> m_patches;
  std::vector<std::array<Index, 2>> m_load_ranges;
  std::vector<std::string> m_load_patches;  ///< names of m_load_ranges' patches
  Kokkos::View<const double*, typename ExecSpace::memory_space> m_load_weight;
  double m_time = 0.0;
  std::array<double, 3> m_moment_point{};
  bool m_moving = false;
  kernels::GridMotionMetrics<Dim, ExecSpace> m_grid;
  typename kernels::FlowWorkspace<Dim, ExecSpace>::StateView m_u_n, m_u_nm1;
  std::array<double, 3> m_bdf{1.0, -1.0, 0.0};
  double m_dual_dt = 0.0;
  double m_dual_dt_previous = 0.0;
  int m_dual_steps = 0;
  int m_inner_count = 0;  ///< inner iterations of the current physical step
  Kokkos::View<int*, typename ExecSpace::memory_space> m_blanking;
};

}  // namespace redyn::dynamics
