#pragma once
/// \file
/// \brief The extents that uniform bins are laid out from (item_bins.hpp): the bounding box of
///        the items' centroids and the largest half extent of any item, per direction, as one
///        Kokkos reducer. All 3 * Dim numbers come out of one reduction (one launch, one result
///        copy) instead of one reduction per number; a kernel that computes the centroids can
///        reduce them on the way. Minimum and maximum are exact, so the result is the same bits
///        whatever the order or grouping of the partial results.

#include <Kokkos_Core.hpp>

namespace redyn::chimera {

/// \brief Per direction: smallest and largest centroid coordinate, largest half extent.
template <int Dim>
struct ItemExtents {
  double lower[Dim];
  double upper[Dim];
  double reach[Dim];

  /// Widens the extents by one item (centroid c, half extent h in direction k).
  KOKKOS_INLINE_FUNCTION void add(int k, double c, double h) {
    lower[k] = lower[k] < c ? lower[k] : c;
    upper[k] = upper[k] > c ? upper[k] : c;
    reach[k] = reach[k] > h ? reach[k] : h;
  }
};

/// \brief Kokkos reducer of ItemExtents (the interface of Kokkos' own MinMax reducer). The
///        identity is the one of Kokkos::Min / Kokkos::Max, so an empty range gives what
///        separate Min / Max reductions gave.
template <int Dim, class Space>
struct ItemExtentsReducer {
  using reducer = ItemExtentsReducer<Dim, Space>;
  using value_type = ItemExtents<Dim>;
  using result_view_type = Kokkos::View<value_type, Space, Kokkos::MemoryUnmanaged>;

  KOKKOS_INLINE_FUNCTION explicit ItemExtentsReducer(value_type& value) : m_value(&value) {}

  KOKKOS_INLINE_FUNCTION void join(value_type& dest, const value_type& src) const {
    widen(dest, src);
  }
  // Kokkos 3.4's backends join through volatile references as well.
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& dest,
                                   const volatile value_type& src) const {
    widen(dest, src);
  }
  KOKKOS_INLINE_FUNCTION void init(value_type& v) const {
    for (int k = 0; k < Dim; ++k) {
      v.lower[k] = Kokkos::reduction_identity<double>::min();
      v.upper[k] = Kokkos::reduction_identity<double>::max();
      v.reach[k] = Kokkos::reduction_identity<double>::max();
    }
  }
  KOKKOS_INLINE_FUNCTION value_type& reference() const { return *m_value.data(); }
  KOKKOS_INLINE_FUNCTION result_view_type view() const { return m_value; }
  KOKKOS_INLINE_FUNCTION bool references_scalar() const { return true; }

 private:
  /// dest = the extents of dest and src together (plain or volatile references).
  template <class Dest, class Source>
  KOKKOS_INLINE_FUNCTION static void widen(Dest& dest, const Source& src) {
    for (int k = 0; k < Dim; ++k) {
      dest.lower[k] = src.lower[k] < dest.lower[k] ? src.lower[k] : dest.lower[k];
      dest.upper[k] = src.upper[k] > dest.upper[k] ? src.upper[k] : dest.upper[k];
      dest.reach[k] = src.reach[k] > dest.reach[k] ? src.reach[k] : dest.reach[k];
    }
  }

  result_view_type m_value;
};

}  // namespace redyn::chimera
