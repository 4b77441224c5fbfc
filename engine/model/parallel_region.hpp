// What share of a step runs outside parallel loops (issue 12: "the step's
// serial fraction, target <= 2%, so that 16 or 64 cores would still
// scale"). Every TBB parallel algorithm of the step sits inside a
// ParallelRegion; while a benchmark has turned the clock on, the wall time
// the step's thread spends inside outermost regions is summed. With one
// thread, (step time - that sum) / step time is the serial fraction: the
// part of the step that more cores cannot shorten (Amdahl). Off (the
// default), a region costs one relaxed atomic load.
#pragma once

#include <atomic>
#include <chrono>

namespace impact {

class ParallelRegion {
 public:
  ParallelRegion() noexcept {
    if (!clock_on().load(std::memory_order_relaxed)) return;
    counted_ = true;
    if (depth()++ > 0) return;
    timed_ = true;
    start_ = std::chrono::steady_clock::now();
  }
  ~ParallelRegion() {
    if (!counted_) return;
    --depth();
    if (!timed_) return;
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now() - start_)
                        .count();
    inside_ns().fetch_add(ns, std::memory_order_relaxed);
  }
  ParallelRegion(const ParallelRegion&) = delete;
  ParallelRegion& operator=(const ParallelRegion&) = delete;

  // Turns the clock on (and zeroes the sum) or off. Between steps only.
  static void enable(bool on) {
    inside_ns().store(0);
    clock_on().store(on);
  }
  // Seconds spent inside outermost regions since enable(true).
  static double seconds_inside() { return 1e-9 * static_cast<double>(inside_ns().load()); }

 private:
  static std::atomic<bool>& clock_on() {
    static std::atomic<bool> on{false};
    return on;
  }
  static std::atomic<long long>& inside_ns() {
    static std::atomic<long long> ns{0};
    return ns;
  }
  // Regions opened by this thread and not yet closed: a region inside a
  // region is not timed again. (With several threads a worker's region
  // nested in the step's would be: the figure is meant for one thread.)
  static int& depth() {
    thread_local int d = 0;
    return d;
  }
  bool counted_ = false, timed_ = false;
  std::chrono::steady_clock::time_point start_{};
};

}  // namespace impact
