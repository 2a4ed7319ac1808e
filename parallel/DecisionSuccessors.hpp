// DecisionSuccessors: the model's decision epochs as a search graph (paper Sec. IV: the state
// tree every planner explores). At a state the robot with the earliest release
// (DecisionState::nextRobot) decides, so every plan greedy, crp-dp and A* build lies in this
// graph, built through the same TimingModel:
//  - lookahead on: it takes any unassigned object the timing model can plan (plan() already
//    considers crossing the places of pending lifts);
//  - lookahead off: it takes any unassigned object the timing model can plan, whether the trip
//    departs now or after a pending lift (crp-dp's plans do the latter), or it idles until the
//    next lift (greedy does when nothing is reachable now, crp-dp when its next object is not).
//    Offering all of these makes the graph contain every plan those planners can return.
// Several exits (MODEL.md "A trip"): a trip's return exit is part of the decision, so an action
// is object * E + return exit (with one exit, the object), and every (object, exit) the timing
// model can plan is a successor: the graph holds every plan of these decision epochs. A graph
// built with allExits = false (the lns planner's windows, on request) offers each object once,
// its trip returning to the exit where its drop ends earliest (TimingModel's kBestExit, the rule
// of greedy and mcts); the action still names that exit, so step() replays it.
// A state with no unassigned object is a goal; its makespan is exact.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/timing/TimingModel.hpp"

namespace mrcr {

class DecisionSuccessors {
 public:
  // The action "wait for the next lift" (lookahead off); every other action is an object index.
  static constexpr int kIdle = -1;

  explicit DecisionSuccessors(const TimingModel& model, bool allExits = true) : model_(model), allExits_(allExits) {}
  const TimingModel& model() const { return model_; }

  // Calls emit(action, child) for every successor of `s`. `child` is the caller's scratch state:
  // reusing it keeps the expansion loop free of allocations once its buffers have grown.
  template <class Emit>
  void expand(const DecisionState& s, DecisionState& child, Emit&& emit) const {
    expand(s, child, emit, [](const TripPlan&) { return true; });
  }
  // The same, but each planned trip is first shown to screen(trip), and the child of a trip it
  // rejects (returns false for) is neither built nor emitted.
  template <class Emit, class Screen>
  void expand(const DecisionState& s, DecisionState& child, Emit&& emit, Screen&& screen) const {
    const int robot = s.nextRobot();
    const int exits = model_.instance().exitCount();
    s.unassigned.forEach([&](int o) {
      if (exits == 1 || !allExits_) {
        const auto trip = model_.plan(s, robot, o);
        if (!trip || !screen(*trip)) return;
        child = s;
        model_.apply(child, *trip);
        emit(exits == 1 ? o : o * exits + trip->exit, static_cast<const DecisionState&>(child));
        return;
      }
      for (int e = 0; e < exits; ++e) {
        const auto trip = model_.plan(s, robot, o, e);
        if (!trip || !screen(*trip)) continue;
        child = s;
        model_.apply(child, *trip);
        emit(o * exits + e, static_cast<const DecisionState&>(child));
      }
    });
    if (!model_.lookahead()) {
      child = s;
      if (model_.idleUntilNextLift(child, robot)) emit(kIdle, static_cast<const DecisionState&>(child));
    }
  }

  // Applies `action` to `s` exactly as expand() does (plan recovery).
  struct Step {
    bool available = false;        // false: the action is not a successor of the state
    std::optional<TripPlan> trip;  // the committed trip (none for kIdle)
  };
  // The trips of `actions` applied one after another from `s`, which ends in the state they
  // reach; throws std::logic_error naming `who` if one is not a successor (a recorded plan that
  // does not replay is a bug of its recorder).
  std::vector<Trip> replay(DecisionState& s, const std::vector<int>& actions, const char* who) const {
    std::vector<Trip> trips;
    for (int a : actions) {
      const auto next = step(s, a);
      if (!next.available)
        throw std::logic_error(std::string(who) + ": a recorded decision is not available on replay");
      if (next.trip) trips.push_back(model_.materialize(*next.trip));
    }
    return trips;
  }

  Step step(DecisionState& s, int action) const {
    const int robot = s.nextRobot();
    Step out;
    if (action == kIdle) {
      out.available = !model_.lookahead() && model_.idleUntilNextLift(s, robot);
      return out;
    }
    const int exits = model_.instance().exitCount();
    if (action < 0 || action >= model_.instance().size() * exits || !s.unassigned.test(action / exits)) return out;
    out.trip = exits == 1 ? model_.plan(s, robot, action) : model_.plan(s, robot, action / exits, action % exits);
    out.available = out.trip.has_value();
    if (out.available) model_.apply(s, *out.trip);
    return out;
  }

 private:
  const TimingModel& model_;
  bool allExits_;
};

}  // namespace mrcr
