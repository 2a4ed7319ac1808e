// PlannerStats: the one JSON writer of every planner's statistics (a plan's `stats`, MODEL.md
// "Plan file"; sweeps and reports read them by name). A planner's statistics are a typed struct
// that lists its fields once, with the names they have in the plan file:
//   struct GreedyStats {
//     std::uint64_t trips_evaluated = 0;
//     template <class F> void fields(F&& f) const { f("trips_evaluated", trips_evaluated); }
//   };
// statsJson writes each field under its name. An empty std::optional is left out: a field only
// some runs have (astar's best_makespan after out_of_memory) is absent, not null.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>

namespace mrcr {

namespace stats_detail {
template <class T>
void put(nlohmann::json& j, const char* name, const T& value) {
  j[name] = value;
}
template <class T>
void put(nlohmann::json& j, const char* name, const std::optional<T>& value) {
  if (value) j[name] = *value;
}
}  // namespace stats_detail

template <class Stats>
nlohmann::json statsJson(const Stats& stats) {
  nlohmann::json j = nlohmann::json::object();
  stats.fields([&](const char* name, const auto& value) { stats_detail::put(j, name, value); });
  return j;
}

}  // namespace mrcr
