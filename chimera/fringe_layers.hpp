#pragma once
/// \file
/// \brief Hole marking and fringe layers of one grid of an overlapping pair (Benek, Steger &
///        Dougherty 1983, AIAA 83-1944): hole nodes (inside the other grid's body, or within the
///        hole offset of it), two fringe layers around the holes (edge neighbours of hole
///        nodes, then their edge neighbours), and the outer fringe (the nodes of the grid's outer
///        patches and their edge neighbours). Each pass reads one status array and writes the
///        other, so the result does not depend on the order of the nodes.

#include "chimera/hole_cutting.hpp"
#include "chimera/overset_grid.hpp"
#include "chimera/overset_settings.hpp"

#include <string>

namespace redyn::chimera {

namespace detail {
/// One layer: nodes with status `from` == field next to a node with status `seed` get `mark`.
template <int Dim, class ExecSpace>
void mark_layer(const mesh::DeviceMesh<Dim, ExecSpace>& m,
                const Kokkos::View<int*, typename ExecSpace::memory_space>& in,
                const Kokkos::View<int*, typename ExecSpace::memory_space>& out, int seed,
                int mark) {
  const auto offsets = m.node_edge_offsets;
  const auto edges = m.node_edges;
  const auto edge_nodes = m.edge_nodes;
  Kokkos::parallel_for(
      REDYN_LABEL("chimera::fringe_layer"), Kokkos::RangePolicy<ExecSpace>(0, m.node_count),
      KOKKOS_LAMBDA(const Index i) {
        int s = in(i);
        if (s == field_node) {
          for (Index k = offsets(i); k < offsets(i + 1); ++k) {
            const Index e = edges(k);
            const Index j = edge_nodes(e, 0) == i ? edge_nodes(e, 1) : edge_nodes(e, 0);
            if (in(j) == seed) {
              s = mark;
              break;
            }
          }
        }
        out(i) = s;
      });
}

/// Lists the nodes i in [0, n) with selected(i), ascending, into `list` and returns how many
/// (an exclusive scan; the count reaches the host through counts(0)).
template <class ExecSpace, class Selected>
Index list_nodes(const std::string& label, const Index n,
                 const Kokkos::View<Index*, typename ExecSpace::memory_space>& list,
                 const Kokkos::View<Index*, typename ExecSpace::memory_space>& counts,
                 const Selected& selected) {
  Kokkos::parallel_scan(
      label, Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const Index i, Index& slot, const bool final) {
        const bool chosen = selected(i);
        if (final && chosen) {
          list(slot) = i;
        }
        slot += chosen ? 1 : 0;
        if (final && i + 1 == n) {
          counts(0) = slot;
        }
      });
  Index total = 0;
  if (n > 0) {
    Kokkos::deep_copy(total, Kokkos::subview(counts, 0));
  }
  return total;
}
}  // namespace detail

/// \brief Sets g.status for grid g (mesh m) cut by the wall of `cutter` (coordinates y), then
///        lists the receivers (every fringe node, ascending) in g.receivers / g.receiver_count
///        and the hole nodes in g.holes / g.hole_count.
template <int Dim, class ExecSpace, class CoordinateView>
void mark_holes_and_fringes(OversetGrid<Dim, ExecSpace>& g,
                            const mesh::DeviceMesh<Dim, ExecSpace>& m,
                            const OversetGrid<Dim, ExecSpace>& cutter, const CoordinateView& y,
                            const OversetSettings& settings) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const auto faces = cutter.wall_faces;
  const auto sizes = cutter.wall_face_size;
  const Index nf = cutter.wall_face_count;
  const double offset = settings.hole_offset;
  // Bounding box of the cutting surface (min/max reductions: order-independent).
  double lo[Dim], hi[Dim];
  for (int k = 0; k < Dim; ++k) {
    lo[k] = 0.0;
    hi[k] = 0.0;
    if (nf == 0) {
      continue;
    }
    Kokkos::parallel_reduce(
        REDYN_LABEL("chimera::body_box_lower"), Policy(0, nf),
        KOKKOS_LAMBDA(const Index f, double& v) {
          for (int l = 0; l < sizes(f); ++l) {
            v = compat::fmin(v, y(faces(f, l), k));
          }
        },
        Kokkos::Min<double>(lo[k]));
    Kokkos::parallel_reduce(
        REDYN_LABEL("chimera::body_box_upper"), Policy(0, nf),
        KOKKOS_LAMBDA(const Index f, double& v) {
          for (int l = 0; l < sizes(f); ++l) {
            v = compat::fmax(v, y(faces(f, l), k));
          }
        },
        Kokkos::Max<double>(hi[k]));
  }
  Point<Dim> box_lo, box_hi;
  for (int k = 0; k < Dim; ++k) {
    box_lo[k] = lo[k] - offset;
    box_hi[k] = hi[k] + offset;
  }
  const auto x = m.coordinates;
  const auto a = g.status;
  const auto b = g.status_work;
  Kokkos::parallel_for(
      REDYN_LABEL("chimera::hole_cut"), Policy(0, m.node_count), KOKKOS_LAMBDA(const Index i) {
        int s = field_node;
        const Point<Dim> p = load_point<Dim>(x, i);
        bool in_box = nf > 0;
        for (int k = 0; k < Dim; ++k) {
          in_box = in_box && p[k] >= box_lo[k] && p[k] <= box_hi[k];
        }
        if (in_box) {
          double winding = 0.0, distance = 0.0;
          surface_winding_and_distance<Dim>(faces, sizes, nf, y, p, winding, distance);
          if (compat::abs(winding) > 0.5 || distance < offset) {
            s = hole_node;
          }
        }
        a(i) = s;
      });
  detail::mark_layer(m, a, b, hole_node, fringe_layer1);
  detail::mark_layer(m, b, a, fringe_layer1, fringe_layer2);
  const auto outer = g.outer_flag;
  Kokkos::parallel_for(
      REDYN_LABEL("chimera::outer_fringe"), Policy(0, m.node_count), KOKKOS_LAMBDA(const Index i) {
        b(i) = a(i) == field_node && outer(i) ? outer_layer1 : a(i);
      });
  detail::mark_layer(m, b, a, outer_layer1, outer_layer2);
  g.receiver_count = detail::list_nodes<ExecSpace>(
      REDYN_LABEL("chimera::list_receivers"), m.node_count, g.receivers, g.counts,
      KOKKOS_LAMBDA(const Index i) { return a(i) >= fringe_layer1; });
  g.hole_count = detail::list_nodes<ExecSpace>(
      REDYN_LABEL("chimera::list_holes"), m.node_count, g.holes, g.counts,
      KOKKOS_LAMBDA(const Index i) { return a(i) == hole_node; });
}

}  // namespace redyn::chimera
