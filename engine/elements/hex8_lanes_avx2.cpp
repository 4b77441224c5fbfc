// The one-point hex8 kernel with AVX2 (four lanes per instruction), chosen
// at run time where the processor has it (compute_internal_forces.cpp).
//
// Only this file's own functions are built for AVX2: the headers it shares
// with the rest of the engine (Eigen, the model) come first, under the
// build's default target, and the target pragma covers hex8_lanes.hpp alone
// (its functions in namespace avx2). Code the compiler does not inline is
// then the portable build's, so no AVX2 instruction can leak into the
// portable path through an inline function the linker picks from here.
#include <cmath>

#include "elements/element_kernel.hpp"
#include "elements/hex8.hpp"

#pragma GCC push_options
#pragma GCC target("avx2")
#define HEX8_LANES_NS avx2
#include "elements/hex8_lanes.hpp"
#pragma GCC pop_options

namespace impact::kernel {

__attribute__((target("avx2"))) void hex8_chunk_avx2(Model& m, ElementBatch& b, int e0, int e1,
                                                     double dt_prev, Coefficients q,
                                                     ChunkResult& res) {
  avx2::hex8_chunk<avx2::v4d>(m, b, e0, e1, dt_prev, q, res);
}

}  // namespace impact::kernel
