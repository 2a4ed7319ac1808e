#include "engine/plan/Plan.hpp"

#include "engine/model/InputError.hpp"

namespace mrcr {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::Infeasible: return "infeasible";
    case PlanStatus::OutOfMemory: return "out_of_memory";
  }
  return "solved";
}

PlanStatus planStatusFromString(const std::string& s) {
  if (s == "solved") return PlanStatus::Solved;
  if (s == "timeout") return PlanStatus::Timeout;
  if (s == "infeasible") return PlanStatus::Infeasible;
  if (s == "out_of_memory") return PlanStatus::OutOfMemory;
  throw InputError("unknown plan status '" + s + "'");
}

}  // namespace mrcr
