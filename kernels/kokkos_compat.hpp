#pragma once
/// \file
/// \brief The one place where ReDyn touches Kokkos APIs that differ between Kokkos 3.4 (built
///        in CI) and Kokkos 4.x/5.x (what CUDA users bring). Everything else uses only the
///        API common to both.

#include <Kokkos_Core.hpp>

#if defined(KOKKOS_ENABLE_OPENMP) && defined(_OPENMP)
#include <omp.h>
#endif

#include <string>

#if KOKKOS_VERSION >= 30700
#define REDYN_KOKKOS_HAS_MATH 1
#else
#define REDYN_KOKKOS_HAS_MATH 0
#endif

namespace redyn::compat {

/// \brief Device-callable math: Kokkos:: from 3.7 on, Kokkos::Experimental:: in 3.4 to 3.6.
#if REDYN_KOKKOS_HAS_MATH
#define REDYN_KOKKOS_MATH Kokkos
#else
#define REDYN_KOKKOS_MATH Kokkos::Experimental
#endif
KOKKOS_INLINE_FUNCTION double sqrt(double x) { return REDYN_KOKKOS_MATH::sqrt(x); }
KOKKOS_INLINE_FUNCTION double cbrt(double x) { return REDYN_KOKKOS_MATH::cbrt(x); }
KOKKOS_INLINE_FUNCTION double abs(double x) { return REDYN_KOKKOS_MATH::fabs(x); }
KOKKOS_INLINE_FUNCTION double pow(double x, double y) { return REDYN_KOKKOS_MATH::pow(x, y); }
KOKKOS_INLINE_FUNCTION double exp(double x) { return REDYN_KOKKOS_MATH::exp(x); }
KOKKOS_INLINE_FUNCTION double log(double x) { return REDYN_KOKKOS_MATH::log(x); }
KOKKOS_INLINE_FUNCTION bool isfinite(double x) { return REDYN_KOKKOS_MATH::isfinite(x); }
#undef REDYN_KOKKOS_MATH
KOKKOS_INLINE_FUNCTION double fmin(double a, double b) { return a < b ? a : b; }
KOKKOS_INLINE_FUNCTION double fmax(double a, double b) { return a > b ? a : b; }

/// \brief Number of threads (or device units) of an execution space instance; Kokkos 4
///        removed the static ExecSpace::concurrency().
template <class ExecSpace>
int concurrency(const ExecSpace& space = ExecSpace()) {
  return space.concurrency();
}

/// \brief Initialises Kokkos for the lifetime of the object with `threads` host threads
///        (0: Kokkos' default). InitArguments was replaced by InitializationSettings in 3.7.
class ScopedKokkos {
 public:
  explicit ScopedKokkos(int threads) {
#if defined(KOKKOS_ENABLE_OPENMP) && defined(_OPENMP)
    // An explicit thread count wins over OMP_NUM_THREADS: otherwise Kokkos' OpenMP start-up
    // prints an oversubscription warning on standard output (into `--json` output) when the
    // environment allows fewer threads than asked for.
    if (threads > 0) omp_set_num_threads(threads);
#endif
#if KOKKOS_VERSION >= 30700
    Kokkos::InitializationSettings settings;
    if (threads > 0) settings.set_num_threads(threads);
    Kokkos::initialize(settings);
#else
    Kokkos::InitArguments arguments;
    if (threads > 0) arguments.num_threads = threads;
    Kokkos::initialize(arguments);
#endif
  }
  ~ScopedKokkos() { Kokkos::finalize(); }
  ScopedKokkos(const ScopedKokkos&) = delete;
  ScopedKokkos& operator=(const ScopedKokkos&) = delete;
};

/// \brief A kernel or region label as a std::string built once per call site. Kokkos takes
///        labels as `const std::string&`, so a string literal longer than the small-string
///        buffer (15 characters in libstdc++) would allocate a temporary at every launch, and
///        the time loop must not allocate (tests/dynamics/test_no_allocation.cpp).
#define REDYN_LABEL(text)                            \
  ([]() -> const std::string& {                      \
    static const std::string redyn_label_text(text); \
    return redyn_label_text;                         \
  }())

/// \brief RAII profiling region (Kokkos::Profiling::ScopedRegion is newer than 3.4).
class ScopedRegion {
 public:
  explicit ScopedRegion(const std::string& name) { Kokkos::Profiling::pushRegion(name); }
  ~ScopedRegion() { Kokkos::Profiling::popRegion(); }
  ScopedRegion(const ScopedRegion&) = delete;
  ScopedRegion& operator=(const ScopedRegion&) = delete;
};

/// \brief A copy of `value` (a View, or a struct of Views such as a Chimera interface side)
///        whose Views do not count references, nor do copies made from it. A kernel's lambda
///        copies every View it captures, and a counted copy costs an atomic increment and
///        decrement of the allocation's count on the host: for the ~10 short kernels of a
///        Chimera update, which capture whole structs of 10-20 Views each, that was about a
///        sixth of their time. The copy must not outlive the Views it copies (take it for the
///        duration of one function). Kokkos' own dispatch copies functors this way (through
///        Impl::SharedAllocationRecord's tracking switch, the same in Kokkos 3.4 to 4.x).
template <class T>
T untracked_copy(const T& value) {
  Kokkos::Impl::SharedAllocationRecord<void, void>::tracking_disable();
  T copy(value);
  Kokkos::Impl::SharedAllocationRecord<void, void>::tracking_enable();
  return copy;
}

}  // namespace redyn::compat
