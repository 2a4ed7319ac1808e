// Limits and Termination: what every planner must honour (OMPL's PlannerTerminationCondition).
// Planners poll expired() in their main loop and check memoryAllows() before large allocations;
// on expiry they return their best plan so far with status `timeout`.
#pragma once
#include <atomic>
#include <chrono>
#include <cstddef>
#include <limits>

namespace mrcr {

struct Limits {
  double time_s = std::numeric_limits<double>::infinity();  // wall-clock budget of one solve
  double memory_mb = 0;                                     // 0: no budget
  int threads = 1;                                          // worker threads a planner may use
};

class Termination {
 public:
  explicit Termination(const Limits& limits)
      : limits_(limits), start_(std::chrono::steady_clock::now()) {}
  const Limits& limits() const { return limits_; }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double remaining() const { return limits_.time_s - elapsed(); }
  bool expired() const { return stop_.load(std::memory_order_relaxed) || elapsed() >= limits_.time_s; }
  void requestStop() const { stop_.store(true, std::memory_order_relaxed); }
  // True when `bytes` more fit in the memory budget (no budget: always).
  bool memoryAllows(std::size_t bytes) const {
    return limits_.memory_mb <= 0 || static_cast<double>(bytes) <= limits_.memory_mb * 1024.0 * 1024.0;
  }

 private:
  Limits limits_;
  std::chrono::steady_clock::time_point start_;
  mutable std::atomic<bool> stop_{false};
};

}  // namespace mrcr
