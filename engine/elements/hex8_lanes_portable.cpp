// The one-point hex8 kernel for the build's own instruction set (SSE2 on
// x86-64: two lanes per instruction), and its one-lane scalar reference.
#define HEX8_LANES_NS portable
#include "elements/hex8_lanes.hpp"

namespace impact::kernel {

void hex8_chunk_portable(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                         ChunkResult& res) {
  portable::hex8_chunk<portable::v4d>(m, b, e0, e1, dt_prev, q, res);
}

void hex8_chunk_scalar(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                       ChunkResult& res) {
  portable::hex8_chunk<double>(m, b, e0, e1, dt_prev, q, res);
}

}  // namespace impact::kernel
