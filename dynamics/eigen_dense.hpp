#pragma once
// Eigen's dense module for ReDyn's host-side least-squares and small dense algebra.
//
// Why a wrapper: GCC 12.0-12.2 reports its own AVX-512 intrinsics (`__m512d __Y = __Y;` in
// _mm512_undefined_pd, used by the unpack intrinsics of Eigen's AVX-512 GEMM packing) as
// "may be used uninitialized" once they are inlined into a dynamic-size product, which
// -Werror turns into a failed build on any AVX-512 CPU with -march=native (GCC bug 105593,
// fixed in GCC 12.3; Debian 12 ships 12.2). GCC decides at the intrinsic's own location, so
// the pragma around the headers silences exactly that false positive and leaves the warning
// on for ReDyn's code. Include this before any other header that pulls in <immintrin.h>.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
