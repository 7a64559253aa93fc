#pragma once
/// \file
/// \brief Wall loads of overlapping grids that both hold a piece of one wall (a ramp or a body
///        split between two grids whose overlap region touches the wall). Summing each grid's
///        wall integral counts the common piece twice. Here the two wall patches are overlapped
///        like a common surface (chimera/interface_overlap.hpp, with the normals alike instead
///        of opposed), and every wall boundary entry's share of the loads becomes
///
///     w_i = 1 - f_i / 2,   f_i = min(1, l'_i / l_i),
///
///        l_i its boundary dual face's measure and l'_i the part of it that the other grid's
///        wall covers: where both grids hold the wall each counts half (the loads are the mean
///        of the two grids' pressures there), elsewhere 1. On coincident walls the two shares
///        add up to 1 face by face; on non-matching ones to 1 up to the overlap's end faces.
///        The same idea as the surface weighting of overset force integration (Chan & Buning,
///        "Zipper grids for force and moment computation on overset grids", AIAA 95-1681,
///        doi:10.2514/6.1995-1681), without the zipper triangles: the dual faces are split by
///        the overlap's measure instead.

#include "chimera/common_surface_interface.hpp"
#include "mesh/device_mesh.hpp"
#include "mesh/prepared_zone.hpp"

#include <Kokkos_Core.hpp>

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace redyn::chimera {

/// \brief One pair of wall patches (grid A's, grid B's) that overlap, and each side entry's
///        boundary entry in its grid's mesh.
template <int Dim, class ExecSpace>
struct SharedWall {
  using memory_space = typename ExecSpace::memory_space;
  CommonSurfaceInterface<Dim, ExecSpace> overlap;
  Kokkos::View<Index*, memory_space> boundary_entry_a;  ///< side-A entry -> boundary entry
  Kokkos::View<Index*, memory_space> boundary_entry_b;
};

namespace detail {

/// Boundary entry of each topology entry node of `patch` (entries of one patch hold each node
/// once).
template <class ExecSpace, int Dim>
Kokkos::View<Index*, typename ExecSpace::memory_space> boundary_entries_of(
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh, const mesh::PreparedZone& zone,
    const std::string& patch, const std::vector<Index>& entry_nodes, const std::string& label) {
  const auto& patches = zone.metrics.patches;
  std::size_t p = 0;
  while (p < patches.size() && patches[p].name != patch) ++p;
  if (p == patches.size()) {
    throw std::invalid_argument(label + ": no patch '" + patch + "'");
  }
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.boundary_nodes);
  std::unordered_map<Index, Index> entry_of_node;
  for (Index b = mesh.boundary_patch_offsets(p); b < mesh.boundary_patch_offsets(p + 1); ++b) {
    entry_of_node.emplace(nodes(b), b);
  }
  Kokkos::View<Index*, typename ExecSpace::memory_space> out(label, entry_nodes.size());
  auto h = Kokkos::create_mirror_view(out);
  for (std::size_t e = 0; e < entry_nodes.size(); ++e) {
    const auto it = entry_of_node.find(entry_nodes[e]);
    if (it == entry_of_node.end()) {
      throw std::logic_error(label + ": node " + std::to_string(entry_nodes[e]) + " of patch '" +
                             patch + "' has no boundary entry");
    }
    h(e) = it->second;
  }
  Kokkos::deep_copy(out, h);
  return out;
}

}  // namespace detail

/// \brief The overlap of wall patch `patch_a` of grid A with `patch_b` of grid B (normals alike,
///        at most 60 degrees apart), with the default gap tolerance of interfaces.
template <int Dim, class ExecSpace>
SharedWall<Dim, ExecSpace> build_shared_wall(const std::string& name,
                                             const mesh::PreparedZone& zone_a,
                                             const mesh::DeviceMesh<Dim, ExecSpace>& mesh_a,
                                             const std::string& patch_a,
                                             const mesh::PreparedZone& zone_b,
                                             const mesh::DeviceMesh<Dim, ExecSpace>& mesh_b,
                                             const std::string& patch_b) {
  OverlapSettings settings;
  settings.normal_sign = 1.0;
  SharedWall<Dim, ExecSpace> w;
  w.overlap = build_common_surface_interface<Dim, ExecSpace>(
      name, zone_a.zone, mesh_a, patch_a, zone_b.zone, mesh_b, patch_b, settings);
  w.boundary_entry_a = detail::boundary_entries_of<ExecSpace>(
      mesh_a, zone_a, patch_a, build_interface_topology(zone_a.zone, patch_a).entry_nodes,
      "chimera::" + name + "::boundary_entry_a");
  w.boundary_entry_b = detail::boundary_entries_of<ExecSpace>(
      mesh_b, zone_b, patch_b, build_interface_topology(zone_b.zone, patch_b).entry_nodes,
      "chimera::" + name + "::boundary_entry_b");
  return w;
}

/// \brief Whether the two walls overlap at all (the coverage of the last overlap update).
template <int Dim, class ExecSpace>
bool walls_overlap(SharedWall<Dim, ExecSpace>& w) {
  const InterfaceReport r = interface_coverage(w.overlap);
  return r.coverage_a > 0.0 || r.coverage_b > 0.0;
}

namespace detail {

/// weight(entry(e)) -= min(1, covered(e) / measure(e)) / 2 over one side's entries.
template <class ExecSpace, class MeasureView, class CoveredView, class EntryView, class WeightView>
void subtract_side_shares(const char* label, const MeasureView& measure, const CoveredView& covered,
                          const EntryView& entry, const WeightView& weight) {
  Kokkos::parallel_for(
      label, Kokkos::RangePolicy<ExecSpace>(0, entry.extent(0)), KOKKOS_LAMBDA(const Index e) {
        const double l = measure(e);
        const double f = l > 0.0 ? compat::fmin(1.0, covered(e) / l) : 0.0;
        weight(entry(e)) -= 0.5 * f;
      });
}

}  // namespace detail

/// \brief weight_a(b) -= f_i / 2 on side A's entries, weight_b likewise (the weights start at
///        1; each boundary entry appears once per side, so no two updates of one kernel meet).
template <int Dim, class ExecSpace>
void subtract_shared_wall_shares(
    const SharedWall<Dim, ExecSpace>& w,
    const Kokkos::View<double*, typename ExecSpace::memory_space>& weight_a,
    const Kokkos::View<double*, typename ExecSpace::memory_space>& weight_b) {
  detail::subtract_side_shares<ExecSpace>(
      "chimera::shared_wall_share_a", w.overlap.side_a.entry_measure, w.overlap.overlap.covered_a,
      w.boundary_entry_a, weight_a);
  detail::subtract_side_shares<ExecSpace>(
      "chimera::shared_wall_share_b", w.overlap.side_b.entry_measure, w.overlap.overlap.covered_b,
      w.boundary_entry_b, weight_b);
}

}  // namespace redyn::chimera
