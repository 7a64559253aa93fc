#pragma once
/// \file
/// \brief Launches for kernels over few items (interface entries, pieces and sub-faces, bins):
///        on a host execution space they run as a plain loop on Kokkos::Serial when the space
///        has one thread, or when the range is small, instead of opening an OpenMP parallel
///        region. A region costs about 1.7 us on one thread (fork, join and a futex wake per
///        launch; 0.15 us for the Serial loop, measured on the AMD EPYC KVM machine of
///        perf/RESULTS.md) and 15-25 us on two threads of a loaded machine, while the ~10
///        kernels of a Chimera overlap update each do a few microseconds of work. Every index
///        runs the same code in index order, as on one OpenMP thread, so results are the same
///        bits (the kernels that use them are written to be independent of the thread count:
///        integer atomics whose results are sorted, exact min / max, scans). Device execution
///        spaces (memory the host cannot reach) always launch on their own space.

#include "kernels/kokkos_compat.hpp"
#include "kernels/simd_blocks.hpp"
#include "mesh/element_type.hpp"

#include <Kokkos_Core.hpp>

#include <string>
#include <type_traits>

namespace redyn::kernels {

using mesh::Index;

/// Below this many items a kernel on a multi-threaded host space runs serially: at ~10-100 ns
/// an item, what sharing the work among threads could save is then of the order of a parallel
/// region's fork-join cost (a few us on an idle machine, 15-25 us on a loaded one).
inline constexpr Index small_kernel_items = 512;

namespace detail {
#if defined(KOKKOS_ENABLE_SERIAL)
/// Whether ExecSpace's memory is the host's and ExecSpace is not Serial already.
template <class ExecSpace>
inline constexpr bool has_serial_alternative =
    !std::is_same_v<ExecSpace, Kokkos::Serial> &&
    Kokkos::SpaceAccessibility<Kokkos::Serial, typename ExecSpace::memory_space>::accessible;
#else
template <class ExecSpace>
inline constexpr bool has_serial_alternative = false;
#endif

/// Whether a kernel of `items` items launches on Serial instead of ExecSpace (see the file
/// comment).
template <class ExecSpace>
bool serial_launch(Index items) {
  if constexpr (has_serial_alternative<ExecSpace>) {
    return items < small_kernel_items || compat::concurrency<ExecSpace>() == 1;
  }
  return false;
}

/// Runs `launch(policy)` over [0, range) with a Serial policy when the kernel's `items` are
/// few (serial_launch()), else with an ExecSpace policy.
template <class ExecSpace, class Launch>
void launch_small(Index items, Index range, const Launch& launch) {
#if defined(KOKKOS_ENABLE_SERIAL)
  if constexpr (has_serial_alternative<ExecSpace>) {
    if (serial_launch<ExecSpace>(items)) {
      launch(Kokkos::RangePolicy<Kokkos::Serial>(0, range));
      return;
    }
  }
#endif
  launch(Kokkos::RangePolicy<ExecSpace>(0, range));
}

/// launch_small() over [0, n) for n items.
template <class ExecSpace, class Launch>
void launch_small(Index n, const Launch& launch) {
  launch_small<ExecSpace>(n, n, launch);
}
}  // namespace detail

/// \brief Whether a small kernel over `items` items runs its indices one after another on one
///        thread (the Serial launch of launch_small(), a Serial space, or a host space with one
///        thread): it may then count with plain increments, where other launches need atomics
///        (an uncontended atomic increment still costs a locked instruction, about 20 cycles).
template <class ExecSpace>
bool runs_serially(Index items) {
#if defined(KOKKOS_ENABLE_SERIAL)
  if constexpr (std::is_same_v<ExecSpace, Kokkos::Serial>) {
    return true;
  }
#endif
  return detail::serial_launch<ExecSpace>(items);
}

/// \brief Kokkos::parallel_for over [0, n) (see the file comment).
template <class ExecSpace, class Functor>
void small_parallel_for(const std::string& label, Index n, const Functor& functor) {
  detail::launch_small<ExecSpace>(
      n, [&](const auto& policy) { Kokkos::parallel_for(label, policy, functor); });
}

/// \brief simd_parallel_for() (kernels/simd_blocks.hpp: blocks of consecutive indices with a
///        vectorised inner loop on host spaces) with the Serial launch of small ranges.
template <class ExecSpace, class Body>
void small_simd_parallel_for(const std::string& label, Index n, const Body& body) {
  detail::launch_simd_blocks<ExecSpace>(
      label, n, body, [&](const Index blocks, const auto& functor) {
        detail::launch_small<ExecSpace>(
            n, blocks, [&](const auto& policy) { Kokkos::parallel_for(label, policy, functor); });
      });
}

/// \brief Kokkos::parallel_reduce over [0, n) into `reducer` (a Kokkos reducer of a host
///        value; see the file comment).
template <class ExecSpace, class Functor, class Reducer>
void small_parallel_reduce(const std::string& label, Index n, const Functor& functor,
                           const Reducer& reducer) {
  detail::launch_small<ExecSpace>(
      n, [&](const auto& policy) { Kokkos::parallel_reduce(label, policy, functor, reducer); });
}

/// \brief Kokkos::parallel_scan over [0, n) (see the file comment). The functor must not rely
///        on a pass with final == false: the serial scan makes only the final one.
template <class ExecSpace, class Functor>
void small_parallel_scan(const std::string& label, Index n, const Functor& functor) {
  detail::launch_small<ExecSpace>(
      n, [&](const auto& policy) { Kokkos::parallel_scan(label, policy, functor); });
}

/// \brief small_parallel_scan() that also returns the scan's total in `total`.
template <class ExecSpace, class Functor, class Value>
void small_parallel_scan(const std::string& label, Index n, const Functor& functor, Value& total) {
  detail::launch_small<ExecSpace>(
      n, [&](const auto& policy) { Kokkos::parallel_scan(label, policy, functor, total); });
}

/// \brief Every element of a rank-1 or rank-2 View set to `value` (v(i) or v(i, k)), as
///        small_parallel_for() over the first index. Not Kokkos::deep_copy(v, value): that
///        builds its label string, an allocation per call in the time loop.
template <class ExecSpace, class View>
void fill_view(const std::string& label, const View& v, typename View::const_value_type value) {
  static_assert(View::rank == 1 || View::rank == 2, "fill_view: a rank-1 or rank-2 View");
  const Index n = static_cast<Index>(v.extent(0));
  if constexpr (View::rank == 1) {
    small_parallel_for<ExecSpace>(
        label, n, KOKKOS_LAMBDA(const Index i) { v(i) = value; });
  } else {
    const Index m = static_cast<Index>(v.extent(1));
    small_parallel_for<ExecSpace>(
        label, n, KOKKOS_LAMBDA(const Index i) {
          for (Index k = 0; k < m; ++k) v(i, k) = value;
        });
  }
}

}  // namespace redyn::kernels
