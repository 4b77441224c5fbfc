// Four doubles as one GCC vector (internal to materials/): the lane type of
// the eigen-solver (sym_eigen.cpp) and of the hypoelastic trial stress
// (plasticity.cpp). Each operation is one instruction for the four lanes
// with AVX2 (the functions that use it are built for it too, with
// target_clones), two with SSE2, and the same IEEE operation per lane as the
// scalar code: lanes are bitwise independent of each other. The files that
// include this are built with -Wno-psabi (vectors pass between their own
// inline functions, never across a library boundary).
#pragma once

#include <cstring>

namespace impact::materials::detail {

typedef double v4 __attribute__((vector_size(32)));
typedef long long m4 __attribute__((vector_size(32)));

inline v4 ld(const double* p) {
  v4 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void st(double* p, v4 v) { std::memcpy(p, &v, sizeof v); }

// The AVX2 and default builds of a function, chosen at load time by an
// ifunc resolver (GCC's target_clones). Not under ThreadSanitizer: the
// resolver runs while the dynamic linker relocates, before the TSan runtime
// is up, and its instrumented entry crashes the process there; the tsan
// preset builds the default version alone (the same results: lanes are
// bitwise the scalar code either way).
#if defined(__SANITIZE_THREAD__)
#define IMPACT_AVX2_CLONES
#else
#define IMPACT_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif

}  // namespace impact::materials::detail
