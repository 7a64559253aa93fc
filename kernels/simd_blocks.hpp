#pragma once
/// \file
/// \brief Loops over many independent items (edges, nodes) in fixed blocks of consecutive
///        indices whose inner loop the host compiler vectorises (OpenMP simd): the edge-flux
///        arithmetic is a chain of dependent divisions and square roots per edge (Roe average,
///        sound speed, entropy fix), so one edge at a time leaves the divider idle most of the
///        time, while the lanes of a vector run several edges' chains side by side.
///
/// Every item is computed by the same expressions as before, lane by lane (IEEE arithmetic is
/// exact per lane; the block size and the split of the blocks among threads do not change
/// which items share a vector), so results do not depend on the thread count or the backend.
/// Device spaces (memory the host cannot reach) run one item per thread as before.

#include "kernels/kokkos_compat.hpp"
#include "mesh/element_type.hpp"

#include <Kokkos_Core.hpp>

#include <string>

/// \brief `#pragma omp simd` for the host compiler (GCC and Clang take it with -fopenmp or
///        -fopenmp-simd; ReDyn's compile options add the latter), nothing in device code.
#if defined(__GNUC__) && !defined(__CUDA_ARCH__)
#define REDYN_PRAGMA_SIMD _Pragma("omp simd")
#else
#define REDYN_PRAGMA_SIMD
#endif

/// \brief Full unrolling of a fixed-count loop inside a vectorised body (host GCC and Clang):
///        GCC vectorises innermost loops only, so a loop over the variables that holds a flux
///        evaluation must be unrolled for the block loop around it to vectorise.
#if defined(__GNUC__) && !defined(__CUDA_ARCH__)
#define REDYN_PRAGMA_UNROLL _Pragma("GCC unroll 8")
#else
#define REDYN_PRAGMA_UNROLL
#endif

namespace redyn::kernels {

using mesh::Index;

/// Items per block: two AVX-512 or four AVX2 vectors of doubles, enough independent chains to
/// fill the divider and few enough that a block's states stay in registers and L1.
inline constexpr Index simd_block_items = 8;

namespace detail {
/// The block functor of simd_parallel_for() on a host space. Flattened (GCC, Clang), so that the
/// body and everything it calls are inlined into the vectorised loop, which the vectoriser
/// needs (a call in the loop stops it).
template <class Body>
struct SimdBlocks {
  Body body;
  Index n = 0;

#if defined(__GNUC__)
  [[gnu::flatten]]
#endif
  void
  operator()(const Index block) const {
    const Index begin = block * simd_block_items;
    if (begin + simd_block_items <= n) {
      REDYN_PRAGMA_SIMD
      for (Index l = 0; l < simd_block_items; ++l) {
        body(begin + l);
      }
    } else {
      for (Index i = begin; i < n; ++i) {
        body(i);
      }
    }
  }
};
}  // namespace detail

namespace detail {
/// body(i) over [0, n): on a host space `launch_blocks(blocks, functor)` launches the block
/// functor over [0, blocks); elsewhere one index per work item on ExecSpace.
template <class ExecSpace, class Body, class LaunchBlocks>
void launch_simd_blocks(const std::string& label, Index n, const Body& body,
                        const LaunchBlocks& launch_blocks) {
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace,
                                           typename ExecSpace::memory_space>::accessible) {
    launch_blocks((n + simd_block_items - 1) / simd_block_items, SimdBlocks<Body>{body, n});
  } else {
    Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(0, n), body);
  }
}
}  // namespace detail

/// \brief Kokkos::parallel_for of body(i) over [0, n): on a host space over blocks of
///        simd_block_items consecutive indices with a vectorised inner loop, else one index
///        per work item.
template <class ExecSpace, class Body>
void simd_parallel_for(const std::string& label, Index n, const Body& body) {
  detail::launch_simd_blocks<ExecSpace>(
      label, n, body, [&](const Index blocks, const auto& functor) {
        Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(0, blocks), functor);
      });
}

namespace detail {
/// The block functor of simd_parallel_count() on a host space: the flags of a block's items go
/// into a small array in the vectorised loop (a running count there would be a loop-carried
/// dependence, which `omp simd` does not allow), then are summed.
template <class Body>
struct SimdCountBlocks {
  Body body;
  Index n = 0;

#if defined(__GNUC__)
  [[gnu::flatten]]
#endif
  void
  operator()(const Index block, Index& count) const {
    const Index begin = block * simd_block_items;
    if (begin + simd_block_items <= n) {
      int flagged[simd_block_items];
      REDYN_PRAGMA_SIMD
      for (Index l = 0; l < simd_block_items; ++l) {
        flagged[l] = body(begin + l) ? 1 : 0;
      }
      for (Index l = 0; l < simd_block_items; ++l) count += flagged[l];
    } else {
      for (Index i = begin; i < n; ++i) count += body(i) ? 1 : 0;
    }
  }
};
}  // namespace detail

/// \brief How many i in [0, n) body(i) (which may also write its item's results) returns true
///        for: simd_parallel_for() with a count (an integer sum, the same on every backend and
///        thread count).
template <class ExecSpace, class Body>
Index simd_parallel_count(const std::string& label, Index n, const Body& body) {
  Index count = 0;
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace,
                                           typename ExecSpace::memory_space>::accessible) {
    const Index blocks = (n + simd_block_items - 1) / simd_block_items;
    Kokkos::parallel_reduce(label, Kokkos::RangePolicy<ExecSpace>(0, blocks),
                            detail::SimdCountBlocks<Body>{body, n}, count);
  } else {
    Kokkos::parallel_reduce(
        label, Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i, Index& c) { c += body(i) ? 1 : 0; }, count);
  }
  return count;
}

}  // namespace redyn::kernels
