#include "dynamics/flow_run.hpp"

#include "dynamics/flow_coupling.hpp"
#include "dynamics/flow_solver.hpp"
#include "dynamics/run_support.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>

namespace redyn::dynamics {
namespace {

using Clock = std::chrono::steady_clock;

template <int Dim, class Flux>
RunResult run_with(const FlowCase& c, const mesh::PreparedZone& zone, const RunObserver& observer,
                   const Flux& flux) {
  using Space = Kokkos::DefaultExecutionSpace;
  FlowSolver<Dim, Space, Flux> solver(c, zone, flux);
  const auto& inf = solver.freestream();
  RunResult result;
  result.nodes = zone.zone.node_count();
  result.freestream_pressure = inf.p;
  result.dynamic_pressure = reference_dynamic_pressure(c, inf.rho, inf.p);
  const bool unsteady = c.time.mode == TimeSettings::Mode::Unsteady;
  const bool dual = unsteady && c.time.unsteady_scheme == TimeSettings::UnsteadyScheme::DualTime;
  double speed2 = 0.0;
  for (int k = 0; k < Dim; ++k) speed2 += inf.u[k] * inf.u[k];
  const double speed = std::sqrt(speed2);
  // Moving body: the grid follows it from the start.
  std::optional<BodyMotion> body;
  if (c.motion.enabled) {
    const BodySettings settings = resolve_body_settings(c, speed, Dim);
    body.emplace(settings);
    solver.enable_grid_motion();
    solver.move_grid(body->transform());
  }
  const bool prescribed = body && body->fully_prescribed();
  const bool strong = c.motion.coupling == MovingBodySettings::Coupling::Strong;
  RunControl control(body && c.motion.hold);
  bool loose_started = false;
  const auto start = Clock::now();
  using Seconds = std::chrono::duration<double>;
  const auto timed = [](double& total, const auto& work) {
    const auto t0 = Clock::now();
    work();
    total += Seconds(Clock::now() - t0).count();
  };
  const auto move_grid = [&](const RigidTransform& t) {
    timed(result.grid_motion_seconds, [&] {
      solver.move_grid(t);
      Kokkos::fence();
    });
  };
  std::vector<double> first_residual;
  StoppingRule stopping(c);
  // time.divergence_growth_factor: the initial state's largest density and energy.
  const auto [initial_rho, initial_energy] = solver.largest_density_and_energy();
  int step = 0;
  double ser_reference = 0.0, ser_previous = 0.0;  // time.cfl_adapt: residuals r_ref, r_{n-1}
  double cfl_bound = 0.0;  // time.cfl_adapt with Newton-Krylov: from stagnated linear solves
  // time.cfl_adapt with time.relaxation uniform: the CFL number the last update asks for.
  const bool continuation =
      c.time.cfl_adapt && c.time.relaxation == TimeSettings::Relaxation::Uniform && !unsteady;
  double cfl_next = 0.0;
  // time.cfl_adapt: the lowest CFL number either adaptive law uses (and starts from).
  const double cfl_low =
      c.time.cfl_start > 0.0 ? std::min(c.time.cfl_start, c.time.cfl) : c.time.cfl;
  // Residual evaluations per step: three stages, or one for the implicit step.
  const int stages =
      !unsteady && c.time.steady_scheme == TimeSettings::SteadyScheme::Implicit ? 1 : 3;
  const auto stage_callback = [&](int s, double t, const kernels::Wrench& w) {
    if (observer.on_stage) {
      StageState st;
      st.step = step;
      st.stage = s;
      st.time = t;
      st.loads = w;
      st.body = body ? &*body : nullptr;
      observer.on_stage(st);
    }
  };
  try {
    while (step < c.time.max_steps) {
      ++step;
      const bool held = control.held();
      solver.use_second_order(step > c.numerics.first_order_steps);
      solver.freeze_limiter(!unsteady && c.numerics.freeze_limiter_after > 0 &&
                            step > c.numerics.freeze_limiter_after);
      double cfl = c.time.cfl;
      if (c.time.cfl_start > 0.0 && c.time.cfl_ramp_steps > 0 && step <= c.time.cfl_ramp_steps) {
        cfl = c.time.cfl_start + (c.time.cfl - c.time.cfl_start) * step / c.time.cfl_ramp_steps;
      }
      if (continuation) {
        cfl = cfl_next > 0.0 ? cfl_next : cfl_low;
      } else if (c.time.cfl_adapt && !unsteady) {
        // Switched evolution relaxation; the residual of the previous step sets this step's CFL.
        if (step == c.numerics.first_order_steps + 1 && step > 1) ser_reference = 0.0;
        cfl = ser_reference > 0.0 && ser_previous > 0.0
                  ? std::clamp(cfl_low * ser_reference / ser_previous, cfl_low, c.time.cfl)
                  : cfl_low;
        // Newton-Krylov: a linear solve that stagnated bounds the CFL (as SU2's CFL_ADAPT).
        if (cfl_bound > 0.0) cfl = std::max(cfl_low, std::min(cfl, cfl_bound));
      }
      const bool implicit = c.time.steady_scheme == TimeSettings::SteadyScheme::Implicit;
      StepReport report;
      int inner_count = 0;
      double inner_drop = 0.0;
      if (held) {
        // A ramp from hold_cfl / 25 over the first 100 held steps: the implicit step diverges
        // from an impulsive start at large CFL numbers.
        const double ramp = std::min(1.0, (result.held_steps + 1) / 100.0);
        cfl = c.motion.hold_cfl * (0.04 + 0.96 * ramp);
        timed(result.held_seconds, [&] { report = solver.step_implicit(cfl); });
        ++result.held_steps;
        result.residual_evaluations += 1;
      } else if (!unsteady) {
        report = implicit ? solver.step_implicit(cfl) : solver.step_local(cfl);
        result.residual_evaluations += stages;
      } else if (!dual) {
        StageHooks hooks;
        double dt_step = 0.0;
        const double t0 = solver.time();
        constexpr double stage_time[3] = {0.0, 1.0, 0.5};
        if (body) {
          hooks.before_stage = [&](int s) {
            move_grid(prescribed ? body->transform_at(t0 + stage_time[s] * dt_step)
                                 : body->transform());
          };
          hooks.begin_step = [&](double dt) {
            dt_step = dt;
            if (!prescribed) timed(result.coupling_seconds, [&] { body->begin_step(dt); });
          };
        }
        if ((body && !prescribed) || observer.on_stage) {
          hooks.stage_loads = [&](int s) {
            kernels::Wrench w;
            timed(result.coupling_seconds, [&] {
              w = solver.loads();
              if (body && !prescribed) body->stage(s, body_loads(solver, w));
            });
            stage_callback(s, t0 + stage_time[s] * dt_step, w);
          };
        }
        if (body) {
          hooks.end_step = [&] {
            move_grid(prescribed ? body->transform_at(t0 + dt_step) : body->transform());
          };
        }
        report = solver.step_time_accurate(cfl, c.time.end_time, c.time.time_step, hooks);
        result.residual_evaluations += 3;
      } else {
        // Dual time stepping: BDF2 physical step, inner pseudo-time iterations.
        double dt = c.time.time_step;
        dt = step_to_end_time(solver.time(), dt, c.time.end_time);
        const double t1 = solver.time() + dt;
        if (body && !prescribed) {
          if (!strong && !loose_started) {
            const kernels::Wrench w = solver.loads();
            timed(result.coupling_seconds, [&] { body->start(body_loads(solver, w)); });
            loose_started = true;
          }
          timed(result.coupling_seconds, [&] { body->begin_step(dt); });
        }
        if (body) move_grid(prescribed ? body->transform_at(t1) : body->transform());
        solver.begin_dual_step(dt);
        double first = 0.0;
        for (int k = 0; k < c.time.inner_iterations; ++k) {
          if (body && !prescribed && strong && k > 0) move_grid(body->transform());
          const InnerReport inner = solver.inner_iteration(c.time.inner_cfl);
          ++inner_count;
          if (k == 0) {
            first = inner.residual[0];
            report.residual = inner.residual;
          }
          report.relaxed_nodes += inner.relaxed_nodes;
          inner_drop =
              inner.residual[0] > 0.0 && first > 0.0 ? std::log10(first / inner.residual[0]) : 0.0;
          double update = 0.0;
          if (body && !prescribed && strong) {
            timed(result.coupling_seconds,
                  [&] { update = body->iterate(body_loads(solver, inner.loads)); });
          }
          stage_callback(k, t1, inner.loads);
          (void)update;
          if (k > 0 && inner_drop >= c.time.inner_tolerance) break;
        }
        // The residual drop of the last iterate is measured before its update; one more
        // evaluation would be needed to see the state that is accepted.
        if (body && !prescribed) {
          if (strong) {
            timed(result.coupling_seconds, [&] { body->end_step(); });
          } else {
            kernels::compute_primitives(solver.workspace(), zone.zone.node_count(), solver.gas());
            const kernels::Wrench w = solver.loads();
            timed(result.coupling_seconds, [&] { body->correct(body_loads(solver, w)); });
          }
          move_grid(body->transform());
        }
        solver.end_dual_step();
        report.dt = dt;
        report.loads = solver.loads();
        result.residual_evaluations += inner_count;
        result.total_inner_iterations += inner_count;
      }
      StepRecord record;
      record.step = step;
      record.time = solver.time();
      record.dt = report.dt;
      record.cfl = cfl;
      record.residual = report.residual.to_vector();
      if (!report.residual.empty()) {
        ser_previous = report.residual[0];
        if (!(ser_reference > 0.0)) ser_reference = ser_previous;
      }
      if (continuation) {
        // Pseudo-transient continuation with a physicality check (TimeSettings::cfl_adapt).
        const bool linear_stalled = report.linear_iterations > 0 && report.linear_drop > 0.5;
        double factor = 1.0;
        if (report.relaxation < 0.1) {
          factor = 0.1;
        } else if (linear_stalled) {
          factor = 0.5;
        } else if (report.relaxation >= 1.0) {
          factor = 1.5;
        }
        cfl_next = std::clamp(cfl * factor, cfl_low, c.time.cfl);
      } else if (c.time.cfl_adapt && c.time.krylov_iterations > 0 && report.linear_iterations > 0) {
        // Halved below this step's CFL when the linear residual fell by less than half, then
        // let grow by 10 % per step.
        if (report.linear_drop > 0.5) {
          cfl_bound = 0.5 * cfl;
        } else if (cfl_bound > 0.0) {
          cfl_bound = 1.1 * cfl_bound;
          if (cfl_bound >= c.time.cfl) cfl_bound = 0.0;
        }
      }
      record.first_order_edges = report.first_order_edges;
      record.relaxed_nodes = report.relaxed_nodes;
      record.fallback_nodes = report.fallback_nodes;
      record.newton_krylov = !unsteady && implicit && c.time.krylov_iterations > 0;
      record.linear_iterations = report.linear_iterations;
      record.linear_drop = report.linear_drop;
      record.relaxation = report.relaxation;
      record.dual_time = dual;
      record.inner_iterations = inner_count;
      record.inner_residual_drop = inner_drop;
      if (body) {
        record.held = held;
        record_body_state(record, *body, solver.time(), c.freestream.alpha_deg);
      }
      result.positivity_fallbacks += report.first_order_edges;
      result.a_posteriori_fallbacks += report.fallback_nodes;
      result.a_posteriori_vacuum_floors = solver.vacuum_floors();
      const double drop = relative_residuals(record, first_residual);
      if ((!unsteady || held) && residual_diverged(drop, c.time)) {
        throw DivergenceError(residual_growth_message(
            drop, c.time, solver.describe_node(solver.largest_density_residual().node)));
      }
      if (const kernels::NodeValue g = solver.largest_state_growth(initial_rho, initial_energy);
          g.value > c.time.divergence_growth_factor) {
        throw DivergenceError(state_growth_message(g.value, initial_rho, initial_energy, c.time,
                                                   solver.describe_node(g.node)));
      }
      record.coefficients = coefficients_of(report.loads, Dim, c, result.dynamic_pressure);
      result.coefficients = record.coefficients;
      result.iterations = step;
      result.time = solver.time();
      result.residual_drop_orders = std::max(result.residual_drop_orders, drop);
      // The history ends with the last step, whatever the interval (a run that stops off it).
      bool recorded = false;
      const auto record_step = [&] {
        if (observer.on_step && !recorded) observer.on_step(record);
        recorded = true;
      };
      if (step % std::max(1, c.output.history_interval) == 0 || step == 1 ||
          step == c.time.max_steps) {
        record_step();
      }
      if (observer.on_solution && c.output.solution_interval > 0 &&
          step % c.output.solution_interval == 0) {
        observer.on_solution(snapshot_of<Dim>(solver, step));
      }
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      if (observer.on_progress) {
        const double fraction = unsteady && c.time.end_time > 0.0
                                    ? solver.time() / c.time.end_time
                                    : static_cast<double>(step) / c.time.max_steps;
        std::string line = progress_head(record, drop);
        if (body) line += fmt::format("  alpha {:.4f}{}", record.alpha_deg, held ? " (held)" : "");
        if (dual) line += fmt::format("  inner {} ({:.2f})", inner_count, inner_drop);
        if (fraction > 0.0) line += "  ETA " + format_duration(elapsed * (1.0 / fraction - 1.0));
        observer.on_progress(line);
      }
      // User intervention: callbacks see the step and may change what comes next.
      if (!observer.on_control.empty()) {
        StepState state;
        state.step = step;
        state.time = solver.time();
        state.dt = report.dt;
        state.held = held;
        state.record = &record;
        state.loads = report.loads;
        state.moment_point = solver.moment_point();
        state.body = body ? &*body : nullptr;
        for (const StepCallback& callback : observer.on_control) callback(state, control);
        for (const auto& [patch, pressure] : control.take_boundary_pressures()) {
          solver.set_boundary_pressure(patch, pressure);
        }
        const auto laws = control.take_motion_laws();
        if (!laws.empty()) {
          if (!prescribed) {
            throw std::runtime_error(
                "run control: motion laws can be replaced only for fully prescribed motion");
          }
          BodySettings settings = body->settings();
          for (const auto& [dof, law] : laws) {
            settings.dofs.at(dof).mode = DofSettings::Mode::Prescribed;
            settings.dofs.at(dof).law = law;
          }
          body.emplace(settings);
        }
        if (held && !control.held()) {
          solver.set_time(0.0);
          first_residual.clear();
        }
        if (control.stop_requested()) {
          result.converged = true;
          result.stop_reason = *control.stop_requested();
          record_step();
          break;
        }
      }
      if (held) continue;
      if (stopping.stop_after(record, drop, result)) {
        record_step();
        break;
      }
    }
    if (result.stop_reason.empty()) result.stop_reason = "maximum number of steps reached";
  } catch (const DivergenceError& e) {
    result.error = fmt::format("step {}: {}", step, e.what());
    result.stop_reason = "diverged";
    solver.restore_last_good_state();
    --step;
  }
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.node_stage_updates_per_second =
      result.wall_seconds > 0.0
          ? static_cast<double>(result.nodes) * stages * std::max(step, 0) / result.wall_seconds
          : 0.0;
  if (observer.on_solution) observer.on_solution(snapshot_of<Dim>(solver, step));
  return result;
}

template <int Dim>
RunResult run_dimension(const FlowCase& c, const mesh::PreparedZone& zone,
                        const RunObserver& observer) {
  return with_case_flux(c,
                        [&](const auto& flux) { return run_with<Dim>(c, zone, observer, flux); });
}

}  // namespace

RunResult run_flow_case(const FlowCase& flow_case, const mesh::PreparedZone& zone,
                        const RunObserver& observer) {
  return zone.zone.dimension == 2 ? run_dimension<2>(flow_case, zone, observer)
                                  : run_dimension<3>(flow_case, zone, observer);
}

}  // namespace redyn::dynamics
