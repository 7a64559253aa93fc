#pragma once
/// \file
/// \brief The flow on several grids coupled by Chimera (docs/chimera.md): one FlowSolver per
///        grid, the common-surface interfaces (the seed paper's extrapolating eq. (1), or the
///        conservative sliding fluxes) and the classical overlapping pair. The drivers
///        (dynamics/chimera_run.cpp) call update_geometry() after the grids moved,
///        add_interface_fluxes() after every grid's residual and couple() after every update
///        (Runge-Kutta stage, implicit step or inner iteration), as the paper couples "after
///        every RK stage".

#include "chimera/chimera.hpp"
#include "dynamics/flow_solver.hpp"
#include "kernels/small_kernels.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace redyn::dynamics {

/// \brief The case of one grid: the Chimera case with that grid's mesh and conditions, its
///        coupled patches set to the interface conditions, and the load patches it holds.
FlowCase grid_case(const FlowCase& c, std::size_t grid);

/// \brief Index of the grid named `name`; throws naming the case file and `where` otherwise.
std::size_t grid_index(const FlowCase& c, const std::string& name, const std::string& where);

/// \brief Where the moving grids are: the rotation (row by row), translation and mesh reference
///        point of the rigid transform they all follow, which fix every coordinate.
using GridPlacement = std::array<double, 15>;

/// \brief The GridPlacement of the grids that follow rigid transform `t`.
inline GridPlacement grid_placement(const RigidTransform& t) {
  GridPlacement p{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p[3 * r + c] = t.rotation(r, c);
    p[9 + r] = t.translation[r];
    p[12 + r] = t.mesh_reference[r];
  }
  return p;
}

template <int Dim, class ExecSpace, class Flux>
class ChimeraFlow {
 public:
  using Solver = FlowSolver<Dim, ExecSpace, Flux>;
  static constexpr int nvar = Dim + 2;
  using Memory = typename ExecSpace::memory_space;

  /// \brief `zones[g]` is grid g of `c.grids`, prepared; it must outlive the object.
  ChimeraFlow(const FlowCase& c, const std::vector<mesh::PreparedZone>& zones, Flux flux)
      : m_flux(flux) {
    for (std::size_t g = 0; g < zones.size(); ++g) {
      m_solvers.push_back(std::make_unique<Solver>(grid_case(c, g), zones[g], flux));
      m_scratch.emplace_back("chimera::merge_scratch", zones[g].zone.node_count());
    }
    for (const InterfaceSettings& s : c.chimera.interfaces) {
      const std::size_t a = grid_index(c, s.grid_a, "chimera.interfaces." + s.name + ".a.grid");
      const std::size_t b = grid_index(c, s.grid_b, "chimera.interfaces." + s.name + ".b.grid");
      chimera::OverlapSettings o;
      o.gap_tolerance = s.gap_tolerance;
      o.min_normal_opposition = s.min_normal_opposition;
      for (auto* slots : {&m_interfaces, &m_spare_interfaces}) {
        slots->push_back(chimera::build_common_surface_interface<Dim, ExecSpace>(
            s.name, zones[a].zone, m_solvers[a]->device_mesh(), s.patch_a, zones[b].zone,
            m_solvers[b]->device_mesh(), s.patch_b, o));
      }
      m_sides.push_back({a, b});
      m_conservative.push_back(s.coupling == InterfaceSettings::Coupling::Conservative);
      m_partner_states.push_back(s.partner_states == InterfaceSettings::PartnerStates::Gradient
                                     ? chimera::PartnerStates::Gradient
                                 : s.partner_states ==
                                         InterfaceSettings::PartnerStates::MeanGradient
                                     ? chimera::PartnerStates::MeanGradient
                                     : chimera::PartnerStates::Nodal);
      m_face_speeds.emplace_back("chimera::" + s.name + "::face_speed", 0);
      m_side_motions.push_back({});
    }
    if (c.chimera.overset.enabled) {
      const OversetCaseSettings& o = c.chimera.overset;
      chimera::OversetSettings settings;
      settings.hole_offset = o.hole_offset;
      settings.allow_fringe_donors = o.fringe_donors;
      settings.max_walk_steps = o.max_walk_steps;
      std::array<chimera::OversetGridSettings, 2> grids;
      for (int k = 0; k < 2; ++k) {
        m_overset_grids[k] = grid_index(c, o.grids[k].grid, "chimera.overset.grids");
        grids[k] = {o.grids[k].grid, o.grids[k].wall, o.grids[k].outer};
      }
      const std::size_t g0 = m_overset_grids[0], g1 = m_overset_grids[1];
      for (auto* slot : {&m_overset, &m_spare_overset}) {
        *slot = std::make_unique<chimera::OversetAssembly<Dim, ExecSpace>>(
            chimera::build_overset_assembly(zones[g0].zone, m_solvers[g0]->device_mesh(), grids[0],
                                            zones[g1].zone, m_solvers[g1]->device_mesh(), grids[1],
                                            settings));
      }
      for (int k = 0; k < 2; ++k) {
        m_solvers[m_overset_grids[k]]->set_blanking(m_overset->grids[k].status);
      }
      build_shared_walls(zones);
    }
    mark_coupled_nodes();
    for (auto& s : m_solvers) s->start_step();
    m_interface_reports.resize(m_interfaces.size());
    m_coverage_current.assign(m_interfaces.size(), false);
    update_geometry();
    // The initial state is the same on both sides; the fringes take their donors' values at
    // once so that the first residual sees a consistent field.
    couple();
    reset_defects();
  }

  /// \brief The entries of the extrapolating interfaces, whose states eq. (1) sets, for each
  ///        grid's implicit sweeps (FlowSolver::set_coupled_nodes).
  void mark_coupled_nodes() {
    std::vector<std::vector<Index>> nodes(m_solvers.size());
    for (std::size_t i = 0; i < m_interfaces.size(); ++i) {
      if (m_conservative[i]) continue;
      const auto add = [&](const auto& side, std::size_t g) {
        const auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), side.entry_nodes);
        for (std::size_t q = 0; q < e.extent(0); ++q) nodes[g].push_back(e(q));
      };
      add(m_interfaces[i].side_a, m_sides[i][0]);
      add(m_interfaces[i].side_b, m_sides[i][1]);
    }
    for (std::size_t g = 0; g < m_solvers.size(); ++g) {
      if (!nodes[g].empty()) m_solvers[g]->set_coupled_nodes(nodes[g]);
    }
  }

  std::size_t grid_count() const { return m_solvers.size(); }
  Solver& grid(std::size_t g) { return *m_solvers[g]; }
  const Solver& grid(std::size_t g) const { return *m_solvers[g]; }
  bool has_conservative_interfaces() const {
    for (const bool c : m_conservative) {
      if (c) return true;
    }
    return false;
  }

  /// \brief Sets the normal speeds of the conservative interfaces' sub-faces from the rigid
  ///        motion of side A's grid (empty: side A is fixed; an extrapolating interface only
  ///        records the motion). Call after update_geometry().
  void set_interface_motion(std::size_t interface, const chimera::RigidFaceMotion& motion) {
    m_side_motions[interface][0] = {true, motion};
    // Only the conservative fluxes use the speeds: an extrapolating interface skips the kernel.
    if (!m_conservative[interface]) return;
    auto& speeds = m_face_speeds[interface];
    const Index n = m_interfaces[interface].overlap.sub_face_count;
    if (static_cast<Index>(speeds.extent(0)) < n) {
      speeds = Kokkos::View<double*, Memory>("chimera::face_speed", 2 * n);
    }
    chimera::compute_sub_face_speeds(m_interfaces[interface], motion, speeds);
  }
  /// \brief Rigid motion of side B's grid of a conservative interface (its swept boundary
  ///        faces enter the closure fluxes); not called: side B is fixed.
  void set_interface_side_b_motion(std::size_t interface, const chimera::RigidFaceMotion& motion) {
    m_side_motions[interface][1] = {true, motion};
  }
  std::size_t interface_grid_b(std::size_t i) const { return m_sides[i][1]; }
  std::size_t interface_count() const { return m_interfaces.size(); }
  std::size_t interface_grid_a(std::size_t i) const { return m_sides[i][0]; }

  /// \brief After the grids moved: interface overlaps and the overset assembly (hole cut,
  ///        fringes, donors) for the current coordinates. `placement`: where the moving grids
  ///        now are (grid_placement() of the body's transform, which they all follow; null:
  ///        unknown). Each interface keeps the overlap of the placement before as a spare, and
  ///        the overset pair its assembly: when the grids return to it, the two swap instead of
  ///        computing again. SSP-RK3 puts a prescribed motion's grids at t0 + dt twice a step
  ///        (its second stage and the step's end), so one overlap update in three is a swap.
  ///        The same coordinates give the same overlap, so the bits do not change.
  void update_geometry(const GridPlacement* placement = nullptr) {
    const bool returned =
        placement != nullptr && m_spare_placement &&
        std::memcmp(placement->data(), m_spare_placement->data(), sizeof(GridPlacement)) == 0;
    for (std::size_t i = 0; i < m_interfaces.size(); ++i) {
      const Solver& a = *m_solvers[m_sides[i][0]];
      const Solver& b = *m_solvers[m_sides[i][1]];
      // A grid without motion never changes its coordinates (only move_grid() does, and it
      // needs enable_grid_motion()), so its side keeps the geometry (and side B the bins) of
      // the build. The coverage is measured when a report is read (report()), not after every
      // stage's update.
      chimera::OverlapUpdate what;
      what.side_a_moved = a.grid_moving();
      what.side_b_moved = b.grid_moving();
      what.coverage = false;
      if (what.side_a_moved || what.side_b_moved) {
        std::swap(m_interfaces[i], m_spare_interfaces[i]);
      }
      if (returned && (what.side_a_moved || what.side_b_moved)) {
        m_interfaces[i].last.reallocated = false;
        m_interface_reports[i] = m_interfaces[i].last;
      } else {
        m_interface_reports[i] = chimera::update_interface_overlap(
            m_interfaces[i], a.device_mesh().coordinates, b.device_mesh().coordinates, what);
      }
      m_coverage_current[i] = false;
    }
    std::swap(m_placement, m_spare_placement);
    if (!returned) {
      m_placement = placement != nullptr ? std::optional<GridPlacement>(*placement) : std::nullopt;
    }
    if (m_overset) {
      const Solver& a = *m_solvers[m_overset_grids[0]];
      const Solver& b = *m_solvers[m_overset_grids[1]];
      // The assembly of the placement before is the spare, as for the interfaces. A shared
      // wall's overlap is not kept: with one, the assembly is computed every time.
      const bool moving = a.grid_moving() || b.grid_moving();
      const bool cached = moving && m_shared_walls.empty();
      if (cached) {
        std::swap(m_overset, m_spare_overset);
        std::swap(m_overset_reports, m_spare_overset_reports);
        for (int k = 0; k < 2; ++k) {
          m_solvers[m_overset_grids[k]]->set_blanking(m_overset->grids[k].status);
        }
      }
      if (!(cached && returned)) {
        if (cached) {
          // The donor walks start from the last search's donors, as without the spare.
          for (int k = 0; k < 2; ++k) {
            const auto from = m_spare_overset->grids[k].previous_donor;
            const auto to = m_overset->grids[k].previous_donor;
            kernels::small_parallel_for<ExecSpace>(
                REDYN_LABEL("chimera::previous_donors"), static_cast<Index>(to.extent(0)),
                KOKKOS_LAMBDA(const Index i) { to(i) = from(i); });
          }
        }
        const auto reports =
            chimera::assemble_overset(*m_overset, a.device_mesh(), b.device_mesh());
        m_overset_reports.assign(reports.begin(), reports.end());
      }
      if (!m_shared_walls.empty() && (a.grid_moving() || b.grid_moving())) {
        chimera::OverlapUpdate what;
        what.side_a_moved = a.grid_moving();
        what.side_b_moved = b.grid_moving();
        what.coverage = false;
        for (auto& w : m_shared_walls) {
          chimera::update_interface_overlap(w.overlap, a.device_mesh().coordinates,
                                            b.device_mesh().coordinates, what);
        }
        share_wall_loads();
      }
    }
  }

  /// \brief Overlapping grids whose load patches overlap each other (a wall split between
  ///        them): every such pair becomes a SharedWall, and both grids' wall loads are weighted
  ///        so that the common piece counts once (chimera/shared_wall_loads.hpp).
  void build_shared_walls(const std::vector<mesh::PreparedZone>& zones) {
    const std::size_t g0 = m_overset_grids[0], g1 = m_overset_grids[1];
    Solver& a = *m_solvers[g0];
    Solver& b = *m_solvers[g1];
    for (const std::string& pa : a.load_patches()) {
      for (const std::string& pb : b.load_patches()) {
        auto w = chimera::build_shared_wall<Dim, ExecSpace>("shared_wall::" + pa + "::" + pb,
                                                            zones[g0], a.device_mesh(), pa,
                                                            zones[g1], b.device_mesh(), pb);
        if (chimera::walls_overlap(w)) m_shared_walls.push_back(std::move(w));
      }
    }
    if (m_shared_walls.empty()) return;
    for (int k = 0; k < 2; ++k) {
      m_load_weights[k] = Kokkos::View<double*, Memory>(
          "chimera::load_weight",
          m_solvers[m_overset_grids[k]]->device_mesh().boundary_entry_count);
      m_solvers[m_overset_grids[k]]->set_load_weights(m_load_weights[k]);
    }
    share_wall_loads();
  }

  /// \brief Load weights from the current overlaps of the shared walls: 1, less half the
  ///        covered fraction of each wall entry.
  void share_wall_loads() {
    for (auto& weight : m_load_weights) {
      kernels::fill_view<ExecSpace>(REDYN_LABEL("chimera::load_weight_one"), weight, 1.0);
    }
    for (const auto& w : m_shared_walls) {
      chimera::subtract_shared_wall_shares(w, m_load_weights[0], m_load_weights[1]);
    }
  }
  /// \brief The wall patch pairs that overlap (empty unless an overset pair splits a wall).
  std::size_t shared_wall_count() const { return m_shared_walls.size(); }

  /// \brief Conservative interfaces: adds their fluxes to both grids' residuals (after every
  ///        grid's evaluate_residual of the stage, primitives current).
  void add_interface_fluxes() {
    for (std::size_t i = 0; i < m_interfaces.size(); ++i) {
      if (!m_conservative[i]) continue;
      Solver& a = *m_solvers[m_sides[i][0]];
      Solver& b = *m_solvers[m_sides[i][1]];
      const auto speeds = Kokkos::subview(
          m_face_speeds[i],
          std::make_pair(Index(0), std::min<Index>(m_face_speeds[i].extent(0),
                                                   m_interfaces[i].overlap.sub_face_count)));
      // The sub-face fluxes, and the closure for free-stream preservation where the sub-faces
      // do not close a node's control volume (curved non-matching or partly covered
      // interfaces); the closure's net flux is the defect.
      const auto closure = chimera::add_conservative_interface_fluxes(
          m_interfaces[i], a.workspace().primitive, b.workspace().primitive, m_flux, a.gas(),
          speeds, m_side_motions[i][0], m_side_motions[i][1], a.workspace().residual,
          b.workspace().residual, m_measure);
      for (int k = 0; k < nvar; ++k) {
        m_interface_reports[i].defect[k] = closure[k];
        m_defect_sum[k] += std::abs(closure[k]);
      }
    }
  }

  /// \brief Before an implicit update (steady implicit, held start, dual-time inner
  ///        iterations; the explicit schemes do not call it): for the extrapolating interfaces,
  ///        every interface node takes the residual and the time step of the control volume it
  ///        forms with its partners, R_i <- V_i (R_i + sum a_j R_j) / (V_i + sum a_j V_j), and
  ///        the same average of 1/dt (eq. (1) applied to R/V and to 1/dt). With one global
  ///        step (time-accurate SSP-RK3, the seed paper's setting) eq. (1) after the update is
  ///        the merged control volume's update already; with local steps, or an implicit
  ///        step whose correction is not dt R/V, it is not, and the converged state would
  ///        depend on the steps (the state average of eq. (1) makes only the updates
  ///        consistent). Merging first makes the fixed point the merged volumes' balance.
  ///        (Explicit multistage steps with it diverged on the Mach 20 ramp's non-matching line.)
  void merge_interface_residuals() {
    for (std::size_t i = 0; i < m_interfaces.size(); ++i) {
      if (m_conservative[i]) continue;
      Solver& a = *m_solvers[m_sides[i][0]];
      Solver& b = *m_solvers[m_sides[i][1]];
      for (const bool time_steps : {false, true}) {
        scatter_per_volume(m_interfaces[i].side_a, a, m_scratch[m_sides[i][0]], time_steps);
        scatter_per_volume(m_interfaces[i].side_b, b, m_scratch[m_sides[i][1]], time_steps);
        // No conserved totals: R/V, 1/dt and D/V are not conserved quantities.
        chimera::couple_interface(m_interfaces[i], a.device_mesh(), m_scratch[m_sides[i][0]],
                                  b.device_mesh(), m_scratch[m_sides[i][1]], false);
        gather_per_volume(m_interfaces[i].side_a, a, m_scratch[m_sides[i][0]], time_steps);
        gather_per_volume(m_interfaces[i].side_b, b, m_scratch[m_sides[i][1]], time_steps);
      }
    }
  }

  /// \brief Implicit steps: the interface nodes' diagonal blocks become their merged control
  ///        volume's, V_i (D_i + sum a_j D_j) / (V_i + sum a_j V_j) (eq. (1) on D/V, row by
  ///        row), matching the merged residual: the point-implicit correction is then that
  ///        of the merged volume, in which the extrapolated interface fluxes of the two sides
  ///        cancel (their Jacobians are A_n and A_-n = -A_n of the same state). Call after every
  ///        grid's prepare_implicit_blocks(..., invert = false), then invert.
  void merge_interface_blocks() {
    for (std::size_t i = 0; i < m_interfaces.size(); ++i) {
      if (m_conservative[i]) continue;
      Solver& a = *m_solvers[m_sides[i][0]];
      Solver& b = *m_solvers[m_sides[i][1]];
      for (int row = 0; row < nvar; ++row) {
        scatter_block_row(m_interfaces[i].side_a, a, m_scratch[m_sides[i][0]], row);
        scatter_block_row(m_interfaces[i].side_b, b, m_scratch[m_sides[i][1]], row);
        // No conserved totals: R/V, 1/dt and D/V are not conserved quantities.
        chimera::couple_interface(m_interfaces[i], a.device_mesh(), m_scratch[m_sides[i][0]],
                                  b.device_mesh(), m_scratch[m_sides[i][1]], false);
        gather_block_row(m_interfaces[i].side_a, a, m_scratch[m_sides[i][0]], row);
        gather_block_row(m_interfaces[i].side_b, b, m_scratch[m_sides[i][1]], row);
      }
    }
  }

  /// \brief After an update of every grid: eq. (1) across the extrapolating interfaces, then
  ///        the overset fringes from their donors and the holes back to the step's start.
  ///        Primitives are not refreshed (the next residual or end_step() does it).
  void couple() {
    for (std::size_t i = 0; i < m_interfaces.size(); ++i) {
      if (m_conservative[i]) continue;
      Solver& a = *m_solvers[m_sides[i][0]];
      Solver& b = *m_solvers[m_sides[i][1]];
      chimera::InterfaceReport r;
      if (m_partner_states[i] != chimera::PartnerStates::Nodal &&
          (a.gradients_current() || b.gradients_current())) {
        // partner_states: gradient or mean_gradient, with the limited primitive gradients of the
        // stage's residual evaluation; a grid without current gradients (first order, or before the
        // first residual) gives its nodal states.
        chimera::PartnerGradients<Dim, ExecSpace> g;
        if (a.gradients_current()) {
          g.gradient_a = a.workspace().gradients;
          g.limiter_a = a.workspace().limiter;
        }
        if (b.gradients_current()) {
          g.gradient_b = b.workspace().gradients;
          g.limiter_b = b.workspace().limiter;
        }
        g.gas = a.gas();
        g.mode = m_partner_states[i];
        r = chimera::couple_interface(m_interfaces[i], a.device_mesh(), a.workspace().conservative,
                                      b.device_mesh(), b.workspace().conservative, g, m_measure);
      } else {
        r = chimera::couple_interface(m_interfaces[i], a.device_mesh(), a.workspace().conservative,
                                      b.device_mesh(), b.workspace().conservative, m_measure);
      }
      m_interface_reports[i].conserved_before = r.conserved_before;
      m_interface_reports[i].conserved_after = r.conserved_after;
      for (int k = 0; k < 5; ++k) {
        m_interface_reports[i].defect[k] = r.defect[k];
        m_defect_sum[k] += std::abs(r.defect[k]);
      }
    }
    if (m_overset) {
      const auto state = [&](std::size_t g) {
        const auto& w = m_solvers[m_overset_grids[g]]->workspace();
        return chimera::OversetFlowState<
            typename kernels::FlowWorkspace<Dim, ExecSpace>::StateView>{w.conservative, w.primitive,
                                                                        w.stage_start};
      };
      chimera::couple_overset(*m_overset, state(0), state(1), m_solvers[m_overset_grids[0]]->gas());
    }
  }

  /// \brief What the Chimera layer did in the last step; `defect_sum` is the sum over the
  ///        couplings since reset_defects() of |defect| (mass, momentum..., energy).
  ///        The interfaces' coverage is measured here, once per overlap update that a report
  ///        reads (a reduction and a host copy each).
  ///        A reference to a member, rewritten in place by the next call: the time loop
  ///        reads it without a copy (no allocation after the first step).
  const chimera::ChimeraStepReport& report() {
    for (std::size_t i = 0; i < m_interfaces.size(); ++i) {
      if (m_coverage_current[i]) continue;
      const chimera::InterfaceReport c = chimera::interface_coverage(m_interfaces[i]);
      chimera::InterfaceReport& r = m_interface_reports[i];
      r.coverage_a = c.coverage_a;
      r.coverage_b = c.coverage_b;
      r.unpartnered_a = c.unpartnered_a;
      r.unpartnered_b = c.unpartnered_b;
      m_coverage_current[i] = true;
    }
    m_step_report.interfaces = m_interface_reports;
    m_step_report.overset_grids = m_overset_reports;
    return m_step_report;
  }
  /// \brief The overset grids' part of report() (no interface coverage measured).
  const std::vector<chimera::OversetGridReport>& overset_reports() const {
    return m_overset_reports;
  }
  const std::array<double, 5>& defect_sum() const { return m_defect_sum; }
  void reset_defects() { m_defect_sum = {}; }
  /// \brief Whether the next couplings measure their conservation defects (two reductions and
  ///        host copies per interface and update); the driver asks for it on the steps whose
  ///        history row is written, the only ones whose defects are reported.
  void measure_conservation(bool on) { m_measure = on; }

 private:
  using Scratch = Kokkos::View<double* [nvar], Memory>;

  /// Interface entries' R/V (or 1/dt in slot 0) into the node-indexed scratch.
  static void scatter_per_volume(const chimera::InterfaceSide<Dim, ExecSpace>& side,
                                 const Solver& s, const Scratch& scratch, bool time_steps) {
    const auto nodes = side.entry_nodes;
    const auto r = s.workspace().residual;
    const auto dt = s.workspace().time_step;
    const auto v = s.device_mesh().dual_volumes;
    Kokkos::parallel_for(
        REDYN_LABEL("chimera::scatter_per_volume"),
        Kokkos::RangePolicy<ExecSpace>(0, side.entry_count), KOKKOS_LAMBDA(const Index e) {
          const Index i = nodes(e);
          for (int k = 0; k < nvar; ++k) {
            scratch(i, k) = time_steps ? (k == 0 ? 1.0 / dt(i) : 0.0) : r(i, k) / v(i);
          }
        });
  }

  static void scatter_block_row(const chimera::InterfaceSide<Dim, ExecSpace>& side, const Solver& s,
                                const Scratch& scratch, int row) {
    const auto nodes = side.entry_nodes;
    const auto d = s.implicit_blocks();
    const auto v = s.device_mesh().dual_volumes;
    Kokkos::parallel_for(
        REDYN_LABEL("chimera::scatter_block_row"),
        Kokkos::RangePolicy<ExecSpace>(0, side.entry_count), KOKKOS_LAMBDA(const Index e) {
          const Index i = nodes(e);
          for (int k = 0; k < nvar; ++k) scratch(i, k) = d(i, row, k) / v(i);
        });
  }
  static void gather_block_row(const chimera::InterfaceSide<Dim, ExecSpace>& side, const Solver& s,
                               const Scratch& scratch, int row) {
    const auto nodes = side.entry_nodes;
    const auto d = s.implicit_blocks();
    const auto v = s.device_mesh().dual_volumes;
    Kokkos::parallel_for(
        REDYN_LABEL("chimera::gather_block_row"),
        Kokkos::RangePolicy<ExecSpace>(0, side.entry_count), KOKKOS_LAMBDA(const Index e) {
          const Index i = nodes(e);
          for (int k = 0; k < nvar; ++k) d(i, row, k) = v(i) * scratch(i, k);
        });
  }

  /// The merged values back: R = V (R/V)~, dt = 1 / (1/dt)~.
  static void gather_per_volume(const chimera::InterfaceSide<Dim, ExecSpace>& side, const Solver& s,
                                const Scratch& scratch, bool time_steps) {
    const auto nodes = side.entry_nodes;
    const auto r = s.workspace().residual;
    const auto dt = s.workspace().time_step;
    const auto v = s.device_mesh().dual_volumes;
    Kokkos::parallel_for(
        REDYN_LABEL("chimera::gather_per_volume"),
        Kokkos::RangePolicy<ExecSpace>(0, side.entry_count), KOKKOS_LAMBDA(const Index e) {
          const Index i = nodes(e);
          if (time_steps) {
            dt(i) = 1.0 / scratch(i, 0);
          } else {
            for (int k = 0; k < nvar; ++k) r(i, k) = v(i) * scratch(i, k);
          }
        });
  }

  Flux m_flux;
  std::vector<std::unique_ptr<Solver>> m_solvers;
  std::vector<Scratch> m_scratch;  ///< per grid, node-indexed (interface entries only used)
  std::vector<chimera::CommonSurfaceInterface<Dim, ExecSpace>> m_interfaces;
  /// The interfaces at the placement before (update_geometry()), and the two placements.
  std::vector<chimera::CommonSurfaceInterface<Dim, ExecSpace>> m_spare_interfaces;
  std::optional<GridPlacement> m_placement, m_spare_placement;
  std::vector<std::array<std::size_t, 2>> m_sides;
  std::vector<bool> m_conservative;
  std::vector<chimera::PartnerStates> m_partner_states;
  std::vector<Kokkos::View<double*, Memory>> m_face_speeds;
  std::vector<std::array<chimera::SideMotion, 2>> m_side_motions;
  std::unique_ptr<chimera::OversetAssembly<Dim, ExecSpace>> m_overset;
  /// The assembly (and its report) at the placement before (update_geometry()).
  std::unique_ptr<chimera::OversetAssembly<Dim, ExecSpace>> m_spare_overset;
  std::vector<chimera::OversetGridReport> m_spare_overset_reports;
  std::array<std::size_t, 2> m_overset_grids{};
  std::vector<chimera::SharedWall<Dim, ExecSpace>> m_shared_walls;
  std::array<Kokkos::View<double*, Memory>, 2> m_load_weights;
  std::vector<chimera::InterfaceReport> m_interface_reports;
  std::vector<bool> m_coverage_current;  ///< coverage of m_interface_reports[i] measured
  std::vector<chimera::OversetGridReport> m_overset_reports;
  chimera::ChimeraStepReport m_step_report;  ///< what report() returns
  std::array<double, 5> m_defect_sum{};
  bool m_measure = true;
};

}  // namespace redyn::dynamics
