#pragma once
/// \file
/// \brief Donor search on the device: for every receiver node of one grid, the element of the
///        other grid that contains it and the interpolation weights of its nodes.
///
/// Moving grids redo the search every assembly, starting from each node's previous donor: a
/// neighbour walk (step across the element face whose plane the point is furthest outside of,
/// without the Newton point-in-element test while it is clearly outside a plane; the nearest
/// face plane when the point is inside all planes of a curved element but outside it; at most
/// max_walk_steps elements; the "known vicinity" search of Löhner 1995, "Robust, vectorized
/// search algorithms for interpolation on unstructured grids", J. Comput. Phys. 118, 380-387)
/// finds the new donor in a few steps when the grids moved by
/// about a cell. When the walk leaves the grid, meets an element containing hole nodes, or has
/// no previous donor, the uniform bins over the donor elements' centroids (item_bins.hpp,
/// rebuilt from the current coordinates) are searched in a fixed order and the first valid
/// element containing the point is taken. A valid donor contains no hole node of the donor grid
/// (and, if allow_fringe_donors is off, no fringe node). Receivers without a valid donor are
/// orphans. Each receiver is searched by one thread, sequentially: the bits do not depend on the
/// backend.

#include "chimera/overset_grid.hpp"
#include "chimera/overset_settings.hpp"
#include "kernels/kokkos_compat.hpp"
#include "kernels/small_kernels.hpp"

namespace redyn::chimera {

namespace detail {
/// One pass of the donor search: the walk for every receiver (bins_pass false; failures are
/// marked pending) or the bin search for the pending ones.
template <int Dim, class ExecSpace, class CoordinateView>
void donor_search_pass(const OversetGrid<Dim, ExecSpace>& receiver, const CoordinateView& xr,
                       const OversetGrid<Dim, ExecSpace>& donor, const CoordinateView& xd,
                       const OversetSettings& settings, const bool bins_pass) {
  const auto r = compat::untracked_copy(receiver);
  const auto d = compat::untracked_copy(donor);
  const double tol = settings.inside_tolerance;
  const int max_steps = settings.max_walk_steps;
  const bool fringe_donors = settings.allow_fringe_donors;
  const auto counts = r.counts;
  kernels::small_parallel_for<ExecSpace>(
      bins_pass ? REDYN_LABEL("chimera::donor_bin_search") : REDYN_LABEL("chimera::donor_walk"),
      r.receiver_count, KOKKOS_LAMBDA(const Index t) {
        if (bins_pass && r.donor_kind(t) != pending_donor) {
          return;
        }
        const Index node = r.receivers(t);
        const Point<Dim> x = load_point<Dim>(xr, node);
        const auto valid = [&](const Index e) {
          for (Index k = d.element_offsets(e); k < d.element_offsets(e + 1); ++k) {
            const int s = d.status(d.element_nodes(k));
            if (s == hole_node || (!fringe_donors && s != field_node)) {
              return false;
            }
          }
          return true;
        };
        const auto locate = [&](const Index e) {
          Point<Dim> xe[max_element_nodes];
          const Index first = d.element_offsets(e);
          const int n = element_node_count(d.element_type(e));
          for (int k = 0; k < max_element_nodes; ++k) {
            xe[k] = k < n ? load_point<Dim>(xd, d.element_nodes(first + k)) : zero_point<Dim>();
          }
          return locate_in_element<Dim>(d.element_type(e), xe, x, tol);
        };
        Index found = -1;
        int kind = no_donor;
        ElementLocation where;
        if (!bins_pass) {
          Index e = r.previous_donor(node);
          for (int step = 0; e >= 0 && e < d.element_count && step < max_steps; ++step) {
            // The face whose plane the point is furthest outside of (the nearest plane when it is
            // inside all of them). Clearly outside a plane: step across without the
            // point-in-element test; otherwise test, and step across that face if outside.
            const int type = d.element_type(e);
            const Index first = d.element_offsets(e);
            int exit = -1;
            double furthest = -1e300, size = 0.0;
            for (int f = 0; f < element_face_count(type); ++f) {
              int local[4];
              const int count = element_face(type, f, local);
              Point<Dim> c = zero_point<Dim>(), normal = zero_point<Dim>();
              Point<Dim> v[4] = {};
              for (int k = 0; k < count; ++k) {
                v[k] = load_point<Dim>(xd, d.element_nodes(first + local[k]));
                c = c + v[k];
              }
              c = (1.0 / count) * c;
              if constexpr (Dim == 2) {
                normal[0] = v[1][1] - v[0][1];
                normal[1] = v[0][0] - v[1][0];
              } else {
                normal =
                    count == 3 ? cross(v[1] - v[0], v[2] - v[0]) : cross(v[2] - v[0], v[3] - v[1]);
              }
              const double ln = norm(normal);
              size = compat::fmax(size, Dim == 2 ? ln : compat::sqrt(ln));
              const double distance = ln > 0.0 ? dot(x - c, normal) / ln : 0.0;
              if (distance > furthest) {
                furthest = distance;
                exit = f;
              }
            }
            if (!(furthest > 1e-8 * size)) {
              where = locate(e);
              if (where.inside) {
                if (valid(e)) {
                  found = e;
                  kind = walk_donor;
                }
                break;
              }
            }
            e = exit >= 0 ? d.element_neighbours(e, exit) : -1;
          }
        } else {
          d.element_bins.for_each_candidate(x, x, [&](const Index c) {
            for (int k = 0; k < Dim; ++k) {
              const double h = d.element_half_extent(c, k);
              if (compat::abs(x[k] - d.element_centroid(c, k)) > h * (1.0 + 1e-9) + 1e-300) {
                return false;
              }
            }
            const ElementLocation l = locate(c);
            if (!l.inside || !valid(c)) {
              return false;
            }
            found = c;
            kind = bin_donor;
            where = l;
            return true;
          });
        }
        if (!bins_pass && found < 0) {
          r.donor_kind(t) = pending_donor;
          Kokkos::atomic_add(&counts(pending_donor), Index(1));
          return;
        }
        r.donor_element(t) = found;
        r.donor_kind(t) = kind;
        const Index first = found >= 0 ? d.element_offsets(found) : 0;
        const int n = found >= 0 ? element_node_count(d.element_type(found)) : 0;
        for (int k = 0; k < max_element_nodes; ++k) {
          r.donor_nodes(t, k) = k < n ? d.element_nodes(first + k) : -1;
          r.donor_weights(t, k) = k < n ? where.weights[k] : 0.0;
        }
        if (found >= 0) {
          r.previous_donor(node) = found;
        }
        Kokkos::atomic_add(&counts(kind), Index(1));
      });
}
}  // namespace detail

/// \brief Searches donors in `donor` (coordinates xd) for the receivers of `receiver`
///        (coordinates xr); fills donor_element/nodes/weights/kind, previous_donor and the orphan
///        list. Two passes: the walk for every receiver, then, only if some walk failed, the
///        donor's element boxes and bins are rebuilt and the bin search runs for those.
///        Returns {walk donors, bin donors, orphans}.
template <int Dim, class ExecSpace, class CoordinateView>
std::array<Index, 3> search_donors(OversetGrid<Dim, ExecSpace>& receiver, const CoordinateView& xr,
                                   OversetGrid<Dim, ExecSpace>& donor, const CoordinateView& xd,
                                   const OversetSettings& settings) {
  const auto r = compat::untracked_copy(receiver);
  const auto counts = r.counts;
  kernels::fill_view<ExecSpace>(REDYN_LABEL("chimera::donor_counts_zero"), counts, Index(0));
  if (r.receiver_count == 0) {
    receiver.orphan_count = 0;
    return {0, 0, 0};
  }
  // The donor's element geometry and bins are only needed when some walk fails.
  detail::donor_search_pass(r, xr, donor, xd, settings, false);
  Index pending = 0;
  Kokkos::deep_copy(pending, Kokkos::subview(counts, Index(pending_donor)));
  if (pending > 0) {
    update_element_geometry(donor, xd);
    rebuild_item_bins(donor.element_bins, donor.element_count, donor.element_centroid,
                      donor.element_half_extent);
    detail::donor_search_pass(r, xr, donor, xd, settings, true);
  }
  const auto orphans = r.orphans;
  const Index nr = r.receiver_count;
  kernels::small_parallel_scan<ExecSpace>(
      REDYN_LABEL("chimera::list_orphans"), nr,
      KOKKOS_LAMBDA(const Index t, Index& slot, const bool final) {
        const bool orphan = r.donor_element(t) < 0;
        if (final && orphan) {
          orphans(slot) = r.receivers(t);
        }
        slot += orphan ? 1 : 0;
      });
  const auto h = r.counts_host;
  Kokkos::deep_copy(h, counts);
  receiver.orphan_count = h(no_donor);
  return {h(walk_donor), h(bin_donor), h(no_donor)};
}

}  // namespace redyn::chimera
