#pragma once
/// \file
/// \brief The seed paper's extrapolating Chimera interface: two grids meeting on a common
///        surface (no overlap region), one patch of each. Bundles both sides, their overlap
///        (the common refinement of the boundary dual faces) and the work space of the
///        coupling, all allocated by the builder.

#include "chimera/chimera_report.hpp"
#include "chimera/interface_overlap.hpp"
#include "kernels/deterministic_sum.hpp"
#include "mesh/device_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace redyn::chimera {

/// \brief A common surface between patch `patch_a` of grid A and `patch_b` of grid B.
template <int Dim, class ExecSpace>
struct CommonSurfaceInterface {
  static constexpr int nvar = Dim + 2;
  std::string name;
  OverlapSettings settings;
  InterfaceSide<Dim, ExecSpace> side_a;
  InterfaceSide<Dim, ExecSpace> side_b;
  ItemBins<Dim, ExecSpace> bins_b;
  InterfaceOverlap<Dim, ExecSpace> overlap;
  /// Coupled states per entry (eq. (1) is evaluated into these, then written back).
  Kokkos::View<double* [nvar], typename ExecSpace::memory_space> state_a;
  Kokkos::View<double* [nvar], typename ExecSpace::memory_space> state_b;
  /// Sub-face fluxes of the conservative sliding-interface coupling (capacity of the overlap).
  Kokkos::View<double* [nvar], typename ExecSpace::memory_space> sub_flux;
  kernels::DeterministicSum<nvar, ExecSpace> totals;
  kernels::DeterministicSum<6, ExecSpace> coverage;
  /// Results of the last overlap update (coverage, counts), filled by update_interface_overlap.
  InterfaceReport last;
};

/// \brief What update_interface_overlap() must redo after a motion.
struct OverlapUpdate {
  /// Whether side A's (B's) grid may have moved since the last update. A side whose
  /// coordinates are unchanged keeps its piece geometry, and side B its bins (the same inputs
  /// give the same bits); with neither moved nothing is recomputed. Say false only when the
  /// coordinates are known to be unchanged (a fixed grid).
  bool side_a_moved = true;
  bool side_b_moved = true;
  /// Whether to measure the coverage now (a reduction and a host copy): the time loop asks
  /// for it only when a report is read (interface_coverage()), not after every stage's update.
  bool coverage = true;
};

template <int Dim, class ExecSpace, class CoordinateView>
InterfaceReport update_interface_overlap(CommonSurfaceInterface<Dim, ExecSpace>& c,
                                         const CoordinateView& x_a, const CoordinateView& x_b,
                                         const OverlapUpdate& what = {});

/// \brief Builds the interface between patch `patch_a` of (zone_a, mesh_a) and `patch_b` of
///        (zone_b, mesh_b): host topology, device sides, bins sized from the current geometry,
///        and a first overlap (so the capacity is known; its report is in `last`). The zones must
///        be the ones the DeviceMeshes were made from (same node numbering).
template <int Dim, class ExecSpace>
CommonSurfaceInterface<Dim, ExecSpace> build_common_surface_interface(
    const std::string& name, const mesh::Zone& zone_a,
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh_a, const std::string& patch_a,
    const mesh::Zone& zone_b, const mesh::DeviceMesh<Dim, ExecSpace>& mesh_b,
    const std::string& patch_b, const OverlapSettings& settings = {}) {
  CommonSurfaceInterface<Dim, ExecSpace> c;
  c.name = name;
  c.settings = settings;
  c.side_a = make_interface_side<Dim, ExecSpace>(build_interface_topology(zone_a, patch_a),
                                                 "chimera::" + name + "::side_a");
  c.side_b = make_interface_side<Dim, ExecSpace>(build_interface_topology(zone_b, patch_b),
                                                 "chimera::" + name + "::side_b");
  update_interface_side_geometry(c.side_a, mesh_a.coordinates);
  update_interface_side_geometry(c.side_b, mesh_b.coordinates);
  // Bin layout from side B's current extent and mean piece size.
  const auto centroid =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.side_b.piece_centroid);
  const auto extent =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.side_b.piece_half_extent);
  double lo[Dim], hi[Dim], box[Dim], size = 0.0;
  for (int k = 0; k < Dim; ++k) {
    lo[k] = HUGE_VAL;
    hi[k] = -HUGE_VAL;
  }
  for (Index p = 0; p < c.side_b.piece_count; ++p) {
    double e = 0.0;
    for (int k = 0; k < Dim; ++k) {
      lo[k] = std::min(lo[k], centroid(p, k));
      hi[k] = std::max(hi[k], centroid(p, k));
      e = std::max(e, 2.0 * extent(p, k));
    }
    size += e;
  }
  for (int k = 0; k < Dim; ++k) {
    box[k] = c.side_b.piece_count > 0 ? hi[k] - lo[k] : 0.0;
  }
  size = c.side_b.piece_count > 0 ? size / c.side_b.piece_count : 1.0;
  int dims[Dim];
  choose_bin_dims<Dim>(box, size, 4L * c.side_b.piece_count + 1, dims);
  c.bins_b =
      make_item_bins<Dim, ExecSpace>("chimera::" + name + "::bins_b", c.side_b.piece_count, dims);
  c.overlap = make_interface_overlap(c.side_a, c.side_b);
  c.state_a = decltype(c.state_a)("chimera::" + name + "::state_a", c.side_a.entry_count);
  c.state_b = decltype(c.state_b)("chimera::" + name + "::state_b", c.side_b.entry_count);
  c.totals = kernels::DeterministicSum<Dim + 2, ExecSpace>(
      "chimera::" + name + "::totals", c.side_a.entry_count + c.side_b.entry_count);
  c.coverage = kernels::DeterministicSum<6, ExecSpace>("chimera::" + name + "::coverage",
                                                       c.side_a.entry_count + c.side_b.entry_count);
  update_interface_overlap(c, mesh_a.coordinates, mesh_b.coordinates);
  return c;
}

/// \brief Coverage of the current overlap (sum l' / sum l per side, entries without partners)
///        into interface.last, which it returns: one deterministic reduction and a host copy.
template <int Dim, class ExecSpace>
InterfaceReport interface_coverage(CommonSurfaceInterface<Dim, ExecSpace>& c) {
  const auto a = compat::untracked_copy(c.side_a);
  const auto b = compat::untracked_copy(c.side_b);
  const auto o = compat::untracked_copy(c.overlap);
  const Index na = a.entry_count;
  const auto sums = c.coverage(
      "chimera::interface_coverage", 0, na + b.entry_count,
      KOKKOS_LAMBDA(const Index e, double(&out)[6]) {
        if (e < na) {
          out[0] += a.entry_measure(e);
          out[1] += o.covered_a(e);
          out[2] += o.entry_offsets_a(e + 1) == o.entry_offsets_a(e);
        } else {
          const Index j = e - na;
          out[3] += b.entry_measure(j);
          out[4] += o.covered_b(j);
          out[5] += o.entry_offsets_b(j + 1) == o.entry_offsets_b(j);
        }
      });
  InterfaceReport& r = c.last;
  r.coverage_a = sums[0] > 0.0 ? sums[1] / sums[0] : 0.0;
  r.unpartnered_a = static_cast<Index>(sums[2]);
  r.coverage_b = sums[3] > 0.0 ? sums[4] / sums[3] : 0.0;
  r.unpartnered_b = static_cast<Index>(sums[5]);
  return r;
}

/// \brief Per step, after the grids moved: recomputes the piece geometry of the sides that
///        moved from the current coordinates and the overlap (sub-faces, weights). Returns the
///        geometry part of the report (also kept in interface.last); its coverage is measured
///        only with `what.coverage` (else interface_coverage() does it when needed).
template <int Dim, class ExecSpace, class CoordinateView>
InterfaceReport update_interface_overlap(CommonSurfaceInterface<Dim, ExecSpace>& c,
                                         const CoordinateView& x_a, const CoordinateView& x_b,
                                         const OverlapUpdate& what) {
  if (!what.side_a_moved && !what.side_b_moved) {
    // Neither grid moved: the overlap of the last update is current.
    c.last.reallocated = false;
    return what.coverage ? interface_coverage(c) : c.last;
  }
  compat::ScopedRegion region(REDYN_LABEL("chimera::update_interface_overlap"));
  if (what.side_a_moved) {
    update_interface_side_geometry(c.side_a, x_a);
  }
  if (what.side_b_moved) {
    // Side B's bins follow its pieces, laid out from the extents its geometry kernel reduced.
    const ItemExtents<Dim> extents = update_interface_side_geometry(c.side_b, x_b);
    rebuild_item_bins(c.bins_b, c.side_b.piece_count, c.side_b.piece_centroid, extents);
  }
  InterfaceReport& r = c.last;
  if (r.name != c.name) {
    r.name = c.name;
  }
  r.reallocated = compute_interface_overlap(c.overlap, c.side_a, c.side_b, c.bins_b, c.settings);
  if (c.sub_flux.extent(0) < static_cast<std::size_t>(c.overlap.capacity)) {
    c.sub_flux = decltype(c.sub_flux)("chimera::" + c.name + "::sub_flux", c.overlap.capacity);
    r.reallocated = true;
  }
  r.entries_a = c.side_a.entry_count;
  r.entries_b = c.side_b.entry_count;
  r.sub_faces = c.overlap.sub_face_count;
  return what.coverage ? interface_coverage(c) : r;
}

}  // namespace redyn::chimera
