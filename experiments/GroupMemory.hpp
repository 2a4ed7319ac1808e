// Resident memory of whole process groups, read from /proc ("memory limit
// enforced on the whole group"). A planner that forks helpers is charged for all of them.
#pragma once
#include <sys/types.h>

#include <cstdint>
#include <map>
#include <set>

namespace mrcr::runner {

// For each group id in `groups`, the summed resident set size (bytes) of its live members.
// Groups with no live member are absent. One pass over /proc serves every group.
std::map<pid_t, std::int64_t> groupResidentBytes(const std::set<pid_t>& groups);

}  // namespace mrcr::runner
