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

/// \brief Linear interpolation of the primitive variables into the fringe: grid 0's receivers
///        from grid 1's donor elements, then grid 1's from grid 0's (in that order; a donor
///        element may hold fringe nodes of its grid). prim0, prim1: Views (nodes, Dim+2) of
///        (rho, u.., p). Orphans keep their value.
template <int Dim, class ExecSpace, class PrimitiveView>
void interpolate_fringes(const OversetAssembly<Dim, ExecSpace>& a, const PrimitiveView& prim0,
                         const PrimitiveView& prim1) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::interpolate_fringes"));
  constexpr int nvar = Dim + 2;
  for (int g = 0; g < 2; ++g) {
    const PrimitiveView target = g == 0 ? prim0 : prim1;
    const PrimitiveView source = g == 0 ? prim1 : prim0;
    const auto receivers = a.grids[g].receivers;
    const auto donor = a.grids[g].donor_element;
    const auto nodes = a.grids[g].donor_nodes;
    const auto weights = a.grids[g].donor_weights;
    Kokkos::parallel_for(
        REDYN_LABEL("chimera::interpolate_fringe"),
        Kokkos::RangePolicy<ExecSpace>(0, a.grids[g].receiver_count), KOKKOS_LAMBDA(const Index t) {
          if (donor(t) < 0) {
            return;
          }
          double q[nvar] = {};
          for (int k = 0; k < max_element_nodes && nodes(t, k) >= 0; ++k) {
            for (int v = 0; v < nvar; ++v) {
              q[v] += weights(t, k) * source(nodes(t, k), v);
            }
          }
          for (int v = 0; v < nvar; ++v) {
            target(receivers(t), v) = q[v];
          }
        });
  }
}

}  // namespace redyn::chimera
