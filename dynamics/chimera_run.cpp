/// \file
/// \brief The time loop of a Chimera case: every grid advances through the same stages, the
///        grids are coupled after every update (dynamics/chimera_flow.hpp), the grids that move
///        with the body follow it stage by stage, and the loads of the load-carrying grids are
///        summed. Schemes: steady multistage and implicit, unsteady SSP-RK3 and dual time
///        (strong coupling), as in the single-grid loop (dynamics/flow_run.cpp), and the held
///        start (body.release: steady implicit steps at the initial position until the residual
///        dropped, then the clock starts at 0); loose coupling and run-control callbacks are
///        single-grid only.

#include "dynamics/chimera_flow.hpp"
#include "dynamics/flow_coupling.hpp"
#include "dynamics/flow_run.hpp"
#include "dynamics/run_support.hpp"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>

namespace redyn::dynamics {
namespace {

using Clock = std::chrono::steady_clock;

void check_supported(const FlowCase& c, bool conservative) {
  const bool unsteady = c.time.mode == TimeSettings::Mode::Unsteady;
  const bool dual = unsteady && c.time.unsteady_scheme == TimeSettings::UnsteadyScheme::DualTime;
  const bool implicit = !unsteady && c.time.steady_scheme == TimeSettings::SteadyScheme::Implicit;
  if (c.motion.hold && conservative) {
    throw std::runtime_error(c.source +
                             ": body.release: the held start iterates implicitly, which the "
                             "conservative interface coupling does not support");
  }
  if (c.motion.enabled && c.motion.coupling == MovingBodySettings::Coupling::Loose) {
    throw std::runtime_error(c.source + ": body.coupling: loose coupling is single-grid only");
  }
  if (conservative && (dual || implicit)) {
    throw std::runtime_error(
        c.source +
        ": chimera.interfaces: conservative coupling needs an explicit scheme (time.scheme "
        "multistage or time.unsteady_scheme rk3): the implicit step has no interface Jacobian");
  }
  if (c.initial.kind == InitialSettings::Kind::Solution) {
    throw std::runtime_error(c.source + ": initial.type solution: not available for Chimera cases");
  }
}

template <int Dim, class Flux>
RunResult run_with(const FlowCase& c, const std::vector<mesh::PreparedZone>& zones,
                   const RunObserver& observer, const Flux& flux) {
  using Space = Kokkos::DefaultExecutionSpace;
  ChimeraFlow<Dim, Space, Flux> flow(c, zones, flux);
  check_supported(c, flow.has_conservative_interfaces());
  const std::size_t grids = flow.grid_count();
  const auto& inf = flow.grid(0).freestream();
  RunResult result;
  for (const auto& z : zones) result.nodes += z.zone.node_count();
  result.freestream_pressure = inf.p;
  result.dynamic_pressure = reference_dynamic_pressure(c, inf.rho, inf.p);
  const bool unsteady = c.time.mode == TimeSettings::Mode::Unsteady;
  const bool dual = unsteady && c.time.unsteady_scheme == TimeSettings::UnsteadyScheme::DualTime;
  const bool implicit = !unsteady && c.time.steady_scheme == TimeSettings::SteadyScheme::Implicit;
  double speed2 = 0.0;
  for (int k = 0; k < Dim; ++k) speed2 += inf.u[k] * inf.u[k];
  const double speed = std::sqrt(speed2);

  // Load-carrying grids must share their motion (their moments are about one point).
  std::vector<std::size_t> loaded;
  for (std::size_t g = 0; g < grids; ++g) {
    if (!flow.grid(g).load_ranges().empty()) loaded.push_back(g);
  }
  for (const std::size_t g : loaded) {
    if (c.grids[g].moves_with_body != c.grids[loaded.front()].moves_with_body) {
      throw std::runtime_error(
          fmt::format("{}: loads: grids '{}' and '{}' carry load patches but do not move together",
                      c.source, c.grids[g].name, c.grids[loaded.front()].name));
    }
  }
  std::optional<BodyMotion> body;
  bool any_moving = false;
  for (const GridSettings& g : c.grids) any_moving = any_moving || g.moves_with_body;
  if (any_moving && !c.motion.enabled) {
    throw std::runtime_error(c.source +
                             ": grids: a grid has 'motion: body' but the case has no body or "
                             "motion section");
  }
  if (c.motion.enabled && !any_moving) {
    throw std::runtime_error(c.source +
                             ": body/motion: no grid moves with the body (give one grid "
                             "'motion: body')");
  }
  if (c.motion.enabled) {
    const BodySettings settings = resolve_body_settings(c, speed, Dim);
    body.emplace(settings);
    for (std::size_t g = 0; g < grids; ++g) {
      if (c.grids[g].moves_with_body) flow.grid(g).enable_grid_motion();
    }
  }
  const bool prescribed = body && body->fully_prescribed();
  const auto start = Clock::now();
  using Seconds = std::chrono::duration<double>;
  const auto timed = [](double& total, const auto& work) {
    const auto t0 = Clock::now();
    work();
    total += Seconds(Clock::now() - t0).count();
  };
  double chimera_seconds = 0.0;
  // Moves the body's grids, then the Chimera geometry follows.
  const auto move_grids = [&](const RigidTransform& t) {
    timed(result.grid_motion_seconds, [&] {
      for (std::size_t g = 0; g < grids; ++g) {
        if (c.grids[g].moves_with_body) flow.grid(g).move_grid(t);
      }
      Kokkos::fence();
    });
    timed(chimera_seconds, [&] {
      const auto placement = grid_placement(t);
      flow.update_geometry(&placement);
      chimera::RigidFaceMotion m;
      for (int k = 0; k < 3; ++k) {
        m.velocity[k] = t.velocity[k];
        m.omega[k] = t.angular_velocity[k];
        m.centre[k] = t.translation[k];
      }
      for (std::size_t i = 0; i < flow.interface_count(); ++i) {
        if (c.grids[flow.interface_grid_a(i)].moves_with_body) flow.set_interface_motion(i, m);
        if (c.grids[flow.interface_grid_b(i)].moves_with_body) {
          flow.set_interface_side_b_motion(i, m);
        }
      }
      Kokkos::fence();
    });
  };
  if (body) move_grids(body->transform());
  const auto couple = [&] {
    timed(chimera_seconds, [&] {
      flow.couple();
      Kokkos::fence();
    });
  };
  const auto add_interface_fluxes = [&] {
    timed(chimera_seconds, [&] {
      flow.add_interface_fluxes();
      Kokkos::fence();
    });
  };
  // Implicit steps (steady, held start, dual-time inner iterations): interface nodes take their
  // merged control volume's residual, step and blocks (ChimeraFlow::merge_interface_*). The
  // explicit schemes couple the states only, as the paper does: with merging, the multistage
  // Mach 20 ramp diverged where its shock crosses a non-matching common line (step 1592).
  const auto merge_residuals = [&] {
    timed(chimera_seconds, [&] {
      flow.merge_interface_residuals();
      Kokkos::fence();
    });
  };
  // Implicit blocks of every grid, the interface nodes' merged (dual: formed at the first
  // inner iteration of a step, kept for the others).
  const auto implicit_blocks = [&](bool dual_step) {
    bool formed = false;
    for (std::size_t g = 0; g < grids; ++g) {
      formed = flow.grid(g).prepare_implicit_blocks(dual_step, false) || formed;
    }
    if (!formed) return;
    timed(chimera_seconds, [&] {
      flow.merge_interface_blocks();
      Kokkos::fence();
    });
    for (std::size_t g = 0; g < grids; ++g) flow.grid(g).invert_implicit_blocks();
  };
  // The grids' own residual evaluations, timed apart (fenced) so that summary.json can give
  // the Chimera work as a share of the residual time.
  const auto residual_timed = [&](const auto& work) {
    timed(result.residual_seconds, [&] {
      work();
      Kokkos::fence();
    });
  };
  const auto evaluate_all = [&](double cfl, bool update_time_step) {
    residual_timed([&] {
      for (std::size_t g = 0; g < grids; ++g) {
        flow.grid(g).evaluate_residual(cfl, update_time_step);
      }
    });
    add_interface_fluxes();
  };
  // L2 over the nodes of all grids.
  const auto residual_norms = [&] {
    EquationNorms total(Dim + 2);
    for (std::size_t g = 0; g < grids; ++g) {
      const EquationNorms r = flow.grid(g).residual_norms();
      const double n = static_cast<double>(flow.grid(g).node_count());
      for (int k = 0; k < Dim + 2; ++k) total[k] += n * r[k] * r[k];
    }
    for (double& x : total) x = std::sqrt(x / static_cast<double>(result.nodes));
    return total;
  };
  const auto sum_loads = [&] {
    kernels::Wrench w;
    for (const std::size_t g : loaded) {
      const kernels::Wrench wg = flow.grid(g).loads();
      for (int k = 0; k < 3; ++k) {
        w.force[k] += wg.force[k];
        w.moment[k] += wg.moment[k];
      }
    }
    return w;
  };
  const std::size_t moment_grid = loaded.empty() ? 0 : loaded.front();
  const auto loads_for_body = [&](const kernels::Wrench& w) {
    return body_loads(flow.grid(moment_grid), w);
  };
  const auto time_now = [&] { return flow.grid(0).time(); };

  std::vector<double> first_residual;
  StoppingRule stopping(c);
  // time.divergence_growth_factor: the initial state's largest density and energy over all
  // grids, and the grid and node where the state grew most against them.
  double initial_rho = 0.0, initial_energy = 0.0;
  for (std::size_t g = 0; g < grids; ++g) {
    const auto [rho, energy] = flow.grid(g).largest_density_and_energy();
    initial_rho = std::max(initial_rho, rho);
    initial_energy = std::max(initial_energy, energy);
  }
  const auto largest_growth = [&] {
    std::size_t grid = 0;
    kernels::NodeValue largest;
    for (std::size_t g = 0; g < grids; ++g) {
      const kernels::NodeValue n = flow.grid(g).largest_state_growth(initial_rho, initial_energy);
      if (g == 0 || n.value > largest.value) {
        grid = g;
        largest = n;
      }
    }
    return std::pair{grid, largest};
  };
  int step = 0;
  const int stages = implicit ? 1 : 3;
  bool held = c.motion.hold;
  // The grids' reports of one step, kept across steps (cleared, not reallocated).
  std::vector<StepReport> parts;
  std::vector<InnerReport> inner_parts;
  parts.reserve(grids);
  inner_parts.reserve(grids);
  try {
    while (step < c.time.max_steps) {
      ++step;
      flow.reset_defects();
      // Conservation defects only where history.csv records them (and the last planned step).
      flow.measure_conservation(step % std::max(1, c.output.history_interval) == 0 || step == 1 ||
                                step == c.time.max_steps);
      for (std::size_t g = 0; g < grids; ++g) {
        flow.grid(g).use_second_order(step > c.numerics.first_order_steps);
        flow.grid(g).freeze_limiter(!unsteady && c.numerics.freeze_limiter_after > 0 &&
                                    step > c.numerics.freeze_limiter_after);
      }
      double cfl = c.time.cfl;
      if (c.time.cfl_start > 0.0 && c.time.cfl_ramp_steps > 0 && step <= c.time.cfl_ramp_steps) {
        cfl = c.time.cfl_start + (c.time.cfl - c.time.cfl_start) * step / c.time.cfl_ramp_steps;
      }
      StepReport report;
      int inner_count = 0;
      double inner_drop = 0.0;
      if (held) {
        // The single-grid hold's ramp: from hold_cfl / 25 over the first 100 held steps.
        const double ramp = std::min(1.0, (result.held_steps + 1) / 100.0);
        cfl = c.motion.hold_cfl * (0.04 + 0.96 * ramp);
      }
      if (held || (!unsteady && implicit)) {
        const auto t0 = Clock::now();
        parts.clear();
        residual_timed([&] {
          for (std::size_t g = 0; g < grids; ++g)
            parts.push_back(flow.grid(g).implicit_residual(cfl));
        });
        merge_residuals();
        implicit_blocks(false);
        for (std::size_t g = 0; g < grids; ++g) {
          parts[g].relaxed_nodes = flow.grid(g).solve_implicit().relaxed_nodes;
          report.relaxed_nodes += parts[g].relaxed_nodes;
          report.first_order_edges += parts[g].first_order_edges;
        }
        couple();
        for (std::size_t g = 0; g < grids; ++g) flow.grid(g).refresh_primitives();
        // The residual of the step's start state, over all grids.
        report.residual = residual_norms();
        report.dt = 0.0;
        report.loads = sum_loads();
        if (held) {
          ++result.held_steps;
          result.held_seconds += Seconds(Clock::now() - t0).count();
        }
      } else if (!unsteady) {
        // Multistage with local steps (Blazek 2015, table 6.1), coupled after every stage.
        constexpr double alpha[3] = {0.1481, 0.4, 1.0};
        for (std::size_t g = 0; g < grids; ++g) flow.grid(g).start_step();
        evaluate_all(cfl, true);
        report.residual = residual_norms();
        for (int s = 0; s < 3; ++s) {
          if (s > 0) evaluate_all(cfl, false);
          for (std::size_t g = 0; g < grids; ++g)
            report.fallback_nodes += flow.grid(g).update_stage(1.0, 0.0, alpha[s], 0.0);
          couple();
        }
        // Where the fallback acted, the last stage's residual, as FlowSolver::step_local reports
        // (the residual of U0 keeps a redone node's scheme residual for ever).
        if (report.fallback_nodes > 0) report.residual = residual_norms();
        for (std::size_t g = 0; g < grids; ++g)
          report.first_order_edges += flow.grid(g).end_step(0.0);
        report.loads = sum_loads();
      } else if (!dual) {
        // SSP-RK3 with one global step over all grids; the body in the same stages.
        constexpr double stage_time[3] = {0.0, 1.0, 0.5};
        constexpr double coefficients[3][3] = {
            {0.0, 1.0, 1.0}, {0.75, 0.25, 0.25}, {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}};
        const double t0 = time_now();
        for (std::size_t g = 0; g < grids; ++g) flow.grid(g).start_step();
        double dt = 0.0;
        for (int s = 0; s < 3; ++s) {
          if (s > 0 && body) {
            move_grids(prescribed ? body->transform_at(t0 + stage_time[s] * dt)
                                  : body->transform());
          }
          evaluate_all(cfl, s == 0);
          if (s == 0) {
            report.residual = residual_norms();
            dt = c.time.time_step;
            if (!(dt > 0.0)) {
              dt = std::numeric_limits<double>::infinity();
              for (std::size_t g = 0; g < grids; ++g) {
                dt = std::min(dt, flow.grid(g).smallest_time_step());
              }
            }
            dt = step_to_end_time(t0, dt, c.time.end_time);
            if (body && !prescribed) timed(result.coupling_seconds, [&] { body->begin_step(dt); });
          }
          if (body && !prescribed) {
            const kernels::Wrench w = sum_loads();
            timed(result.coupling_seconds, [&] { body->stage(s, loads_for_body(w)); });
          }
          for (std::size_t g = 0; g < grids; ++g) {
            report.fallback_nodes += flow.grid(g).update_stage(
                coefficients[s][0], coefficients[s][1], coefficients[s][2], dt);
          }
          couple();
        }
        if (body) move_grids(prescribed ? body->transform_at(t0 + dt) : body->transform());
        for (std::size_t g = 0; g < grids; ++g)
          report.first_order_edges += flow.grid(g).end_step(dt);
        report.dt = dt;
        report.loads = sum_loads();
      } else {
        // Dual time: BDF2 physical steps; every inner iteration of every grid, then coupling.
        double dt = c.time.time_step;
        dt = step_to_end_time(time_now(), dt, c.time.end_time);
        const double t1 = time_now() + dt;
        if (body && !prescribed) timed(result.coupling_seconds, [&] { body->begin_step(dt); });
        if (body) move_grids(prescribed ? body->transform_at(t1) : body->transform());
        for (std::size_t g = 0; g < grids; ++g) flow.grid(g).begin_dual_step(dt);
        double first = 0.0;
        for (int k = 0; k < c.time.inner_iterations; ++k) {
          if (body && !prescribed && k > 0) move_grids(body->transform());
          kernels::Wrench w;
          EquationNorms total(Dim + 2);
          double counted = 0.0;
          inner_parts.clear();
          residual_timed([&] {
            for (std::size_t g = 0; g < grids; ++g) {
              inner_parts.push_back(flow.grid(g).inner_residual(c.time.inner_cfl));
            }
          });
          merge_residuals();
          implicit_blocks(true);
          for (std::size_t g = 0; g < grids; ++g) {
            InnerReport& inner = inner_parts[g];
            inner.relaxed_nodes = flow.grid(g).solve_implicit().relaxed_nodes;
            report.relaxed_nodes += inner.relaxed_nodes;
            const double n = static_cast<double>(flow.grid(g).residual_norm_nodes(true));
            counted += n;
            for (int v = 0; v < Dim + 2; ++v) total[v] += n * inner.residual[v] * inner.residual[v];
            if (std::find(loaded.begin(), loaded.end(), g) != loaded.end()) {
              for (int v = 0; v < 3; ++v) {
                w.force[v] += inner.loads.force[v];
                w.moment[v] += inner.loads.moment[v];
              }
            }
          }
          couple();
          for (double& x : total) x = counted > 0.0 ? std::sqrt(x / counted) : 0.0;
          ++inner_count;
          if (k == 0) {
            first = total[0];
            report.residual = total;
          }
          inner_drop = total[0] > 0.0 && first > 0.0 ? std::log10(first / total[0]) : 0.0;
          if (body && !prescribed) {
            timed(result.coupling_seconds, [&] { body->iterate(loads_for_body(w)); });
          }
          if (k > 0 && inner_drop >= c.time.inner_tolerance) break;
        }
        if (body && !prescribed) {
          timed(result.coupling_seconds, [&] { body->end_step(); });
          move_grids(body->transform());
        }
        for (std::size_t g = 0; g < grids; ++g) {
          flow.grid(g).end_dual_step();
          flow.grid(g).refresh_primitives();
        }
        report.dt = dt;
        report.loads = sum_loads();
        result.total_inner_iterations += inner_count;
      }
      result.residual_evaluations += held ? 1 : dual ? inner_count : stages;

      StepRecord record;
      record.step = step;
      record.time = time_now();
      record.dt = report.dt;
      record.cfl = cfl;
      record.residual = report.residual.to_vector();
      record.first_order_edges = report.first_order_edges;
      record.relaxed_nodes = report.relaxed_nodes;
      record.fallback_nodes = report.fallback_nodes;
      record.dual_time = dual;
      record.inner_iterations = inner_count;
      record.inner_residual_drop = inner_drop;
      if (body) {
        record.held = held;
        record_body_state(record, *body, time_now(), c.freestream.alpha_deg);
      }
      record.chimera = true;
      const bool recorded =
          observer.on_step && (step % std::max(1, c.output.history_interval) == 0 || step == 1);
      // The interfaces' coverage (a reduction and a host copy each) only for the steps whose
      // record is passed on: nothing else reads it.
      if (recorded) {
        const chimera::ChimeraStepReport& chimera_report = flow.report();
        for (const auto& i : chimera_report.interfaces) {
          record.unpartnered += i.unpartnered_a + i.unpartnered_b;
          record.coverage_min = std::min({record.coverage_min, i.coverage_a, i.coverage_b});
        }
      }
      for (const auto& o : flow.overset_reports()) {
        record.hole_nodes += o.hole_nodes;
        record.receivers += o.receivers;
        record.orphans += o.orphans;
      }
      const auto& defect = flow.defect_sum();
      record.defect_mass = defect[0];
      for (int k = 0; k < Dim; ++k) record.defect_momentum += defect[1 + k];
      record.defect_energy = defect[Dim + 1];
      result.positivity_fallbacks += report.first_order_edges;
      result.a_posteriori_fallbacks += report.fallback_nodes;
      result.a_posteriori_vacuum_floors = 0;
      for (std::size_t g = 0; g < grids; ++g) {
        result.a_posteriori_vacuum_floors += flow.grid(g).vacuum_floors();
      }
      const double drop = relative_residuals(record, first_residual);
      if ((!unsteady || held) && residual_diverged(drop, c.time)) {
        // The grid and node with the largest density residual per unit volume.
        std::size_t worst = 0;
        kernels::NodeValue largest;
        for (std::size_t g = 0; g < grids; ++g) {
          const kernels::NodeValue r = flow.grid(g).largest_density_residual();
          if (g == 0 || r.value > largest.value) {
            worst = g;
            largest = r;
          }
        }
        throw DivergenceError(
            residual_growth_message(drop, c.time, flow.grid(worst).describe_node(largest.node)));
      }
      if (const auto [grid, g] = largest_growth(); g.value > c.time.divergence_growth_factor) {
        throw DivergenceError(state_growth_message(g.value, initial_rho, initial_energy, c.time,
                                                   flow.grid(grid).describe_node(g.node)));
      }
      record.coefficients = coefficients_of(report.loads, Dim, c, result.dynamic_pressure);
      result.coefficients = record.coefficients;
      result.iterations = step;
      result.time = time_now();
      result.residual_drop_orders = std::max(result.residual_drop_orders, drop);
      if (recorded) observer.on_step(record);
      if (observer.on_grid_solutions && c.output.solution_interval > 0 &&
          step % c.output.solution_interval == 0) {
        std::vector<SolutionSnapshot> snapshots;
        for (std::size_t g = 0; g < grids; ++g)
          snapshots.push_back(snapshot_of<Dim>(flow.grid(g), step));
        observer.on_grid_solutions(snapshots);
      }
      const double elapsed = Seconds(Clock::now() - start).count();
      if (observer.on_progress) {
        const double fraction = unsteady && c.time.end_time > 0.0
                                    ? time_now() / c.time.end_time
                                    : static_cast<double>(step) / c.time.max_steps;
        std::string line = progress_head(record, drop);
        if (body) line += fmt::format("  alpha {:.4f}", record.alpha_deg);
        if (dual) line += fmt::format("  inner {} ({:.2f})", inner_count, inner_drop);
        if (record.orphans > 0) line += fmt::format("  orphans {}", record.orphans);
        if (fraction > 0.0) line += "  ETA " + format_duration(elapsed * (1.0 / fraction - 1.0));
        observer.on_progress(line);
      }
      if (held) {
        if (drop >= c.motion.hold_residual_drop_orders ||
            result.held_steps >= c.motion.hold_max_steps) {
          held = false;
          for (std::size_t g = 0; g < grids; ++g) flow.grid(g).set_time(0.0);
          first_residual.clear();
        }
        continue;
      }
      if (stopping.stop_after(record, drop, result)) break;
    }
    if (result.stop_reason.empty()) result.stop_reason = "maximum number of steps reached";
  } catch (const DivergenceError& e) {
    // Each solver's message names its grid, node and coordinates (FlowSolver::describe_node).
    result.error = fmt::format("step {}: {}", step, e.what());
    result.stop_reason = "diverged";
    for (std::size_t g = 0; g < grids; ++g) flow.grid(g).restore_last_good_state();
    --step;
  }
  result.wall_seconds = Seconds(Clock::now() - start).count();
  result.chimera_seconds = chimera_seconds;
  result.node_stage_updates_per_second =
      result.wall_seconds > 0.0
          ? static_cast<double>(result.nodes) *
                static_cast<double>(dual ? std::max<long long>(result.residual_evaluations, 0)
                                         : static_cast<long long>(stages) * std::max(step, 0)) /
                result.wall_seconds
          : 0.0;
  result.chimera_report = flow.report();
  if (observer.on_grid_solutions) {
    std::vector<SolutionSnapshot> snapshots;
    for (std::size_t g = 0; g < grids; ++g)
      snapshots.push_back(snapshot_of<Dim>(flow.grid(g), step));
    observer.on_grid_solutions(snapshots);
  }
  return result;
}

template <int Dim>
RunResult run_dimension(const FlowCase& c, const std::vector<mesh::PreparedZone>& zones,
                        const RunObserver& observer) {
  return with_case_flux(c,
                        [&](const auto& flux) { return run_with<Dim>(c, zones, observer, flux); });
}

}  // namespace

RunResult run_chimera_case(const FlowCase& flow_case, const std::vector<mesh::PreparedZone>& zones,
                           const RunObserver& observer) {
  if (zones.empty() || zones.size() != flow_case.grids.size()) {
    throw std::logic_error("run_chimera_case: one prepared zone per grid is required");
  }
  const int dimension = zones.front().zone.dimension;
  for (std::size_t g = 0; g < zones.size(); ++g) {
    if (zones[g].zone.dimension != dimension) {
      throw std::runtime_error(fmt::format("{}: grids.{}: a {}-D mesh among {}-D grids",
                                           flow_case.source, flow_case.grids[g].name,
                                           zones[g].zone.dimension, dimension));
    }
  }
  return dimension == 2 ? run_dimension<2>(flow_case, zones, observer)
                        : run_dimension<3>(flow_case, zones, observer);
}

}  // namespace redyn::dynamics
