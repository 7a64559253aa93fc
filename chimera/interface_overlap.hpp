#pragma once
/// \file
/// \brief The common refinement of two interface sides' boundary dual faces: for every piece p
///        of side A, the pieces q of side B it overlaps and the overlap's measure, area vector
///        and centroid (sub-faces). Computed on the device from the current coordinates, so a
///        sliding or rotating grid gets new overlaps every step without host work.
///
/// Overlap of two pieces, measured in the tangent plane (3-D) or on the tangent line (2-D) of
/// the side-A piece p, which makes the overlaps of a side-A piece add up to its measure exactly
/// (when side B covers it), on curved surfaces too:
///  - 2-D: q's end points are projected onto p's line; the overlap is the length of the common
///    part of the two parameter intervals;
///  - 3-D: both quadrilaterals are projected onto p's plane (orthonormal frame e1, e2, n_p) and
///    q is clipped by p with Sutherland-Hodgman (Sutherland & Hodgman 1974,
///    doi:10.1145/360767.360802; p is convex for convex faces).
/// A pair counts only when the outward normals oppose (-n_p . n_q >= min_normal_opposition) and
/// q's centroid lies within gap_tolerance x (piece size) of p's plane, which keeps pieces from
/// the far side of a thin or curved body out. The side-B measure of a sub-face is the same
/// number (a sub-face is one face of the common refinement), so on a curved surface with
/// non-matching discretisations side B's coverage is 1 up to the chord-height difference of
/// the two discretisations, O(h^2 / R).
///
/// Candidate search: uniform bins over side B's piece centroids (item_bins.hpp), rebuilt when
/// side B moved; each side-A piece visits the bins its bounding box (widened by the largest
/// side-B piece, and along its normal by the gap tolerance) meets. One pass evaluates every
/// candidate pair once and stages each piece's overlaps in fixed per-piece slots (sized from
/// the previous updates; an overflow falls back to a fill pass that evaluates them again), an
/// exclusive scan places them: the sub-faces are ordered by side-A piece, then bin, then side-B
/// piece, the same on every backend. Side B's per-entry list is a counting sort of the
/// sub-faces by side-B entry (counted in the overlap pass, placed by the same scan, filled
/// while side A places its sub-faces), sorted within each entry by sub-face index.

#include "chimera/interface_side.hpp"
#include "chimera/item_bins.hpp"
#include "chimera/polygon_clip.hpp"
#include "kernels/small_kernels.hpp"

#include <Kokkos_Core.hpp>

#include <string>

namespace redyn::chimera {

/// \brief Which piece pairs of two interface sides count as overlapping.
struct OverlapSettings {
  /// Largest distance of q's centroid from p's plane, relative to the larger piece size (length
  /// in 2-D, square root of the area in 3-D).
  double gap_tolerance = 0.5;
  /// Smallest -n_p . n_q of the unit outward normals (0.5: at most 60 degrees from opposite).
  double min_normal_opposition = 0.5;
  /// -1: an interface, where the two sides' outward normals oppose (the test above); +1: two
  /// discretisations of one surface seen from the same side (a wall that two overlapping grids
  /// both hold), where they agree: the test is then n_p . n_q >= min_normal_opposition.
  double normal_sign = -1.0;
  /// Overlaps below this fraction of p's measure are dropped (pieces that only touch).
  double min_relative_overlap = 1e-10;
  /// Sub-face capacity as a multiple of the largest count seen (reallocation only beyond it).
  double capacity_factor = 2.0;
};

namespace detail {
/// Side-A piece p's data that every candidate q of one query needs: computed once per query
/// instead of once per candidate (the same expressions, so the same bits). The measure is
/// taken along p's line (2-D: origin p0, unit tangent t) or in its plane (3-D: frame e1, e2
/// about its centroid, p's polygon there as the clipper; has_frame false for a degenerate
/// first side, which overlaps nothing).
template <int Dim>
struct PieceQuery {
  Index p = 0;
  double lp = 0.0;
  Point<Dim> np, cp;
  Point<Dim> origin, tangent;  ///< 2-D
  Point<Dim> e1, e2;           ///< 3-D
  Polygon clipper;             ///< 3-D
  bool has_frame = true;
};

template <int Dim, class SideA>
KOKKOS_INLINE_FUNCTION PieceQuery<Dim> piece_query(const SideA& a, Index p) {
  PieceQuery<Dim> pq;
  pq.p = p;
  pq.lp = a.piece_area(p);
  for (int k = 0; k < Dim; ++k) {
    pq.np[k] = a.piece_unit_normal(p, k);
    pq.cp[k] = a.piece_centroid(p, k);
  }
  if constexpr (Dim == 2) {
    Point<2> p1;
    for (int k = 0; k < 2; ++k) {
      pq.origin[k] = a.piece_polygon(p, 0, k);
      p1[k] = a.piece_polygon(p, 1, k);
    }
    pq.tangent = (1.0 / pq.lp) * (p1 - pq.origin);
  } else {
    Point<3> v[4];
    for (int l = 0; l < 4; ++l) {
      for (int k = 0; k < 3; ++k) {
        v[l][k] = a.piece_polygon(p, l, k);
      }
    }
    Point<3> d = v[1] - v[0];
    d = d - dot(d, pq.np) * pq.np;
    const double dl = norm(d);
    pq.has_frame = dl > 0.0;
    if (!pq.has_frame) {
      return pq;
    }
    pq.e1 = (1.0 / dl) * d;
    pq.e2 = cross(pq.np, pq.e1);
    pq.clipper.size = 4;
    for (int l = 0; l < 4; ++l) {
      pq.clipper.x[l][0] = dot(v[l] - pq.cp, pq.e1);
      pq.clipper.x[l][1] = dot(v[l] - pq.cp, pq.e2);
    }
    if (signed_area(pq.clipper) < 0.0) {
      reverse(pq.clipper);
    }
  }
  return pq;
}

/// Overlap of the queried side-A piece (lp > 0, checked by the caller) with side-B piece q.
/// The rejections are tried cheapest first (bounding boxes before q's normal); each is the
/// same test on the same values as before, so the order does not change which pairs count.
template <int Dim, class SideA, class SideB>
KOKKOS_FORCEINLINE_FUNCTION double piece_overlap_of(const PieceQuery<Dim>& pq, const SideA& a,
                                                    const SideB& b, Index q,
                                                    const OverlapSettings& s,
                                                    Point<Dim>& centroid) {
  const Index p = pq.p;
  const double lp = pq.lp;
  const double lq = b.piece_area(q);
  if (!(lq > 0.0)) {
    return 0.0;
  }
  const Point<Dim>& np = pq.np;
  const Point<Dim>& cp = pq.cp;
  Point<Dim> cq;
  for (int k = 0; k < Dim; ++k) {
    cq[k] = b.piece_centroid(q, k);
  }
  const double size = Dim == 2 ? compat::fmax(lp, lq) : compat::sqrt(compat::fmax(lp, lq));
  // Bounding boxes (widened along p's normal by the gap) must meet: a cheap rejection.
  for (int k = 0; k < Dim; ++k) {
    const double reach = a.piece_half_extent(p, k) + b.piece_half_extent(q, k) +
                         s.gap_tolerance * size * compat::abs(np[k]);
    if (compat::abs(cq[k] - cp[k]) > reach) {
      return 0.0;
    }
  }
  Point<Dim> nq;
  for (int k = 0; k < Dim; ++k) {
    nq[k] = b.piece_unit_normal(q, k);
  }
  if (s.normal_sign * dot(np, nq) < s.min_normal_opposition) {
    return 0.0;
  }
  if (compat::abs(dot(cq - cp, np)) > s.gap_tolerance * size) {
    return 0.0;
  }
  if constexpr (Dim == 2) {
    const Point<2>& p0 = pq.origin;
    const Point<2>& t = pq.tangent;
    Point<2> q0, q1;
    for (int k = 0; k < 2; ++k) {
      q0[k] = b.piece_polygon(q, 0, k);
      q1[k] = b.piece_polygon(q, 1, k);
    }
    double middle = 0.0;
    const double overlap = interval_overlap(0.0, lp, dot(q0 - p0, t), dot(q1 - p0, t), middle);
    if (!(overlap > s.min_relative_overlap * lp)) {
      return 0.0;
    }
    centroid = p0 + middle * t;
    return overlap;
  } else {
    if (!pq.has_frame) {
      return 0.0;
    }
    const Point<3>& e1 = pq.e1;
    const Point<3>& e2 = pq.e2;
    Polygon subject;
    subject.size = 4;
    for (int l = 0; l < 4; ++l) {
      Point<3> w;
      for (int k = 0; k < 3; ++k) {
        w[k] = b.piece_polygon(q, l, k);
      }
      subject.x[l][0] = dot(w - cp, e1);
      subject.x[l][1] = dot(w - cp, e2);
    }
    if (signed_area(subject) < 0.0) {
      reverse(subject);
    }
    const Polygon common = clip_polygon(subject, pq.clipper);
    const double overlap = signed_area(common);
    if (!(overlap > s.min_relative_overlap * lp)) {
      return 0.0;
    }
    double c2[2];
    polygon_centroid(common, overlap, c2);
    centroid = cp + c2[0] * e1 + c2[1] * e2;
    return overlap;
  }
}

/// Candidate box of side-A piece p: its bounding box widened along its normal by the gap.
template <int Dim, class SideA>
KOKKOS_INLINE_FUNCTION void piece_query_box(const SideA& a, Index p, const OverlapSettings& s,
                                            Point<Dim>& lo, Point<Dim>& hi) {
  const double size = Dim == 2 ? a.piece_area(p) : compat::sqrt(a.piece_area(p));
  for (int k = 0; k < Dim; ++k) {
    const double w =
        a.piece_half_extent(p, k) + s.gap_tolerance * size * compat::abs(a.piece_unit_normal(p, k));
    lo[k] = a.piece_centroid(p, k) - w;
    hi[k] = a.piece_centroid(p, k) + w;
  }
}
}  // namespace detail

/// \brief Overlap of piece p of side A with piece q of side B: returns the measure (0 when they
///        do not overlap) and sets `centroid`.
template <int Dim, class SideA, class SideB>
KOKKOS_INLINE_FUNCTION double piece_overlap(const SideA& a, Index p, const SideB& b, Index q,
                                            const OverlapSettings& s, Point<Dim>& centroid) {
  const detail::PieceQuery<Dim> pq = detail::piece_query<Dim>(a, p);
  if (!(pq.lp > 0.0)) {
    return 0.0;
  }
  return detail::piece_overlap_of<Dim>(pq, a, b, q, s, centroid);
}

/// \brief Sub-faces of the common refinement of sides A and B (see the file comment). Sub-face
///        s joins side-A entry sub_entry_a(s) and side-B entry sub_entry_b(s); its area vector
///        points out of grid A (into grid B).
template <int Dim, class ExecSpace>
struct InterfaceOverlap {
  using memory_space = typename ExecSpace::memory_space;
  template <class T>
  using View = Kokkos::View<T, memory_space>;

  Index capacity = 0;
  Index sub_face_count = 0;
  /// Sub-faces of side-A piece p: piece_offsets(p) .. piece_offsets(p+1).
  View<Index*> piece_offsets;
  /// Sub-faces of side-A entry i: entry_offsets_a(i) .. entry_offsets_a(i+1) (contiguous).
  View<Index*> entry_offsets_a;
  /// Sub-faces of side-B entry j: by_b(entry_offsets_b(j) .. entry_offsets_b(j+1)).
  View<Index*> entry_offsets_b;
  View<Index*> by_b;
  /// Work of side B's counting sort: sub-faces per side-B entry and the fill cursor. Both are
  /// zero between updates (the last kernel of an update clears them for the next one).
  View<Index*> count_b;
  View<Index*> cursor_b;
  View<Index*> sub_piece_a;
  View<Index*> sub_piece_b;
  View<Index*> sub_entry_a;
  View<Index*> sub_entry_b;
  View<double*> sub_area;
  View<double* [Dim]> sub_area_vector;
  View<double* [Dim]> sub_centroid;
  /// Sum of the sub-face measures of each entry (l_i covered).
  View<double*> covered_a;
  View<double*> covered_b;
  /// Staging of the one overlap pass: side-A piece p keeps its first stage_capacity overlaps
  /// (side-B piece, measure, centroid) in slots p * stage_capacity + k, and counts them all.
  /// The pass replaces a count pass and a fill pass that both evaluated every candidate pair;
  /// the sub-faces are then copied into place. A piece with more overlaps than slots makes
  /// that update fill directly (the old fill pass) and the staging grow (capacity_factor x
  /// the largest count; 0 before the first update).
  Index stage_capacity = 0;
  View<Index*> stage_piece_b;
  View<double*> stage_area;
  View<double* [Dim]> stage_centroid;
};

namespace detail {
template <int Dim, class ExecSpace>
void allocate_sub_faces(InterfaceOverlap<Dim, ExecSpace>& o, Index capacity) {
  o.capacity = capacity;
  const std::string l = "chimera::overlap";
  using O = InterfaceOverlap<Dim, ExecSpace>;
  o.by_b = typename O::template View<Index*>(l + "::by_b", capacity);
  o.sub_piece_a = typename O::template View<Index*>(l + "::sub_piece_a", capacity);
  o.sub_piece_b = typename O::template View<Index*>(l + "::sub_piece_b", capacity);
  o.sub_entry_a = typename O::template View<Index*>(l + "::sub_entry_a", capacity);
  o.sub_entry_b = typename O::template View<Index*>(l + "::sub_entry_b", capacity);
  o.sub_area = typename O::template View<double*>(l + "::sub_area", capacity);
  o.sub_area_vector = typename O::template View<double* [Dim]>(l + "::sub_area_vector", capacity);
  o.sub_centroid = typename O::template View<double* [Dim]>(l + "::sub_centroid", capacity);
}

template <int Dim, class ExecSpace>
void allocate_staging(InterfaceOverlap<Dim, ExecSpace>& o, Index pieces, Index per_piece) {
  o.stage_capacity = per_piece;
  const std::string l = "chimera::overlap";
  using O = InterfaceOverlap<Dim, ExecSpace>;
  const std::size_t n = static_cast<std::size_t>(pieces) * static_cast<std::size_t>(per_piece);
  o.stage_piece_b = typename O::template View<Index*>(l + "::stage_piece_b", n);
  o.stage_area = typename O::template View<double*>(l + "::stage_area", n);
  o.stage_centroid = typename O::template View<double* [Dim]>(l + "::stage_centroid", n);
}
}  // namespace detail

/// \brief Overlap storage for two sides (sub-face arrays and staging sized on the first
///        compute).
template <int Dim, class ExecSpace>
InterfaceOverlap<Dim, ExecSpace> make_interface_overlap(const InterfaceSide<Dim, ExecSpace>& a,
                                                        const InterfaceSide<Dim, ExecSpace>& b) {
  InterfaceOverlap<Dim, ExecSpace> o;
  const std::string l = "chimera::overlap";
  using O = InterfaceOverlap<Dim, ExecSpace>;
  o.piece_offsets = typename O::template View<Index*>(l + "::piece_offsets", a.piece_count + 1);
  o.entry_offsets_a = typename O::template View<Index*>(l + "::entry_offsets_a", a.entry_count + 1);
  o.entry_offsets_b = typename O::template View<Index*>(l + "::entry_offsets_b", b.entry_count + 1);
  o.count_b = typename O::template View<Index*>(l + "::count_b", b.entry_count);
  o.cursor_b = typename O::template View<Index*>(l + "::cursor_b", b.entry_count);
  o.covered_a = typename O::template View<double*>(l + "::covered_a", a.entry_count);
  o.covered_b = typename O::template View<double*>(l + "::covered_b", b.entry_count);
  detail::allocate_sub_faces(o, 0);
  detail::allocate_staging(o, a.piece_count, 0);
  return o;
}

namespace detail {
/// Both exclusive scans of an update in one launch: side A's piece offsets (piece p's count in
/// piece_offsets(p + 1), scanned in place into piece_offsets(0 .. np)) and side B's entry offsets
/// (entry j's count in count_b(j), into entry_offsets_b(0 .. nb)), with the pieces whose count
/// outgrew their staging slots counted on the way. Each index reads only its own counts, so the
/// scans do not interfere; integer sums, the same on every backend. The scan's total (the
/// sub-face count and the overflow count) is the update's one host round trip.
template <class IndexView>
struct OverlapOffsetsScan {
  struct value_type {
    Index a;         ///< side-A sub-faces (the sub-face total)
    Index b;         ///< side-B sub-faces (the same total)
    Index overflow;  ///< pieces with more overlaps than staging slots
  };
  IndexView piece_offsets, count_b, entry_offsets_b;
  Index np = 0, nb = 0, slots = 0;

  KOKKOS_INLINE_FUNCTION void init(value_type& v) const {
    v.a = 0;
    v.b = 0;
    v.overflow = 0;
  }
  KOKKOS_INLINE_FUNCTION void join(value_type& d, const value_type& s) const {
    d.a += s.a;
    d.b += s.b;
    d.overflow += s.overflow;
  }
  // Kokkos 3.4's backends join through volatile references as well.
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& d, const volatile value_type& s) const {
    d.a = d.a + s.a;  // (compound assignment to volatile is deprecated in C++20)
    d.b = d.b + s.b;
    d.overflow = d.overflow + s.overflow;
  }
  KOKKOS_INLINE_FUNCTION void operator()(const Index i, value_type& sum, const bool final) const {
    if (i <= np) {
      const Index count = i == 0 ? 0 : piece_offsets(i);
      sum.a += count;
      sum.overflow += count > slots ? 1 : 0;
      if (final) {
        piece_offsets(i) = sum.a;
      }
    }
    if (i < nb) {
      const Index count = count_b(i);
      if (final) {
        entry_offsets_b(i) = sum.b;
      }
      sum.b += count;
      if (final && i + 1 == nb) {
        entry_offsets_b(nb) = sum.b;
      }
    } else if (final && i == 0) {
      entry_offsets_b(0) = 0;  // no side-B entries
    }
  }
};
}  // namespace detail

/// \brief Recomputes the sub-faces of sides A and B, whose geometry must be current
///        (update_interface_side_geometry), with side B's bins current (rebuilt after side B
///        moved). Returns true when the sub-face arrays or the staging had to grow (the only
///        allocations; capacity_factor times the count, so on the first call and rarely after).
///        Four kernels and one host round trip (the scan's total) per update: the overlap pass
///        also counts side B's sub-faces per entry, one scan places both sides, side A's
///        placement fills side B's lists, and side B's sort closes the update.
template <int Dim, class ExecSpace>
bool compute_interface_overlap(InterfaceOverlap<Dim, ExecSpace>& overlap,
                               const InterfaceSide<Dim, ExecSpace>& side_a,
                               const InterfaceSide<Dim, ExecSpace>& side_b,
                               const ItemBins<Dim, ExecSpace>& bins_b,
                               const OverlapSettings& settings) {
  const auto a = compat::untracked_copy(side_a);
  const auto b = compat::untracked_copy(side_b);
  const auto bins = compat::untracked_copy(bins_b);
  const OverlapSettings s = settings;
  const Index np = a.piece_count;
  const Index nb = b.entry_count;
  bool grew = false;
  using Scan = detail::OverlapOffsetsScan<Kokkos::View<Index*, typename ExecSpace::memory_space>>;
  typename Scan::value_type totals;
  {
    // The one overlap pass: every candidate pair evaluated once, the overlaps staged per piece,
    // and counted per side-B entry for side B's counting sort (integer atomics, order-
    // independent; plain increments where the kernel runs on one thread).
    const auto offsets = compat::untracked_copy(overlap.piece_offsets);
    const auto count_b = compat::untracked_copy(overlap.count_b);
    const auto stage_piece_b = compat::untracked_copy(overlap.stage_piece_b);
    const auto stage_area = compat::untracked_copy(overlap.stage_area);
    const auto stage_centroid = compat::untracked_copy(overlap.stage_centroid);
    const Index slots = overlap.stage_capacity;
    const bool serial = kernels::runs_serially<ExecSpace>(np);
    kernels::small_parallel_for<ExecSpace>(
        REDYN_LABEL("chimera::overlap_pieces"), np, KOKKOS_LAMBDA(const Index p) {
          Point<Dim> lo, hi;
          detail::piece_query_box<Dim>(a, p, s, lo, hi);
          const detail::PieceQuery<Dim> pq = detail::piece_query<Dim>(a, p);
          Index count = 0;
          if (pq.lp > 0.0) {
            bins.for_each_candidate(lo, hi, [&](const Index q) {
              Point<Dim> c;
              const double area = detail::piece_overlap_of<Dim>(pq, a, b, q, s, c);
              if (area > 0.0) {
                if (count < slots) {
                  const Index slot = p * slots + count;
                  stage_piece_b(slot) = q;
                  stage_area(slot) = area;
                  for (int k = 0; k < Dim; ++k) {
                    stage_centroid(slot, k) = c[k];
                  }
                }
                ++count;
                if (serial) {
                  ++count_b(b.piece_entry(q));
                } else {
                  Kokkos::atomic_add(&count_b(b.piece_entry(q)), Index(1));
                }
              }
              return false;
            });
          }
          offsets(p + 1) = count;
        });
    Scan scan;
    scan.piece_offsets = offsets;
    scan.count_b = count_b;
    scan.entry_offsets_b = overlap.entry_offsets_b;
    scan.np = np;
    scan.nb = nb;
    scan.slots = slots;
    kernels::small_parallel_scan<ExecSpace>(REDYN_LABEL("chimera::overlap_offsets"),
                                            np + 1 > nb ? np + 1 : nb, scan, totals);
  }
  const Index total = totals.a;
  const bool staged = totals.overflow == 0;
  if (total > overlap.capacity) {
    detail::allocate_sub_faces(
        overlap, static_cast<Index>(settings.capacity_factor * static_cast<double>(total)) + 16);
    grew = true;
  }
  overlap.sub_face_count = total;
  const auto o = compat::untracked_copy(overlap);
  if (!staged) {
    // Some piece had more overlaps than staging slots: fill in place, evaluating the
    // candidates again in the same order (rare: the staging then grows for the next update).
    kernels::small_parallel_for<ExecSpace>(
        REDYN_LABEL("chimera::overlap_fill"), np, KOKKOS_LAMBDA(const Index p) {
          Point<Dim> lo, hi;
          detail::piece_query_box<Dim>(a, p, s, lo, hi);
          const detail::PieceQuery<Dim> pq = detail::piece_query<Dim>(a, p);
          if (!(pq.lp > 0.0)) {
            return;
          }
          Index slot = o.piece_offsets(p);
          bins.for_each_candidate(lo, hi, [&](const Index q) {
            Point<Dim> c;
            const double area = detail::piece_overlap_of<Dim>(pq, a, b, q, s, c);
            if (area > 0.0) {
              o.sub_piece_b(slot) = q;
              o.sub_area(slot) = area;
              for (int k = 0; k < Dim; ++k) {
                o.sub_centroid(slot, k) = c[k];
              }
              ++slot;
            }
            return false;
          });
        });
  }
  // Side A, per entry (entries own contiguous pieces, pieces own contiguous sub-faces): the
  // staged overlaps into place with their entries and area vectors, the covered measure, and
  // each sub-face into its side-B entry's list (atomic cursor; the lists are sorted below).
  const Index slots = o.stage_capacity;
  const bool serial_a = kernels::runs_serially<ExecSpace>(a.entry_count + 1);
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::overlap_entries_a"), a.entry_count + 1, KOKKOS_LAMBDA(const Index i) {
        o.entry_offsets_a(i) = o.piece_offsets(a.entry_piece_offsets(i));
        if (i == a.entry_count) {
          return;
        }
        double covered = 0.0;
        for (Index p = a.entry_piece_offsets(i); p < a.entry_piece_offsets(i + 1); ++p) {
          const Index first = o.piece_offsets(p);
          const Index n = o.piece_offsets(p + 1) - first;
          const double lp = a.piece_area(p);
          for (Index u = 0; u < n; ++u) {
            const Index t = first + u;
            if (staged) {
              const Index from = p * slots + u;
              o.sub_piece_b(t) = o.stage_piece_b(from);
              o.sub_area(t) = o.stage_area(from);
              for (int k = 0; k < Dim; ++k) {
                o.sub_centroid(t, k) = o.stage_centroid(from, k);
              }
            }
            const double area = o.sub_area(t);
            const Index j = b.piece_entry(o.sub_piece_b(t));
            o.sub_piece_a(t) = p;
            o.sub_entry_a(t) = i;
            o.sub_entry_b(t) = j;
            for (int k = 0; k < Dim; ++k) {
              o.sub_area_vector(t, k) = area * a.piece_area_vector(p, k) / lp;
            }
            covered += area;
            const Index place =
                serial_a ? o.cursor_b(j)++ : Kokkos::atomic_fetch_add(&o.cursor_b(j), Index(1));
            o.by_b(o.entry_offsets_b(j) + place) = t;
          }
        }
        o.covered_a(i) = covered;
      });
  if (!staged) {
    // Grow the staging to capacity_factor x the largest count of this update.
    Index largest = 0;
    kernels::small_parallel_reduce<ExecSpace>(
        REDYN_LABEL("chimera::overlap_largest_count"), np,
        KOKKOS_LAMBDA(const Index p, Index& m) {
          const Index n = o.piece_offsets(p + 1) - o.piece_offsets(p);
          m = m > n ? m : n;
        },
        Kokkos::Max<Index>(largest));
    // (o's staging Views, untracked, are released here: nothing below reads them.)
    detail::allocate_staging(
        overlap, np,
        static_cast<Index>(settings.capacity_factor * static_cast<double>(largest)) + 1);
    grew = true;
  }
  // Side B: each entry's list sorted by sub-face index (the order does not depend on the
  // atomics above), its covered measure summed in that order.
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::overlap_sort_b"), nb, KOKKOS_LAMBDA(const Index j) {
        const Index first = o.entry_offsets_b(j), last = o.entry_offsets_b(j + 1);
        for (Index u = first + 1; u < last; ++u) {
          const Index v = o.by_b(u);
          Index w = u;
          while (w > first && o.by_b(w - 1) > v) {
            o.by_b(w) = o.by_b(w - 1);
            --w;
          }
          o.by_b(w) = v;
        }
        double covered = 0.0;
        for (Index u = first; u < last; ++u) {
          covered += o.sub_area(o.by_b(u));
        }
        o.covered_b(j) = covered;
        // Cleared for the next update (saves two fills per update).
        o.count_b(j) = 0;
        o.cursor_b(j) = 0;
      });
  return grew;
}

}  // namespace redyn::chimera
