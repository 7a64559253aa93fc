#pragma once
/// \file
/// \brief One grid of a classical overlapping assembly on the device: elements and face
///        neighbours (donor walk), element bins (donor bin search), wall faces (hole cutter),
///        outer-patch flags, and the per-step results: node status, receivers, donors, orphans.
///        Everything is allocated by make_overset_grid(); the per-step kernels only overwrite.
///        A plain struct of Views and numbers (no strings): copied whole into device lambdas.

#include "chimera/element_interpolation.hpp"
#include "chimera/item_bins.hpp"
#include "chimera/overset_topology.hpp"
#include "mesh/device_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace redyn::chimera {

/// \brief Node status after hole cutting and fringe marking.
enum NodeStatus : int {
  field_node = 0,     ///< computed by the flow solver
  hole_node = 1,      ///< inside the other grid's body: not computed, never a donor
  fringe_layer1 = 2,  ///< edge neighbour of a hole node: receives
  fringe_layer2 = 3,  ///< edge neighbour of layer 1: receives
  outer_layer1 = 4,   ///< node of an outer patch: receives
  outer_layer2 = 5,   ///< edge neighbour of an outer-patch node: receives
};

/// \brief Where a receiver's donor came from.
enum DonorKind : int {
  no_donor = 0,       ///< orphan
  walk_donor = 1,     ///< found by the neighbour walk
  bin_donor = 2,      ///< found by the bin search
  pending_donor = 3,  ///< (inside the search: walk failed, bin search to do)
};

template <int Dim, class ExecSpace>
struct OversetGrid {
  using memory_space = typename ExecSpace::memory_space;
  template <class T>
  using View = Kokkos::View<T, memory_space>;

  Index node_count = 0;
  Index element_count = 0;
  Index wall_face_count = 0;
  View<int*> element_type;
  View<Index*> element_offsets;
  View<Index*> element_nodes;
  View<Index* [6]> element_neighbours;
  View<Index* [4]> wall_faces;
  View<int*> wall_face_size;
  View<int*> outer_flag;
  View<double* [Dim]> element_centroid;
  View<double* [Dim]> element_half_extent;
  ItemBins<Dim, ExecSpace> element_bins;

  View<int*> status;            ///< NodeStatus per node
  View<int*> status_work;       ///< double buffer of the fringe passes
  View<Index*> previous_donor;  ///< donor element of each node in the last search (-1: none)

  Index receiver_count = 0;
  Index orphan_count = 0;
  View<Index*> receivers;  ///< receiver nodes, ascending
  View<Index*> donor_element;
  View<Index* [max_element_nodes]> donor_nodes;
  View<double* [max_element_nodes]> donor_weights;
  View<int*> donor_kind;
  View<Index*> orphans;  ///< receiver nodes without donor, ascending
  Index hole_count = 0;
  View<Index*> holes;   ///< hole nodes, ascending (they keep the step's start state)
  View<Index*> counts;  ///< work: per-step counters
  /// Host copies for the reports (allocated once).
  typename View<Index*>::HostMirror counts_host;
  typename View<Index*>::HostMirror orphans_host;
};

/// \brief Recomputes element centroids and half extents from the current coordinates.
template <int Dim, class ExecSpace, class CoordinateView>
void update_element_geometry(const OversetGrid<Dim, ExecSpace>& g, const CoordinateView& x) {
  const auto type = g.element_type;
  const auto offsets = g.element_offsets;
  const auto nodes = g.element_nodes;
  const auto centroid = g.element_centroid;
  const auto extent = g.element_half_extent;
  Kokkos::parallel_for(
      REDYN_LABEL("chimera::element_geometry"), Kokkos::RangePolicy<ExecSpace>(0, g.element_count),
      KOKKOS_LAMBDA(const Index e) {
        const int n = element_node_count(type(e));
        Point<Dim> lo = load_point<Dim>(x, nodes(offsets(e))), hi = lo;
        for (int k = 1; k < n; ++k) {
          const Point<Dim> y = load_point<Dim>(x, nodes(offsets(e) + k));
          for (int d = 0; d < Dim; ++d) {
            lo[d] = compat::fmin(lo[d], y[d]);
            hi[d] = compat::fmax(hi[d], y[d]);
          }
        }
        for (int d = 0; d < Dim; ++d) {
          centroid(e, d) = 0.5 * (lo[d] + hi[d]);
          extent(e, d) = 0.5 * (hi[d] - lo[d]);
        }
      });
}

/// \brief Copies the overlapping-assembly topology of `zone` (the zone `mesh` was made from)
///        to the device and sizes every per-step array; bins are laid out from the current
///        element sizes.
template <int Dim, class ExecSpace>
OversetGrid<Dim, ExecSpace> make_overset_grid(const mesh::Zone& zone,
                                              const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                                              const OversetGridSettings& settings) {
  const OversetTopology t = build_overset_topology(zone, settings);
  using G = OversetGrid<Dim, ExecSpace>;
  G g;
  g.node_count = mesh.node_count;
  g.element_count = static_cast<Index>(t.element_type.size());
  g.wall_face_count = static_cast<Index>(t.wall_faces.size());
  const std::string l = "chimera::" + settings.name;
  const auto copy = [](auto& view, const std::string& label, std::size_t n, auto fill) {
    view = std::decay_t<decltype(view)>(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), n);
    auto h = Kokkos::create_mirror_view(view);
    fill(h);
    Kokkos::deep_copy(view, h);
  };
  copy(g.element_type, l + "::element_type", t.element_type.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.element_type.size(); ++i) {
      h(i) = t.element_type[i];
    }
  });
  copy(g.element_offsets, l + "::element_offsets", t.element_offsets.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.element_offsets.size(); ++i) {
      h(i) = t.element_offsets[i];
    }
  });
  copy(g.element_nodes, l + "::element_nodes", t.element_nodes.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.element_nodes.size(); ++i) {
      h(i) = t.element_nodes[i];
    }
  });
  copy(g.element_neighbours, l + "::element_neighbours", t.element_neighbours.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.element_neighbours.size(); ++i) {
      for (int f = 0; f < 6; ++f) {
        h(i, f) = t.element_neighbours[i][f];
      }
    }
  });
  copy(g.wall_faces, l + "::wall_faces", t.wall_faces.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.wall_faces.size(); ++i) {
      for (int k = 0; k < 4; ++k) {
        h(i, k) = t.wall_faces[i][k];
      }
    }
  });
  copy(g.wall_face_size, l + "::wall_face_size", t.wall_face_size.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.wall_face_size.size(); ++i) {
      h(i) = t.wall_face_size[i];
    }
  });
  copy(g.outer_flag, l + "::outer_flag", static_cast<std::size_t>(g.node_count), [&](auto& h) {
    for (Index i = 0; i < g.node_count; ++i) {
      h(i) = 0;
    }
    for (const Index n : t.outer_nodes) {
      h(n) = 1;
    }
  });
  const std::size_t ne = t.element_type.size(), nn = static_cast<std::size_t>(g.node_count);
  g.element_centroid = typename G::template View<double* [Dim]>(l + "::element_centroid", ne);
  g.element_half_extent = typename G::template View<double* [Dim]>(l + "::element_extent", ne);
  update_element_geometry(g, mesh.coordinates);
  {
    const auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.element_centroid);
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.element_half_extent);
    double lo[Dim], hi[Dim], box[Dim], size = 0.0;
    for (int k = 0; k < Dim; ++k) {
      lo[k] = HUGE_VAL;
      hi[k] = -HUGE_VAL;
    }
    for (std::size_t e = 0; e < ne; ++e) {
      double s = 0.0;
      for (int k = 0; k < Dim; ++k) {
        lo[k] = std::min(lo[k], c(e, k));
        hi[k] = std::max(hi[k], c(e, k));
        s = std::max(s, 2.0 * h(e, k));
      }
      size += s;
    }
    for (int k = 0; k < Dim; ++k) {
      box[k] = ne > 0 ? hi[k] - lo[k] : 0.0;
    }
    int dims[Dim];
    choose_bin_dims<Dim>(box, ne > 0 ? 2.0 * size / ne : 1.0, static_cast<long>(ne) + 1, dims);
    g.element_bins = make_item_bins<Dim, ExecSpace>(l + "::element_bins", g.element_count, dims);
  }
  g.status = typename G::template View<int*>(l + "::status", nn);
  g.status_work = typename G::template View<int*>(l + "::status_work", nn);
  g.previous_donor = typename G::template View<Index*>(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, l + "::previous_donor"), nn);
  Kokkos::deep_copy(g.previous_donor, Index(-1));
  g.receivers = typename G::template View<Index*>(l + "::receivers", nn);
  g.donor_element = typename G::template View<Index*>(l + "::donor_element", nn);
  g.donor_nodes = typename G::template View<Index* [max_element_nodes]>(l + "::donor_nodes", nn);
  g.donor_weights =
      typename G::template View<double* [max_element_nodes]>(l + "::donor_weights", nn);
  g.donor_kind = typename G::template View<int*>(l + "::donor_kind", nn);
  g.orphans = typename G::template View<Index*>(l + "::orphans", nn);
  g.holes = typename G::template View<Index*>(l + "::holes", nn);
  g.counts = typename G::template View<Index*>(l + "::counts", 8);
  g.counts_host = Kokkos::create_mirror(g.counts);
  g.orphans_host = Kokkos::create_mirror(g.orphans);
  return g;
}

}  // namespace redyn::chimera
