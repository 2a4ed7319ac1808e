#include "engine/execution/ExitQueue.hpp"

#include <algorithm>

namespace mrcr {

ExitQueue::Slot ExitQueue::drop(double arrival, double drop_time) {
  auto slot = std::min_element(free_at_.begin(), free_at_.end());
  const double start = std::max(arrival, *slot);
  *slot = start + drop_time;
  return {start, *slot};
}

}  // namespace mrcr
