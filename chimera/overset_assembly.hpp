#pragma once
/// \file
/// \brief Classical overlapping Chimera of a pair of grids (Benek, Steger & Dougherty 1983,
///        "A flexible grid embedding technique with application to the Euler equations",
///        AIAA 83-1944, doi:10.2514/6.1983-1944): each grid's wall cuts holes in the other,
///        two fringe layers around the holes and the outer fringe receive, donors are searched
///        on the device, and the fringe values are linear interpolations of the donor element's
///        PRIMITIVE variables. Typical use: a background grid (grid 0, no wall, no outer fringe)
///        and a body grid (grid 1, wall patch "wall", outer patch "farfield").
///
/// Per step (after mesh motion): assemble_overset() (hole cut, fringes, donor search: all on the
/// device, a few counters to the host); per Runge-Kutta stage: interpolate_fringes() before the
/// residual.

#include "chimera/chimera_report.hpp"
#include "chimera/donor_search.hpp"
#include "chimera/fringe_layers.hpp"
#include "kernels/flow_workspace.hpp"
#include "kernels/gas.hpp"

#include <array>
#include <string>

namespace redyn::chimera {

template <int Dim, class ExecSpace>
struct OversetAssembly {
  OversetSettings settings;
  std::array<std::string, 2> names;
  std::array<OversetGrid<Dim, ExecSpace>, 2> grids;
  /// Whether grid g's status (holes, fringes, receiver list) is known and cannot change: the
  /// other grid has no wall faces, so nothing cuts g and its fringe is the outer fringe, a
  /// function of the topology only. assemble_overset() then skips the node sweeps.
  std::array<bool, 2> status_fixed{false, false};
  /// Status counts of the last sweep of each grid (reported again while status_fixed).
  std::array<std::array<Index, 4>, 2> status_counts{};
};

/// \brief Builds the pair from the zones the two DeviceMeshes were made from.
template <int Dim, class ExecSpace>
OversetAssembly<Dim, ExecSpace> build_overset_assembly(
    const mesh::Zone& zone0, const mesh::DeviceMesh<Dim, ExecSpace>& mesh0,
    const OversetGridSettings& grid0, const mesh::Zone& zone1,
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh1, const OversetGridSettings& grid1,
    const OversetSettings& settings = {}) {
  OversetAssembly<Dim, ExecSpace> a;
  a.settings = settings;
  a.names = {grid0.name, grid1.name};
  a.grids[0] = make_overset_grid(zone0, mesh0, grid0);
  a.grids[1] = make_overset_grid(zone1, mesh1, grid1);
  return a;
}

/// \brief Hole cut, fringe layers and donor search for the current coordinates of both grids
///        (mesh0, mesh1: the DeviceMeshes after the last motion). Donor searches start from
///        the previous step's donors. A grid that nothing cuts (the other grid has no wall)
///        keeps the status of its first assembly: only its donors are searched again. Returns
///        the per-grid report.
template <int Dim, class ExecSpace>
std::array<OversetGridReport, 2> assemble_overset(OversetAssembly<Dim, ExecSpace>& a,
                                                  const mesh::DeviceMesh<Dim, ExecSpace>& mesh0,
                                                  const mesh::DeviceMesh<Dim, ExecSpace>& mesh1) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::assemble_overset"));
  const mesh::DeviceMesh<Dim, ExecSpace>* meshes[2] = {&mesh0, &mesh1};
  std::array<OversetGridReport, 2> reports;
  for (int g = 0; g < 2; ++g) {
    if (a.status_fixed[g]) continue;
    mark_holes_and_fringes(a.grids[g], *meshes[g], a.grids[1 - g], meshes[1 - g]->coordinates,
                           a.settings);
  }
  for (int g = 0; g < 2; ++g) {
    OversetGrid<Dim, ExecSpace>& grid = a.grids[g];
    OversetGridReport& r = reports[g];
    r.name = a.names[g];
    const std::array<Index, 3> found = search_donors(grid, meshes[g]->coordinates, a.grids[1 - g],
                                                     meshes[1 - g]->coordinates, a.settings);
    r.walk_donors = found[0];
    r.bin_donors = found[1];
    r.orphans = found[2];
    r.receivers = grid.receiver_count;
    // Status counts (integer counters: order-independent), once while the status is fixed.
    std::array<Index, 4>& n = a.status_counts[g];
    if (!a.status_fixed[g]) {
      const auto status = grid.status;
      const auto counts = grid.counts;
      kernels::fill_view<ExecSpace>(REDYN_LABEL("chimera::status_counts_zero"), counts, Index(0));
      Kokkos::parallel_for(
          REDYN_LABEL("chimera::status_counts"), Kokkos::RangePolicy<ExecSpace>(0, grid.node_count),
          KOKKOS_LAMBDA(const Index i) { Kokkos::atomic_add(&counts(status(i)), Index(1)); });
      const auto h = grid.counts_host;
      Kokkos::deep_copy(h, counts);
      n = {h(hole_node), h(fringe_layer1), h(fringe_layer2), h(outer_layer1) + h(outer_layer2)};
      a.status_fixed[g] = a.grids[1 - g].wall_face_count == 0;
    }
    r.hole_nodes = n[0];
    r.fringe_layer1 = n[1];
    r.fringe_layer2 = n[2];
    r.outer_fringe = n[3];
    const Index reported = std::min(r.orphans, a.settings.max_reported_orphans);
    if (reported > 0) {
      const auto used = std::make_pair(Index(0), reported);
      Kokkos::deep_copy(Kokkos::subview(grid.orphans_host, used),
                        Kokkos::subview(grid.orphans, used));
      r.orphan_nodes.assign(grid.orphans_host.data(), grid.orphans_host.data() + reported);
    }
  }
  return reports;
}

namespace detail {
/// Donor values of a grid whose primitives are current: its primitive View.
template <int Dim, class PrimitiveView>
struct PrimitiveDonors {
  PrimitiveView prim;
  KOKKOS_INLINE_FUNCTION kernels::Primitive<Dim> operator()(const Index n) const {
    return kernels::load_primitive<Dim>(prim, n);
  }
};

/// Donor values of a grid after a stage update, whose primitives are stale: converted from its
/// conservative state where they are read (kernels::to_primitive, the expressions of the
/// residual's primitives pass, so the same bits as refreshing every node first). Once this
/// grid's own receivers are interpolated (`receivers_current`), they give their interpolated
/// primitives, as the refreshed View holds after its interpolation.
template <int Dim, class StateView, class StatusView>
struct ConservativeDonors {
  StateView u, prim;
  StatusView status;
  kernels::IdealGas gas;
  bool receivers_current = false;
  KOKKOS_INLINE_FUNCTION kernels::Primitive<Dim> operator()(const Index n) const {
    if (receivers_current && status(n) >= fringe_layer1) {
      return kernels::load_primitive<Dim>(prim, n);
    }
    return kernels::to_primitive(kernels::load_conservative<Dim>(u, n), gas);
  }
};

/// Receivers that take the interpolated primitives only (orphans keep their value).
template <int Dim, class PrimitiveView>
struct PrimitiveReceivers {
  PrimitiveView prim;
  KOKKOS_INLINE_FUNCTION void operator()(const Index n, const kernels::Primitive<Dim>& w) const {
    store(prim, n, w);
  }
  KOKKOS_INLINE_FUNCTION void orphan(const Index) const {}
};

/// Receivers of a flow grid: the interpolated primitives and the conservative state made from
/// them; an orphan keeps its state, through the same round trip (primitive of its state, then
/// the state of that primitive) as every other receiver.
template <int Dim, class StateView>
struct FlowReceivers {
  StateView u, prim;
  kernels::IdealGas gas;
  KOKKOS_INLINE_FUNCTION void operator()(const Index n, const kernels::Primitive<Dim>& w) const {
    store(prim, n, w);
    store(u, n, kernels::to_conservative(w, gas));
  }
  KOKKOS_INLINE_FUNCTION void orphan(const Index n) const {
    (*this)(n, kernels::to_primitive(kernels::load_conservative<Dim>(u, n), gas));
  }
};

/// The receivers of grid g: sum_k w_k donors(n_k) into receivers(node), in donor order.
template <int Dim, class ExecSpace, class Donors, class Receivers>
void interpolate_fringe(const OversetGrid<Dim, ExecSpace>& g, const Donors& donor_values,
                        const Receivers& receiver_values) {
  const auto receivers = compat::untracked_copy(g.receivers);
  const auto donor = compat::untracked_copy(g.donor_element);
  const auto nodes = compat::untracked_copy(g.donor_nodes);
  const auto weights = compat::untracked_copy(g.donor_weights);
  const auto donors = compat::untracked_copy(donor_values);
  const auto receive = compat::untracked_copy(receiver_values);
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::interpolate_fringe"), g.receiver_count, KOKKOS_LAMBDA(const Index t) {
        if (donor(t) < 0) {
          receive.orphan(receivers(t));
          return;
        }
        kernels::Primitive<Dim> q{};
        for (int k = 0; k < max_element_nodes && nodes(t, k) >= 0; ++k) {
          const kernels::Primitive<Dim> d = donors(nodes(t, k));
          const double w = weights(t, k);
          q.rho += w * d.rho;
          for (int c = 0; c < Dim; ++c) {
            q.u[c] += w * d.u[c];
          }
          q.p += w * d.p;
        }
        receive(receivers(t), q);
      });
}
}  // namespace detail

/// \brief Linear interpolation of the primitive variables into the fringe: grid 0's receivers
///        from grid 1's donor elements, then grid 1's from grid 0's (in that order; a donor
///        element may hold fringe nodes of its grid). prim0, prim1: Views (nodes, Dim+2) of
///        (rho, u.., p). Orphans keep their value.
template <int Dim, class ExecSpace, class PrimitiveView>
void interpolate_fringes(const OversetAssembly<Dim, ExecSpace>& a, const PrimitiveView& prim0,
                         const PrimitiveView& prim1) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::interpolate_fringes"));
  using Donors = detail::PrimitiveDonors<Dim, PrimitiveView>;
  using Receivers = detail::PrimitiveReceivers<Dim, PrimitiveView>;
  detail::interpolate_fringe(a.grids[0], Donors{prim1}, Receivers{prim0});
  detail::interpolate_fringe(a.grids[1], Donors{prim0}, Receivers{prim1});
}

/// \brief One grid's flow state for couple_overset(): conservative state, primitives (current
///        only where the coupling writes them) and the state at the step's start.
template <class StateView>
struct OversetFlowState {
  StateView conservative, primitive, stage_start;
};

/// \brief The overset coupling after a stage update of both grids: interpolate_fringes() of
///        the primitives of the updated states (converted at the donor nodes only, instead of
///        refreshing every node's primitives first: the same bits), the receivers' conservative
///        states from their interpolated primitives (orphans: the same round trip from their
///        own state), and every hole node back to its state at the step's start (holes are not
///        computed; an implicit correction may have touched them). Work over the receivers and
///        holes only; the other nodes' primitives are left stale (the next residual refreshes
///        them).
template <int Dim, class ExecSpace, class StateView>
void couple_overset(const OversetAssembly<Dim, ExecSpace>& a, const OversetFlowState<StateView>& s0,
                    const OversetFlowState<StateView>& s1, const kernels::IdealGas& gas) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::couple_overset"));
  using Status = decltype(a.grids[0].status);
  using Donors = detail::ConservativeDonors<Dim, StateView, Status>;
  using Receivers = detail::FlowReceivers<Dim, StateView>;
  detail::interpolate_fringe(a.grids[0],
                             Donors{s1.conservative, s1.primitive, a.grids[1].status, gas, false},
                             Receivers{s0.conservative, s0.primitive, gas});
  detail::interpolate_fringe(a.grids[1],
                             Donors{s0.conservative, s0.primitive, a.grids[0].status, gas, true},
                             Receivers{s1.conservative, s1.primitive, gas});
  for (int g = 0; g < 2; ++g) {
    const OversetFlowState<StateView>& s = g == 0 ? s0 : s1;
    if (a.grids[g].hole_count == 0) {
      continue;
    }
    const auto holes = compat::untracked_copy(a.grids[g].holes);
    const auto u = compat::untracked_copy(s.conservative);
    const auto u0 = compat::untracked_copy(s.stage_start);
    kernels::small_parallel_for<ExecSpace>(
        REDYN_LABEL("chimera::hole_states"), a.grids[g].hole_count, KOKKOS_LAMBDA(const Index t) {
          const Index n = holes(t);
          for (int v = 0; v < Dim + 2; ++v) {
            u(n, v) = u0(n, v);
          }
        });
  }
}

}  // namespace redyn::chimera
