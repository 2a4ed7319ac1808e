// Limits and Termination: what every planner must honour (OMPL's PlannerTerminationCondition).
// Planners poll expired() in their main loop and check memoryAllows() before large allocations;
// on expiry they return their best plan so far with status `timeout`.
//
// Sub-phases (a solve's T1 computation and planner, astar's incumbent seeding, ...) run under a
// child() of the termination they belong to: it expires at its own time limit or as soon as its
// parent does, so a stop requested from outside (requestStop on the outermost one) reaches
// every phase, however deep.
#pragma once
#include <algorithm>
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
  // `parent`, when given, must outlive this one.
  explicit Termination(const Limits& limits, const Termination* parent = nullptr)
      : limits_(limits), parent_(parent), start_(std::chrono::steady_clock::now()) {}
  Termination(const Termination&) = delete;
  Termination& operator=(const Termination&) = delete;

  // A sub-phase with at most `time_s` of its own; memory budget and threads as this one.
  Termination child(double time_s) const {
    Limits l = limits_;
    l.time_s = time_s;
    return Termination(l, this);
  }

  const Limits& limits() const { return limits_; }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  // The least time left of this one and its ancestors.
  double remaining() const {
    const double own = limits_.time_s - elapsed();
    return parent_ ? std::min(own, parent_->remaining()) : own;
  }
  bool expired() const {
    return stop_.load(std::memory_order_relaxed) || elapsed() >= limits_.time_s || (parent_ && parent_->expired());
  }
  // Ends this one and every child of it; safe from any thread.
  void requestStop() const { stop_.store(true, std::memory_order_relaxed); }
  // True when `bytes` more fit in the memory budget (no budget: always).
  bool memoryAllows(std::size_t bytes) const {
    return limits_.memory_mb <= 0 || static_cast<double>(bytes) <= limits_.memory_mb * 1024.0 * 1024.0;
  }

 private:
  Limits limits_;
  const Termination* parent_;
  std::chrono::steady_clock::time_point start_;
  mutable std::atomic<bool> stop_{false};
};

}  // namespace mrcr
