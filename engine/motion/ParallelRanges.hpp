// parallelRanges: tbb::parallel_for over [0, count) whose TBB body captures nothing, so that
// ThreadSanitizer sees every hand-off between the caller and the bodies.
//
// Why not a plain lambda: Debian's libtbb is not built with TSan. oneTBB copies a body into each
// task it spawns, on whichever thread splits the range, and orders a thief's read of that copy
// (and the reuse of a finished task's memory) only inside libtbb.so. A body with captures is
// then reported as racing with itself, intermittently (google/sanitizers#1004). A body with no
// captures has no bytes to copy. Here the caller's function is published through an atomic slot
// of our own (a release store the bodies acquire), and the slot's index travels in the range's
// bounds, which oneTBB copies in its own header code (its races are suppressed in
// tools/tsan.supp). Every body ends with a release on the job's counter that the caller acquires
// after the loop, so the bodies' writes happen before the caller's reads in TSan's eyes as well.
//
// Calls may nest and run concurrently (the slots are claimed lock-free). When every slot is taken
// the call runs its range in the calling thread: the same answer, one core.
#pragma once

#include <cstddef>

namespace mrcr {

namespace detail {
using RangeCall = void (*)(const void* fn, std::size_t begin, std::size_t end);
void parallelRanges(std::size_t count, std::size_t grain, RangeCall call, const void* fn);
// The slots held by running calls (for tests).
std::size_t parallelRangesSlotsInUse();
}  // namespace detail

// Calls fn(begin, end) on disjoint sub-ranges covering [0, count), in parallel, each at least
// `grain` long where the range allows; returns after every call has returned. fn may capture by
// reference: it is never copied. An exception thrown by fn is rethrown here, as by
// tbb::parallel_for.
template <class Fn>
void parallelRanges(std::size_t count, std::size_t grain, const Fn& fn) {
  detail::parallelRanges(
      count, grain, [](const void* f, std::size_t begin, std::size_t end) { (*static_cast<const Fn*>(f))(begin, end); },
      &fn);
}

}  // namespace mrcr
