// LnsSchedule: re-timing robot sequences through the TimingModel (LnsSchedule.hpp).
#include "engine/planners/LnsSchedule.hpp"

#include <algorithm>
#include <numeric>

#include "engine/model/InputError.hpp"

namespace mrcr {

LnsSequences LnsSchedule::sequences() const {
  LnsSequences out(tripOf.size());
  for (std::size_t r = 0; r < tripOf.size(); ++r)
    for (int i : tripOf[r]) out[r].push_back({trips[i].object, trips[i].exit});
  return out;
}

std::vector<Trip> LnsSchedule::materialize(const TimingModel& model) const {
  std::vector<Trip> out;
  out.reserve(trips.size());
  for (const TripPlan& tp : trips) out.push_back(model.materialize(tp));
  return out;
}

std::optional<LnsSchedule> retime(const TimingModel& model, const LnsSequences& sequences) {
  const int k = static_cast<int>(sequences.size());
  DecisionState state = model.initialState(k);
  LnsSchedule s;
  s.tripOf.resize(k);
  s.finish.assign(k, 0.0);
  std::size_t total = 0;
  for (const auto& seq : sequences) total += seq.size();
  s.trips.reserve(total);
  std::vector<int> next(k, 0);
  std::vector<int> order;
  while (s.trips.size() < total) {
    order.clear();
    for (int r = 0; r < k; ++r)
      if (next[r] < static_cast<int>(sequences[r].size())) order.push_back(r);
    // DecisionState::nextRobot's order: release, then exit, then index.
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      if (state.release[a] != state.release[b]) return state.release[a] < state.release[b];
      if (state.exitOf(a) != state.exitOf(b)) return state.exitOf(a) < state.exitOf(b);
      return a < b;
    });
    bool planned = false;
    for (int r : order) {
      const LnsVisit& v = sequences[r][next[r]];
      if (!state.unassigned.test(v.object)) return std::nullopt;  // an object visited twice
      auto tp = model.plan(state, r, v.object, v.exit);
      if (!tp && v.exit != kBestExit) tp = model.plan(state, r, v.object, kBestExit);
      if (!tp) continue;
      s.tripOf[r].push_back(static_cast<int>(s.trips.size()));
      model.apply(state, *tp);
      s.trips.push_back(std::move(*tp));
      ++next[r];
      planned = true;
      break;
    }
    if (!planned) return std::nullopt;
  }
  for (int r = 0; r < k; ++r)
    if (!s.tripOf[r].empty()) s.finish[r] = s.trips[s.tripOf[r].back()].drop_end;
  s.makespan = state.makespan;
  s.finishSum = std::accumulate(s.finish.begin(), s.finish.end(), 0.0);
  return s;
}

bool improves(const LnsSchedule& candidate, const LnsSchedule& incumbent) {
  const double tol = 1e-9 * std::max(1.0, incumbent.makespan);
  if (candidate.makespan < incumbent.makespan - tol) return true;
  return candidate.makespan <= incumbent.makespan && candidate.finishSum < incumbent.finishSum - tol;
}

LnsSequences sequencesOfTrips(const Instance& instance, int robots, const std::vector<Trip>& trips,
                              const std::string& source) {
  const int n = instance.size();
  std::vector<int> tripOfObject(n, -1);
  for (std::size_t t = 0; t < trips.size(); ++t) {
    const Trip& trip = trips[t];
    const std::string where = source + ": trips[" + std::to_string(t) + "]";
    if (trip.robot < 0 || trip.robot >= robots)
      throw InputError(where + ".robot: " + std::to_string(trip.robot) + " is not a robot of a plan for " +
                       std::to_string(robots));
    const int o = instance.indexOfId(trip.object);
    if (o < 0) throw InputError(where + ".object: no object with id " + std::to_string(trip.object));
    if (tripOfObject[o] >= 0)
      throw InputError(where + ".object: object " + std::to_string(trip.object) + " is removed twice");
    if (trip.exit < 0 || trip.exit >= instance.exitCount())
      throw InputError(where + ".exit: " + std::to_string(trip.exit) + " is not an exit of the instance");
    tripOfObject[o] = static_cast<int>(t);
  }
  for (int o = 0; o < n; ++o)
    if (tripOfObject[o] < 0)
      throw InputError(source + ": trips: object " + std::to_string(instance.objects[o].id) + " is never removed");
  const auto departure = [&](int t) { return trips[t].path.empty() ? trips[t].lift : trips[t].path.front().t; };
  std::vector<int> byDeparture(trips.size());
  std::iota(byDeparture.begin(), byDeparture.end(), 0);
  std::stable_sort(byDeparture.begin(), byDeparture.end(), [&](int a, int b) { return departure(a) < departure(b); });
  LnsSequences out(robots);
  for (int t : byDeparture) out[trips[t].robot].push_back({instance.indexOfId(trips[t].object), trips[t].exit});
  return out;
}

}  // namespace mrcr
