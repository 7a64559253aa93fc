#pragma once
/// \file
/// \brief Uniform bins over items with a centroid and a half extent (boundary dual-face pieces,
///        donor elements), rebuilt on the device whenever the items move.
///
/// Every item goes to the one bin that holds its centroid; a query box is widened by the
/// largest half extent of any item (`reach`), so every item whose bounding box meets the query
/// box is visited, each once. The bin layout (counts per direction) is fixed when the bins are
/// made; each rebuild takes the current bounding box of the centroids, so the bins stretch with
/// a rotating grid and nothing is allocated per step. Rebuild: the extents (one reduction, or
/// given by the kernel that computed the centroids), count per bin (atomic increments: the counts
/// do not depend on the order), exclusive scan, fill (atomic cursor), then each bin's items are
/// sorted by index, so the result is the same bits on every backend and thread count.

#include "chimera/item_extents.hpp"
#include "chimera/small_vector.hpp"
#include "kernels/small_kernels.hpp"
#include "mesh/element_type.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace redyn::chimera {

using mesh::Index;

/// \brief Device bins (see the file comment). Copy by value into device lambdas.
template <int Dim, class ExecSpace>
struct ItemBins {
  using memory_space = typename ExecSpace::memory_space;
  int dims[Dim] = {};
  Index bin_count = 0;
  Index item_count = 0;
  double lower[Dim] = {};
  double inverse_size[Dim] = {};
  double reach[Dim] = {};                       ///< largest item half extent per direction
  Kokkos::View<Index*, memory_space> offsets;   ///< bin_count + 1
  Kokkos::View<Index*, memory_space> items;     ///< item ids, bin after bin, ascending in a bin
  Kokkos::View<Index*, memory_space> item_bin;  ///< bin of each item
  Kokkos::View<Index*, memory_space> cursor;    ///< fill cursor per bin

  KOKKOS_INLINE_FUNCTION int cell(double x, int k) const {
    const double s = (x - lower[k]) * inverse_size[k];
    if (!(s > 0.0)) {
      return 0;
    }
    const int c = static_cast<int>(s);
    return c < dims[k] ? c : dims[k] - 1;
  }
  KOKKOS_INLINE_FUNCTION Index bin_of(const Point<Dim>& x) const {
    Index b = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      b = b * dims[k] + cell(x[k], k);
    }
    return b;
  }
  /// \brief Calls visit(item) for every item whose bounding box may meet [lo, hi], bin by bin,
  ///        in a fixed order; stops when visit returns true. Returns whether it stopped.
  template <class Visit>
  KOKKOS_INLINE_FUNCTION bool for_each_candidate(const Point<Dim>& lo, const Point<Dim>& hi,
                                                 Visit&& visit) const {
    int c0[Dim], c1[Dim], c[Dim];
    for (int k = 0; k < Dim; ++k) {
      c0[k] = cell(lo[k] - reach[k], k);
      c1[k] = cell(hi[k] + reach[k], k);
      c[k] = c0[k];
    }
    while (true) {
      Index b = 0;
      for (int k = Dim - 1; k >= 0; --k) {
        b = b * dims[k] + c[k];
      }
      for (Index s = offsets(b); s < offsets(b + 1); ++s) {
        if (visit(items(s))) {
          return true;
        }
      }
      int k = 0;
      while (k < Dim && ++c[k] > c1[k]) {
        c[k] = c0[k];
        ++k;
      }
      if (k == Dim) {
        return false;
      }
    }
  }
};

/// \brief Bins for up to `capacity` items, `dims` bins per direction (each at least 1).
template <int Dim, class ExecSpace>
ItemBins<Dim, ExecSpace> make_item_bins(const std::string& label, Index capacity,
                                        const int (&dims)[Dim]) {
  ItemBins<Dim, ExecSpace> b;
  b.bin_count = 1;
  for (int k = 0; k < Dim; ++k) {
    b.dims[k] = std::max(1, dims[k]);
    b.bin_count *= b.dims[k];
  }
  b.offsets = decltype(b.offsets)(label + "::offsets", b.bin_count + 1);
  b.items = decltype(b.items)(label + "::items", capacity);
  b.item_bin = decltype(b.item_bin)(label + "::item_bin", capacity);
  b.cursor = decltype(b.cursor)(label + "::cursor", b.bin_count);
  return b;
}

/// \brief Bin counts per direction for items spread over `extent` with typical size `size`:
///        about two bins per item size, at most `max_bins` in total.
template <int Dim>
void choose_bin_dims(const double (&extent)[Dim], double size, long max_bins, int (&dims)[Dim]) {
  double h = size > 0.0 ? 0.5 * size : 1.0;
  for (int pass = 0; pass < 64; ++pass) {
    long total = 1;
    for (int k = 0; k < Dim; ++k) {
      dims[k] = static_cast<int>(std::min(4096.0, std::max(1.0, std::ceil(extent[k] / h))));
      total *= dims[k];
    }
    if (total <= max_bins) {
      return;
    }
    h *= 1.25;
  }
}

/// \brief Extents of items 0..n-1 with centroids `centroid(i, :)` and half extents
///        `half_extent(i, :)`: one reduction for all 3 * Dim numbers.
template <int Dim, class ExecSpace, class VectorView>
ItemExtents<Dim> item_extents(Index n, const VectorView& centroid, const VectorView& half_extent) {
  ItemExtents<Dim> e;
  kernels::small_parallel_reduce<ExecSpace>(
      REDYN_LABEL("chimera::bins_extents"), n,
      KOKKOS_LAMBDA(const Index i, ItemExtents<Dim>& m) {
        for (int k = 0; k < Dim; ++k) {
          m.add(k, centroid(i, k), half_extent(i, k));
        }
      },
      ItemExtentsReducer<Dim, Kokkos::HostSpace>(e));
  return e;
}

/// \brief Rebuilds `bins` for items 0..n-1 with centroids `centroid(i, :)` whose extents
///        (item_extents() of these items) are `extents` (Views in ExecSpace's memory;
///        n <= capacity). The per-bin cursor is zero between rebuilds: the offsets scan clears
///        it after reading the counts and the sort after the fill, so no fill kernel runs.
template <int Dim, class ExecSpace, class VectorView>
void rebuild_item_bins(ItemBins<Dim, ExecSpace>& bins, Index n, const VectorView& centroid,
                       const ItemExtents<Dim>& extents) {
  bins.item_count = n;
  for (int k = 0; k < Dim; ++k) {
    const double lo = n == 0 ? 0.0 : extents.lower[k];
    const double hi = n == 0 ? 0.0 : extents.upper[k];
    const double width = hi - lo;
    bins.lower[k] = lo;
    bins.inverse_size[k] = width > 0.0 ? bins.dims[k] / width : 0.0;
    bins.reach[k] = n == 0 ? 0.0 : extents.reach[k];
  }
  const ItemBins<Dim, ExecSpace> b = bins;
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::bins_count"), n, KOKKOS_LAMBDA(const Index i) {
        const Index bin = b.bin_of(load_point<Dim>(centroid, i));
        b.item_bin(i) = bin;
        Kokkos::atomic_add(&b.cursor(bin), Index(1));
      });
  kernels::small_parallel_scan<ExecSpace>(
      REDYN_LABEL("chimera::bins_offsets"), b.bin_count,
      KOKKOS_LAMBDA(const Index bin, Index& sum, const bool final) {
        const Index count = b.cursor(bin);
        if (final) {
          b.offsets(bin) = sum;
          b.cursor(bin) = 0;  // the fill's cursor (each pass reads only its own bin)
        }
        sum += count;
        if (final && bin + 1 == b.bin_count) {
          b.offsets(b.bin_count) = sum;
        }
      });
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::bins_fill"), n, KOKKOS_LAMBDA(const Index i) {
        const Index bin = b.item_bin(i);
        const Index slot = Kokkos::atomic_fetch_add(&b.cursor(bin), Index(1));
        b.items(b.offsets(bin) + slot) = i;
      });
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::bins_sort"), b.bin_count, KOKKOS_LAMBDA(const Index bin) {
        for (Index s = b.offsets(bin) + 1; s < b.offsets(bin + 1); ++s) {
          const Index v = b.items(s);
          Index t = s;
          while (t > b.offsets(bin) && b.items(t - 1) > v) {
            b.items(t) = b.items(t - 1);
            --t;
          }
          b.items(t) = v;
        }
        b.cursor(bin) = 0;  // zero for the next rebuild's count
      });
}

/// \brief Rebuilds `bins` for items 0..n-1 with centroids `centroid(i, :)` and half extents
///        `half_extent(i, :)` (Views in ExecSpace's memory; n <= capacity).
template <int Dim, class ExecSpace, class VectorView>
void rebuild_item_bins(ItemBins<Dim, ExecSpace>& bins, Index n, const VectorView& centroid,
                       const VectorView& half_extent) {
  rebuild_item_bins(bins, n, centroid, item_extents<Dim, ExecSpace>(n, centroid, half_extent));
}

}  // namespace redyn::chimera
