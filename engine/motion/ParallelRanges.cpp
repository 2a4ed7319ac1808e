// parallelRanges: the slot table and the one capture-free TBB body (ParallelRanges.hpp).
#include "engine/motion/ParallelRanges.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <atomic>
#include <cstdint>

namespace mrcr::detail {
namespace {

struct Job {
  RangeCall call;
  const void* fn;
  mutable std::atomic<int> done{0};  // bumped (release) at the end of every body
};

// A range's bounds are (slot << kSlotShift) + index: oneTBB splits a blocked_range at the
// midpoint of its bounds, so every piece keeps the slot in its high bits.
constexpr int kSlotShift = 48;
constexpr std::size_t kIndexMask = (std::size_t{1} << kSlotShift) - 1;
constexpr std::size_t kSlots = 64;  // more concurrent or nested loops than any planner makes
std::array<std::atomic<const Job*>, kSlots> slots{};

// A body's end, also when its call throws: a release on the job's counter.
class DoneMark {
 public:
  explicit DoneMark(const Job& job) : job_(job) {}
  ~DoneMark() { job_.done.fetch_add(1, std::memory_order_release); }
  DoneMark(const DoneMark&) = delete;
  DoneMark& operator=(const DoneMark&) = delete;

 private:
  const Job& job_;
};

// Frees the claimed slot on every path out, an exception from a body included.
class SlotClaim {
 public:
  explicit SlotClaim(const Job* job) {
    for (std::size_t s = 0; s < kSlots; ++s) {
      const Job* expected = nullptr;
      if (slots[s].compare_exchange_strong(expected, job, std::memory_order_acq_rel)) {
        slot_ = s;
        return;
      }
    }
  }
  ~SlotClaim() {
    if (claimed()) slots[slot_].store(nullptr, std::memory_order_release);
  }
  SlotClaim(const SlotClaim&) = delete;
  SlotClaim& operator=(const SlotClaim&) = delete;
  bool claimed() const { return slot_ < kSlots; }
  std::size_t slot() const { return slot_; }

 private:
  std::size_t slot_ = kSlots;
};

}  // namespace

void parallelRanges(std::size_t count, std::size_t grain, RangeCall call, const void* fn) {
  if (count == 0) return;
  Job job{call, fn};
  const SlotClaim claim(&job);  // the claim's release store publishes the job to the bodies
  if (!claim.claimed() || count > kIndexMask) {
    call(fn, 0, count);
    return;
  }
  const std::size_t base = claim.slot() << kSlotShift;
  try {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(base, base + count, grain == 0 ? 1 : grain),
                      [](const tbb::blocked_range<std::size_t>& range) {
                        const std::size_t slot = range.begin() >> kSlotShift, base = slot << kSlotShift;
                        const Job* j = slots[slot].load(std::memory_order_acquire);
                        const DoneMark mark(*j);
                        j->call(j->fn, range.begin() - base, range.end() - base);
                      });
  } catch (...) {
    // oneTBB has waited for the bodies that ran, inside libtbb.so: say so to TSan before the
    // caller's stack, which they read, is reused.
    (void)job.done.load(std::memory_order_acquire);
    throw;
  }
  (void)job.done.load(std::memory_order_acquire);
}

std::size_t parallelRangesSlotsInUse() {
  std::size_t used = 0;
  for (const auto& s : slots) used += s.load(std::memory_order_acquire) != nullptr;
  return used;
}

}  // namespace mrcr::detail
