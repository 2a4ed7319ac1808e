// The subset DP's memory checks (SubsetDpMemory.cpp; paper Sec. IV-B: the table of every
// subset is what limits the DP), as SubsetDp.cpp uses them.
#pragma once
#include <string>

#include "engine/model/Termination.hpp"

namespace mrcr {

// subsetDpMemoryNeed in bytes unrounded, +infinity beyond kMaxSubsetDpObjects (for messages).
double subsetDpMemoryNeedBytes(int objects, int robots, int exitCapacity, int frontCap);

// "1.23 GiB".
std::string gibText(double bytes);

// Why the DP must not start on `objects` objects needing `need` bytes (too many to index, over
// the budget of `term`, more than the machine has available); empty when it may.
std::string subsetDpRefusal(int objects, double need, const Termination& term);

}  // namespace mrcr
