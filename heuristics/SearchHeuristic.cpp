#include "heuristics/SearchHeuristic.hpp"

#include <sstream>

#include "engine/model/InputError.hpp"
#include "heuristics/PartitionBound.hpp"

namespace mrcr {
namespace {
auto afterTrip(const TripTimeBounds& b) {
  return [&b](const DecisionState& s, int robot, int o, double dropEnd) {
    return b.remainingAfterTrip(s, robot, o, dropEnd);
  };
}
}  // namespace

const std::vector<HeuristicInfo>& heuristicRegistry() {
  static const std::vector<HeuristicInfo> registry = {
      {"bounds", "machine bounds when generated, exact two-robot partition when expanded",
       [](const TripTimeBounds& b) {
         return SearchHeuristic{[&b](const DecisionState& s) { return b.remaining(s); },
                                [p = PartitionBound(b)](const DecisionState& s, double f) { return p.atLeast(s, f); },
                                afterTrip(b)};
       }},
      {"machines", "parallel-machine, exit and last-drop bounds over minimal trip times, given release times",
       [](const TripTimeBounds& b) {
         return SearchHeuristic{[&b](const DecisionState& s) { return b.remaining(s); }, {}, afterTrip(b)};
       }},
      {"paper", "the paper's H(s): unfinished work plus remaining minimal travel, over k (Sec. IV-A)",
       [](const TripTimeBounds& b) {
         return SearchHeuristic{[&b](const DecisionState& s) { return b.paperHeuristic(s); }, {}, {}};
       }},
      {"blind", "the makespan so far (no estimate of the remaining work)",
       [](const TripTimeBounds&) {
         return SearchHeuristic{[](const DecisionState& s) { return s.makespan; }, {}, {}};
       }},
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
