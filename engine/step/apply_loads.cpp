// External forces at x^n (DESIGN.md stage 2): gravity, f = m g on every node
// of a deformable body; then prescribed motion (prescribe_motion.cpp).
// Tractions and pressure loads come with their issue.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "step/stages.hpp"
#include "model/parallel_region.hpp"

namespace impact {

void apply_loads(Model& m, const StepTimes& st) {
  const Vec3 g = m.gravity;
  auto& s = m.state;
  {
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(tbb::blocked_range<int>(0, s.size(), 4096), [&](const tbb::blocked_range<int>& r) {
      for (int i = r.begin(); i < r.end(); ++i) s.f_ext[i] = s.mass[i] * g;
    });
  }
  prescribe_motion(m, st);
}

}  // namespace impact
