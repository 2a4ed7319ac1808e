// The subset DP's memory check before it allocates (SubsetDp.hpp; paper Sec. IV-B: the table of
// every subset is what limits the DP): the bound on its table and the memory the machine has.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "engine/planners/SubPlanFront.hpp"
#include "engine/planners/SubsetDp.hpp"
#include "engine/planners/SubsetDpLayer.hpp"
#include "engine/planners/SubsetDpMemory.hpp"
#include "engine/planners/SubsetNumbering.hpp"

namespace mrcr {

double subsetDpMemoryNeedBytes(int n, int robots, int exitCapacity, int frontCap) {
  if (n > kMaxSubsetDpObjects) return std::numeric_limits<double>::infinity();
  const SubsetNumbering numbering(n);
  const double subsets = std::ldexp(1.0, n);
  const double chunks = std::ceil(SubsetDpLayer::chunkBound(subsets, n));
  const double back = frontCap > 1 ? sizeof(SubPlanBack) : SubsetDpLayer::denseBackBytes(robots);
  double bytes = subsets * back + subsets / 8 + chunks * sizeof(SubsetDpLayer::Chunk) +
                 (n + 1) * (sizeof(SubsetDpLayer) + sizeof(std::uint64_t));
  if (frontCap > 1) bytes += (subsets + chunks) * sizeof(std::uint32_t);
  double widest = 0;  // two live layers of release vectors
  for (int m = 0; m <= n; ++m)
    widest = std::max(widest, double(numbering.layerSize(m)) + (m > 0 ? double(numbering.layerSize(m - 1)) : 0.0));
  const int stride = SubPlanModel(robots, exitCapacity, 1, 0, 0).stride();
  return bytes + widest * stride * sizeof(SubPlanTime);
}

std::string gibText(double bytes) {
  std::ostringstream s;
  s.precision(3);
  s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}

std::string subsetDpRefusal(int n, double need, const Termination& term) {
  if (n > kMaxSubsetDpObjects)
    return "subset DP: " + std::to_string(n) + " objects is more than it can index (at most " +
           std::to_string(kMaxSubsetDpObjects) + ")";
  const double budget = term.limits().memory_mb * 1024.0 * 1024.0;
  if (!term.memoryAllows(static_cast<std::size_t>(need)))
    return "subset DP: needs " + gibText(need) + " for " + std::to_string(n) + " objects, over the memory budget of " +
           gibText(budget);
  if (const double avail = double(machineAvailableMemory()); avail > 0 && need > avail)
    return "subset DP: needs " + gibText(need) + " for " + std::to_string(n) +
           " objects, more than the machine has available (" + gibText(avail) + ")";
  return {};
}

std::size_t subsetDpMemoryNeed(int objects, int robots, int exitCapacity, int frontCap) {
  const double need = subsetDpMemoryNeedBytes(objects, robots, exitCapacity, frontCap);
  return need < 1.8e19 ? static_cast<std::size_t>(need) : std::numeric_limits<std::size_t>::max();
}

std::size_t machineAvailableMemory() {
  std::size_t avail = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    std::size_t kb = 0;
    meminfo >> kb;
    if (key == "MemAvailable:") {
      avail = kb * 1024;
      break;
    }
    meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  // A cgroup (v2) limit, when there is one, caps what this process may use.
  std::ifstream maxFile("/sys/fs/cgroup/memory.max"), curFile("/sys/fs/cgroup/memory.current");
  std::string max;
  std::size_t current = 0;
  if (maxFile >> max && max != "max" && curFile >> current) {
    const std::size_t limit = std::stoull(max);
    const std::size_t left = limit > current ? limit - current : 0;
    avail = avail ? std::min(avail, left) : left;
  }
  return avail;
}

}  // namespace mrcr
