// LnsWindowSolve: one window's sub-problem as an A* root, and its answer spliced back into the
// plan's sequences (LnsWindowSolve.hpp).
#include "engine/planners/LnsWindowSolve.hpp"

#include <algorithm>
#include <stdexcept>

#include "parallel/DecisionSuccessors.hpp"
#include "parallel/HdaStar.hpp"
#include "parallel/StateCodec.hpp"

namespace mrcr {
namespace {

// Seconds past the window's end H within which other trips' lifts and drops are kept in the
// sub-state (beyond it they cannot meet a sub-plan that ends before H). A full second covers the
// timing model's spacing of drops (microseconds) with room to spare.
constexpr double kHorizonMargin = 1.0;
// A sub-plan must end the window earlier by this relative amount to count: what re-timing
// rounds away is no improvement.
constexpr double kLeastGain = 1e-9;

enum class Role : char { Fixed, Window, After };

}  // namespace

LnsWindowSolver::LnsWindowSolver(MotionCostCache& motion, bool lookahead, const std::string& heuristic, bool allExits)
    : motion_(motion),
      lookahead_(lookahead),
      allExits_(allExits),
      bounds_(motion),
      heuristic_(makeHeuristic(heuristic, bounds_)) {}

LnsWindowResult LnsWindowSolver::solve(const LnsSchedule& schedule, const LnsWindow& window,
                                       const Termination& term) const {
  const Instance& in = motion_.instance();
  const int exits = in.exitCount();
  const int m = static_cast<int>(window.segments.size());
  LnsWindowResult result;

  // The root: the window's robots as they stand before their segments.
  DecisionState root;
  root.release.assign(m, 0.0);
  if (exits > 1) root.at_exit.assign(m, 0);
  std::vector<Role> role(schedule.trips.size(), Role::Fixed);
  double horizon = 0;
  result.whole = true;
  for (int i = 0; i < m; ++i) {
    const LnsSegment& seg = window.segments[i];
    const int r = seg.robot;
    if (seg.begin > 0) {
      const TripPlan& before = schedule.visit(r, seg.begin - 1);
      root.release[i] = before.drop_end;
      if (exits > 1) root.at_exit[i] = before.exit;
      result.whole = false;
    } else if (exits > 1) {
      root.at_exit[i] = in.startExit(r);
    }
    horizon = std::max(horizon, seg.end > seg.begin ? schedule.visit(r, seg.end - 1).drop_end : root.release[i]);
    const auto& trips = schedule.tripOf[r];
    for (int j = seg.begin; j < seg.end; ++j) {
      role[trips[j]] = Role::Window;
      root.unassigned.set(schedule.trips[trips[j]].object);
    }
    for (int j = seg.end; j < static_cast<int>(trips.size()); ++j) role[trips[j]] = Role::After;
    if (seg.end < static_cast<int>(trips.size())) result.whole = false;
  }
  result.whole = result.whole && m == schedule.robots();
  result.windowEnd = horizon;
  if (root.unassigned.empty()) return result;
  // A robot that gets no window trip ends at its release.
  root.makespan = *std::max_element(root.release.begin(), root.release.end());
  const double from = root.earliestRelease();
  const double reach = horizon + kHorizonMargin;

  FixedTrips fixed;
  fixed.knownFrom.assign(in.size(), 0.0);
  for (std::size_t t = 0; t < schedule.trips.size(); ++t) {
    const TripPlan& trip = schedule.trips[t];
    if (role[t] == Role::Window) continue;
    if (role[t] == Role::After || trip.lift > reach) {
      fixed.standing.set(trip.object);
      continue;
    }
    if (trip.lift > from) {
      root.pending.push_back({trip.object, trip.lift});
      fixed.knownFrom[trip.object] = trip.depart;
    }
    if (trip.drop_end + kHorizonMargin > from && trip.drop_start < reach)
      root.drops.push_back({trip.drop_start, trip.drop_end, trip.exit});
  }
  // The canonical order TimingModel::apply keeps (so that A*'s duplicate detection sees it).
  std::sort(root.pending.begin(), root.pending.end(), [](auto& a, auto& b) { return a.object < b.object; });
  std::sort(root.drops.begin(), root.drops.end(), [](auto& a, auto& b) { return a.start < b.start; });

  const TimingModel model(motion_, lookahead_, std::move(fixed));
  const DecisionSuccessors successors(model, allExits_);
  const StateCodec codec(m, in.size(), in.robot.drop_time, exits);
  SearchSettings settings;
  settings.threads = 1;
  settings.incumbent = horizon * (1 - kLeastGain);
  const SearchOutcome out = hdaStar(successors, codec, heuristic_, root, settings, term);
  result.exhausted = out.end == SearchOutcome::End::Exhausted;
  result.expanded = out.expanded;
  if (out.actions.empty()) return result;

  // The sub-plan's trips, replayed from the root as astar recovers its plan.
  std::vector<LnsRobotSequence> segments(m);
  DecisionState s = root;
  for (int a : out.actions) {
    const auto step = successors.step(s, a);
    if (!step.available) throw std::logic_error("lns: a recovered window decision is not available on replay");
    if (step.trip) segments[step.trip->robot].push_back({step.trip->object, step.trip->exit});
  }
  result.bestEnd = s.makespan;
  LnsSequences next = schedule.sequences();
  for (int i = 0; i < m; ++i) {
    const LnsSegment& seg = window.segments[i];
    auto& seq = next[seg.robot];
    seq.erase(seq.begin() + seg.begin, seq.begin() + seg.end);
    seq.insert(seq.begin() + seg.begin, segments[i].begin(), segments[i].end());
  }
  result.sequences = std::move(next);
  return result;
}

}  // namespace mrcr
