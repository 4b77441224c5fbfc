// Large arrays sized and filled in parallel, for a model's start (issue 12:
// "a 1M-element scene starts in <= 5 s"). perf on a 343k-element hex8 box:
// about half of the start went to filling fresh arrays serially, and a
// quarter of all samples were the first-touch page faults inside those
// fills. For Eigen vector and matrix types a std::vector's resize writes
// nothing (their default constructor leaves the coefficients
// uninitialised), so the parallel fill below is the first touch, spread
// over the threads. Types that resize would value-initialise (zero)
// serially anyway are assigned as before.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace impact {

template <class T>
void parallel_assign(std::vector<T>& v, std::size_t n, const T& value) {
  if constexpr (std::is_trivially_default_constructible_v<T>) {
    v.assign(n, value);
  } else {
    v.clear();
    v.resize(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::size_t{1} << 14),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        std::fill(v.begin() + static_cast<std::ptrdiff_t>(r.begin()),
                                  v.begin() + static_cast<std::ptrdiff_t>(r.end()), value);
                      });
  }
}

}  // namespace impact
