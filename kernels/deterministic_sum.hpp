#pragma once
/// \file
/// \brief Sums over nodes or boundary entries whose bits do not depend on the backend or the
///        thread count: fixed-size blocks are summed in index order on the device, the block
///        partials in block order on the host. Kokkos' own parallel_reduce combines per-thread
///        partials, whose grouping changes with the thread count; loads, residual norms and
///        anything else that feeds the output must not.

#include "kernels/kokkos_compat.hpp"
#include "kernels/small_kernels.hpp"
#include "mesh/element_type.hpp"

#include <array>
#include <string>
#include <utility>

namespace redyn::kernels {

using mesh::Index;

/// \brief Workspace for deterministic sums of N doubles over up to `capacity` items; allocated
///        once, reused every call (no allocation in the time loop).
template <int N, class ExecSpace>
class DeterministicSum {
 public:
  static constexpr Index block_size = 256;
  using memory_space = typename ExecSpace::memory_space;

  DeterministicSum() = default;
  DeterministicSum(const std::string& label, Index capacity)
      : m_partials(label + "::partials", (capacity + block_size - 1) / block_size + 1),
        m_host(Kokkos::create_mirror_view(m_partials)) {}

  /// \brief Returns sum_{i in [begin, end)} term(i), with term(i, double (&out)[N]) adding item
  ///        i's contribution into out (a KOKKOS_LAMBDA).
  template <class Term>
  std::array<double, N> operator()(const char* label, Index begin, Index end,
                                   const Term& term) const {
    std::array<double, N> total{};
    if (end <= begin) return total;
    const Index blocks = (end - begin + block_size - 1) / block_size;
    const auto partials = m_partials;
    const auto block_sum = KOKKOS_LAMBDA(const Index b) {
      double sum[N] = {};
      const Index first = begin + b * block_size;
      const Index last = first + block_size < end ? first + block_size : end;
      for (Index i = first; i < last; ++i) term(i, sum);
      for (int k = 0; k < N; ++k) partials(b, k) = sum[k];
    };
    // Few items (wall loads of a small grid, interface totals): one serial loop, not a
    // parallel region per call (kernels/small_kernels.hpp); the blocks are the same.
    // Kokkos takes the label as a std::string: kept in a member, whose capacity the first call
    // sets, so that a call in the time loop allocates nothing.
    m_label.assign(label);
    detail::launch_small<ExecSpace>(end - begin, blocks, [&](const auto& policy) {
      Kokkos::parallel_for(m_label, policy, block_sum);
    });
    if (m_host.data() != m_partials.data()) {
      const auto used = std::make_pair(Index(0), blocks);
      Kokkos::deep_copy(Kokkos::subview(m_host, used, Kokkos::ALL),
                        Kokkos::subview(m_partials, used, Kokkos::ALL));
    } else {
      ExecSpace().fence();  // host memory: the partials are the mirror; only wait for them
    }
    for (Index b = 0; b < blocks; ++b) {
      for (int k = 0; k < N; ++k) total[k] += m_host(b, k);
    }
    return total;
  }

 private:
  mutable std::string m_label;
  Kokkos::View<double* [N], memory_space> m_partials;
  typename Kokkos::View<double* [N], memory_space>::HostMirror m_host;
};

}  // namespace redyn::kernels
