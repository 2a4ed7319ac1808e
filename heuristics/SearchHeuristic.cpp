#include "heuristics/SearchHeuristic.hpp"

#include <sstream>

#include "engine/model/InputError.hpp"

namespace mrcr {

const std::vector<HeuristicInfo>& heuristicRegistry() {
  static const std::vector<HeuristicInfo> registry = {
      {"bounds", "parallel-machine and exit bounds over minimal trip times, given release times",
       [](const TripTimeBounds& b) -> SearchHeuristic { return [&b](const DecisionState& s) { return b.remaining(s); }; }},
      {"paper", "the paper's H(s): remaining minimal travel over k v (Sec. IV-A)",
       [](const TripTimeBounds& b) -> SearchHeuristic { return [&b](const DecisionState& s) { return b.paperHeuristic(s); }; }},
      {"blind", "the makespan so far (no estimate of the remaining work)",
       [](const TripTimeBounds&) -> SearchHeuristic { return [](const DecisionState& s) { return s.makespan; }; }},
  };
  return registry;
}

SearchHeuristic makeHeuristic(const std::string& name, const TripTimeBounds& bounds) {
  std::ostringstream known;
  for (const auto& h : heuristicRegistry()) {
    if (h.name == name) return h.make(bounds);
    known << (known.tellp() > 0 ? ", " : "") << h.name;
  }
  throw InputError("heuristic: unknown heuristic '" + name + "' (known: " + known.str() + ")");
}

}  // namespace mrcr
