#pragma once
/// \file
/// \brief One side of a common surface on the device: boundary entries, the pieces of their
///        median-dual boundary faces (see interface_topology.hpp) and the pieces' current
///        geometry, recomputed from the grid's coordinates after every motion.

#include "chimera/interface_topology.hpp"
#include "chimera/item_extents.hpp"
#include "chimera/small_vector.hpp"
#include "kernels/small_kernels.hpp"

#include <Kokkos_Core.hpp>

#include <string>

namespace redyn::chimera {

/// \brief Device data of one interface side. Piece polygons have 2 vertices (a segment) in
///        2-D and 4 in 3-D; every geometric View is overwritten by
///        update_interface_side_geometry().
template <int Dim, class ExecSpace>
struct InterfaceSide {
  using memory_space = typename ExecSpace::memory_space;
  template <class T>
  using View = Kokkos::View<T, memory_space>;
  static constexpr int piece_vertices = Dim == 2 ? 2 : 4;

  Index entry_count = 0;
  Index piece_count = 0;
  Index patch_index = -1;
  View<Index*> entry_nodes;
  View<Index*> entry_piece_offsets;
  View<Index*> piece_entry;
  View<Index*> piece_face;
  View<int*> piece_corner;
  View<Index* [4]> face_nodes;
  View<int*> face_size;

  View<double* [piece_vertices][Dim]> piece_polygon;
  /// Outward (out of this side's grid) area vector, its length, centroid, half extent.
  View<double* [Dim]> piece_area_vector;
  View<double*> piece_area;
  /// piece_area_vector / piece_area (read by every overlap test, so divided once per motion).
  View<double* [Dim]> piece_unit_normal;
  View<double* [Dim]> piece_centroid;
  View<double* [Dim]> piece_half_extent;
  /// l_i: sum of the entry's piece areas (length in 2-D, area in 3-D).
  View<double*> entry_measure;
};

/// \brief Copies a topology to the device (geometry Views allocated, not yet filled).
template <int Dim, class ExecSpace>
InterfaceSide<Dim, ExecSpace> make_interface_side(const InterfaceTopology& t,
                                                  const std::string& label) {
  using Side = InterfaceSide<Dim, ExecSpace>;
  Side s;
  s.entry_count = t.entry_count();
  s.piece_count = t.piece_count();
  s.patch_index = t.patch_index;
  const auto copy = [&](auto& view, const std::string& name, std::size_t n, auto fill) {
    view = std::decay_t<decltype(view)>(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, label + "::" + name), n);
    auto h = Kokkos::create_mirror_view(view);
    fill(h);
    Kokkos::deep_copy(view, h);
  };
  copy(s.entry_nodes, "entry_nodes", t.entry_nodes.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.entry_nodes.size(); ++i) {
      h(i) = t.entry_nodes[i];
    }
  });
  copy(s.entry_piece_offsets, "entry_piece_offsets", t.entry_piece_offsets.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.entry_piece_offsets.size(); ++i) {
      h(i) = t.entry_piece_offsets[i];
    }
  });
  copy(s.piece_entry, "piece_entry", t.piece_face.size(), [&](auto& h) {
    for (Index e = 0; e < t.entry_count(); ++e) {
      for (Index p = t.entry_piece_offsets[e]; p < t.entry_piece_offsets[e + 1]; ++p) {
        h(p) = e;
      }
    }
  });
  copy(s.piece_face, "piece_face", t.piece_face.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.piece_face.size(); ++i) {
      h(i) = t.piece_face[i];
    }
  });
  copy(s.piece_corner, "piece_corner", t.piece_corner.size(), [&](auto& h) {
    for (std::size_t i = 0; i < t.piece_corner.size(); ++i) {
      h(i) = t.piece_corner[i];
    }
  });
  copy(s.face_nodes, "face_nodes", t.face_nodes.size(), [&](auto& h) {
    for (std::size_t f = 0; f < t.face_nodes.size(); ++f) {
      for (int k = 0; k < 4; ++k) {
        h(f, k) = t.face_nodes[f][k];
      }
    }
  });
  copy(s.face_size, "face_size", t.face_size.size(), [&](auto& h) {
    for (std::size_t f = 0; f < t.face_size.size(); ++f) {
      h(f) = t.face_size[f];
    }
  });
  const std::size_t np = t.piece_face.size();
  s.piece_polygon = decltype(s.piece_polygon)(label + "::piece_polygon", np);
  s.piece_area_vector = decltype(s.piece_area_vector)(label + "::piece_area_vector", np);
  s.piece_area = decltype(s.piece_area)(label + "::piece_area", np);
  s.piece_unit_normal = decltype(s.piece_unit_normal)(label + "::piece_unit_normal", np);
  s.piece_centroid = decltype(s.piece_centroid)(label + "::piece_centroid", np);
  s.piece_half_extent = decltype(s.piece_half_extent)(label + "::piece_half_extent", np);
  s.entry_measure = decltype(s.entry_measure)(label + "::entry_measure", t.entry_nodes.size());
  return s;
}

/// \brief Recomputes every piece polygon, area vector, centroid, extent and every entry measure
///        from the grid's current coordinates (View (nodes, Dim) in ExecSpace's memory), and
///        returns the extents of the piece centroids and half extents (what side B's bins are
///        laid out from). One kernel over the entries, each computing its own pieces (they are
///        contiguous) and then its measure from their areas in piece order: the same
///        expressions and sums as a kernel per piece and one per entry, one launch fewer, and
///        the extents reduced on the way instead of by a reduction of their own.
template <int Dim, class ExecSpace, class CoordinateView>
ItemExtents<Dim> update_interface_side_geometry(const InterfaceSide<Dim, ExecSpace>& side,
                                                const CoordinateView& x) {
  constexpr int nv = InterfaceSide<Dim, ExecSpace>::piece_vertices;
  const auto views = compat::untracked_copy(side);
  ItemExtents<Dim> extents;
  kernels::small_parallel_reduce<ExecSpace>(
      REDYN_LABEL("chimera::interface_side_geometry"), side.entry_count,
      KOKKOS_LAMBDA(const Index e, ItemExtents<Dim>& bounds) {
        double length = 0.0;
        for (Index p = views.entry_piece_offsets(e); p < views.entry_piece_offsets(e + 1); ++p) {
          const Index f = views.piece_face(p);
          const int k = views.piece_corner(p);
          Point<Dim> v[nv];
          double piece_area = 0.0;
          if constexpr (Dim == 2) {
            const Point<2> x0 = load_point<2>(x, views.face_nodes(f, 0));
            const Point<2> x1 = load_point<2>(x, views.face_nodes(f, 1));
            const Point<2> m = 0.5 * (x0 + x1);
            v[0] = k == 0 ? x0 : m;
            v[1] = k == 0 ? m : x1;
            const Point<2> d = v[1] - v[0];
            views.piece_area_vector(p, 0) = d[1];
            views.piece_area_vector(p, 1) = -d[0];
            piece_area = norm(d);
          } else {
            const int s = views.face_size(f);
            Point<3> c = zero_point<3>();
            for (int l = 0; l < s; ++l) {
              c = c + load_point<3>(x, views.face_nodes(f, l));
            }
            c = (1.0 / s) * c;
            const Point<3> xk = load_point<3>(x, views.face_nodes(f, k));
            const Point<3> xn = load_point<3>(x, views.face_nodes(f, (k + 1) % s));
            const Point<3> xp = load_point<3>(x, views.face_nodes(f, (k + s - 1) % s));
            v[0] = xk;
            v[1] = 0.5 * (xk + xn);
            v[2] = c;
            v[3] = 0.5 * (xp + xk);
            // Area vector of a quadrilateral: half the cross product of its diagonals.
            const Point<3> a = 0.5 * cross(v[2] - v[0], v[3] - v[1]);
            for (int d = 0; d < 3; ++d) {
              views.piece_area_vector(p, d) = a[d];
            }
            piece_area = norm(a);
          }
          views.piece_area(p) = piece_area;
          for (int d = 0; d < Dim; ++d) {
            views.piece_unit_normal(p, d) = views.piece_area_vector(p, d) / piece_area;
          }
          Point<Dim> c = zero_point<Dim>();
          for (int l = 0; l < nv; ++l) {
            c = c + v[l];
          }
          c = (1.0 / nv) * c;
          for (int d = 0; d < Dim; ++d) {
            double h = 0.0;
            for (int l = 0; l < nv; ++l) {
              views.piece_polygon(p, l, d) = v[l][d];
              const double dev = compat::abs(v[l][d] - c[d]);
              h = h > dev ? h : dev;
            }
            views.piece_centroid(p, d) = c[d];
            views.piece_half_extent(p, d) = h;
            bounds.add(d, c[d], h);
          }
          length += piece_area;
        }
        views.entry_measure(e) = length;
      },
      ItemExtentsReducer<Dim, Kokkos::HostSpace>(extents));
  return extents;
}

}  // namespace redyn::chimera
