#include "engine/planners/SubsetDpMotion.hpp"

#include <limits>

namespace mrcr {

SubsetDpMotion::SubsetDpMotion(MotionCostCache& cache)
    : memos_([&cache] { return Memo(cache, cache.instance().size()); }) {}

double SubsetDpMotion::Memo::miss(int o, std::uint64_t present) {
  ++misses_;
  const MotionResult& m = cache_->query(o, ObjectSet::fromMask(present));
  const std::uint64_t care = m.care.low64();
  const double length = m.reachable ? m.length : std::numeric_limits<double>::infinity();
  perObject_[o].push_back({care, present & care, length});
  return length;
}

std::uint64_t SubsetDpMotion::answers() const {
  std::uint64_t total = 0;
  for (const auto& memo : memos_)
    for (const auto& list : memo.perObject_) total += list.size();
  return total;
}

}  // namespace mrcr
