#include "engine/timing/TimingModel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>

#include "engine/geometry/RoundedRect.hpp"

namespace mrcr {
namespace {

// Drops are separated by this many seconds so that two robots never drop at the same instant
// under any reading of interval ends (a closed-interval checker included).
constexpr double kDropGap = 1e-6;
// A lookahead wait stops this far (m) before the footprint of the object it waits for, and a
// wait closer than this to a path vertex happens at the vertex: waypoints are never so close
// that a checker's recomputed speed suffers from rounding.
constexpr double kWaitSetback = 1e-4;

}  // namespace

namespace {
std::atomic<std::uint64_t> nextModelSerial{1};
}  // namespace

TimingModel::TimingModel(MotionCostCache& motion, bool lookahead, SeparationBooking* separation)
    : instance_(motion.instance()),
      motion_(motion),
      lookahead_(lookahead),
      separation_(separation),
      serial_(nextModelSerial.fetch_add(1, std::memory_order_relaxed)) {}

TimingModel::TimingModel(MotionCostCache& motion, bool lookahead, FixedTrips fixed)
    : instance_(motion.instance()),
      motion_(motion),
      lookahead_(lookahead),
      separation_(nullptr),
      fixed_(std::move(fixed)),
      hasFixed_(true),
      serial_(nextModelSerial.fetch_add(1, std::memory_order_relaxed)) {}

ObjectSet TimingModel::fixedObstacles(const DecisionState& state, double t0) const {
  ObjectSet s = fixed_.standing;
  for (const auto& p : state.pending)
    if (p.lift > t0 && !liftKnown(p.object, t0)) s.set(p.object);
  return s;
}

double TimingModel::earliestDropStart(const DecisionState& state, double t, int exit) const {
  const int capacity = instance_.exits.at(exit).capacity;
  const double d = instance_.robot.drop_time;
  // No booking of this exit occupies it at or after t (the common case: a drop that follows the
  // exit's last one): the drop starts at t, as the search below would find, without its buffer.
  bool busyAfter = false;
  for (const auto& b : state.drops) busyAfter = busyAfter || (b.exit == exit && b.end + kDropGap > t);
  if (!busyAfter) return t;
  // Reused across calls: this runs for every trip every planner times (A*: every successor).
  thread_local std::vector<double> candidates;
  candidates.assign(1, t);
  for (const auto& b : state.drops)
    if (b.exit == exit && b.end + kDropGap > t) candidates.push_back(b.end + kDropGap);
  std::sort(candidates.begin(), candidates.end());
  for (double s : candidates) {
    // Occupancy of a drop is [start, end + gap); count the most bookings active at once inside
    // the new drop's occupancy (the maximum is reached at its start or at a booking's start).
    auto activeAt = [&](double x) {
      int n = 0;
      for (const auto& b : state.drops) n += (b.exit == exit && b.start <= x && x < b.end + kDropGap);
      return n;
    };
    int most = activeAt(s);
    for (const auto& b : state.drops)
      if (b.exit == exit && b.start > s && b.start < s + d + kDropGap) most = std::max(most, activeAt(b.start));
    if (most < capacity) return s;
  }
  return candidates.back();  // unreachable: after the last booking the exit is free
}

double TimingModel::waitArc(const MotionResult& m, int object) const {
  // Memoised per thread: a search plans the same approach past the same pending object for many
  // states (A* spent a twentieth of its time per expansion here). The key holds this model's
  // serial, unique in the process, so an entry of a model gone (whose cache may have reused the
  // address of `m`) never answers; the answer depends on nothing but the path and the object.
  struct Entry {
    std::uint64_t model = 0;  // 0: empty
    const MotionResult* motion = nullptr;
    int object = -1;
    double arc = 0;
  };
  constexpr std::size_t kSlots = std::size_t{1} << 12;
  thread_local std::vector<Entry> memo(kSlots);
  const std::uint64_t key =
      (reinterpret_cast<std::uintptr_t>(&m) ^ static_cast<std::uint64_t>(object) << 48) * 0x9E3779B97F4A7C15ULL;
  Entry& e = memo[key >> 52];
  if (e.model == serial_ && e.motion == &m && e.object == object) return e.arc;
  double arc = std::numeric_limits<double>::quiet_NaN();
  const double footprint = instance_.robot.radius * (1 + 1e-6) + 1e-9;
  if (const auto entry = firstEntryArcLength(m.path, instance_.objects[object], footprint)) {
    // Arc lengths of the path's vertices, to place the wait just before the footprint.
    thread_local std::vector<double> vertexArc;
    vertexArc.assign(m.path.size(), 0.0);
    for (std::size_t i = 1; i < m.path.size(); ++i)
      vertexArc[i] = vertexArc[i - 1] + (m.path[i] - m.path[i - 1]).norm();
    arc = std::max(0.0, *entry - kWaitSetback);
    const auto it = std::upper_bound(vertexArc.begin(), vertexArc.end(), arc);
    const double before = *std::prev(it);
    if (arc - before < kWaitSetback) arc = before;
  }
  e = {serial_, &m, object, arc};
  return arc;
}

std::optional<TripPlan> TimingModel::planAt(const DecisionState& state, int robot, int object, double depart,
                                            const ObjectSet& obstacles, std::span<const PendingLift> crossed,
                                            int exit) const {
  return planOn(state, robot, object, depart, motion_.query(object, obstacles, state.exitOf(robot)), crossed, exit);
}

std::optional<TripPlan> TimingModel::planOn(const DecisionState& state, int robot, int object, double depart,
                                            const MotionResult& m, std::span<const PendingLift> crossed,
                                            int exit) const {
  const int from = state.exitOf(robot);
  if (!m.reachable) return std::nullopt;
  TripPlan tp;
  tp.robot = robot;
  tp.object = object;
  tp.from_exit = from;
  tp.depart = depart;
  tp.motion = &m;
  if (!crossed.empty()) {
    for (const auto& c : crossed) {
      const double arc = waitArc(m, c.object);
      if (std::isnan(arc)) continue;  // the path never comes near it: no wait
      tp.waits.push_back({arc, c.lift});
    }
    std::sort(tp.waits.begin(), tp.waits.end(), [](auto& a, auto& b) { return a.arc < b.arc; });
  }
  finishTiming(state, tp);
  if (instance_.exitCount() > 1 && !chooseReturn(state, tp, exit)) return std::nullopt;
  return tp;
}

void TimingModel::finishTiming(const DecisionState& state, TripPlan& tp) const {
  // The return retraces exactly the points materialize() will write (wait points included), so
  // the arrival home computed here is the one in the file, to the last bit. Most trips wait for
  // nothing: they walk the path itself, without the allocations of an OutboundGeometry (those
  // were a tenth of A*'s time per expansion).
  const double v = instance_.robot.max_speed;
  const auto& path = tp.motion->path;
  if (tp.waits.empty()) {
    // Over the path's measured legs: every reachable answer of the oracle has them.
    tp.arrive = walkLegsOut(tp.motion->legs, tp.depart, v);
    tp.lift = std::max(tp.lift, tp.arrive + instance_.robot.pick_time);
    finishReturn(state, tp, path, &tp.motion->legs);
  } else {
    const OutboundGeometry g = outboundGeometry(path, tp.waits);
    tp.arrive = walkOut(g, tp.depart, v, tp.waits, [](const Vec2&, double) {});
    tp.lift = std::max(tp.lift, tp.arrive + instance_.robot.pick_time);
    finishReturn(state, tp, g.points, nullptr);
  }
}

void TimingModel::finishReturn(const DecisionState& state, TripPlan& tp, const std::vector<Vec2>& outbound,
                               const std::vector<double>* legs) const {
  const double v = instance_.robot.max_speed;
  if (tp.back) {
    tp.home = walkForward(tp.back->path, tp.lift, v, [](const Vec2&, double) {});
  } else {
    if (instance_.exitCount() > 1) return;  // not chosen yet: chooseReturn() times it
    tp.home = legs ? walkLegsBack(*legs, tp.lift, v) : walkBack(outbound, tp.lift, v, [](const Vec2&, double) {});
  }
  tp.drop_start = earliestDropStart(state, tp.home, tp.exit);
  tp.drop_end = tp.drop_start + instance_.robot.drop_time;
}

bool TimingModel::chooseReturn(const DecisionState& state, TripPlan& tp, int exit) const {
  // Free space after the lift: the objects this state knows to stand then, the lifted one gone.
  // Objects only disappear, so a return free at the lift stays free to the end.
  ObjectSet after = state.presentAt(tp.lift);
  if (hasFixed_) after |= fixedObstacles(state, state.release[tp.robot]);
  after.reset(tp.object);
  const double v = instance_.robot.max_speed;
  const double drop = instance_.robot.drop_time;
  // A return is at least the straight line to its home, and the earliest drop start never
  // decreases with the arrival: so each exit has a lower bound on its drop end, and exits are
  // tried by that bound, the return search (the costly part) skipped once the bound cannot win.
  // The choice is the one trying every exit would make.
  thread_local std::vector<std::pair<double, int>> order;
  order.clear();
  for (int e = exit == kBestExit ? 0 : exit; e <= (exit == kBestExit ? instance_.exitCount() - 1 : exit); ++e)
    order.emplace_back(earliestDropStart(state, tp.lift + (instance_.home(e) - tp.motion->grasp).norm() / v, e) + drop,
                       e);
  std::sort(order.begin(), order.end());
  bool found = false;
  for (const auto& [bound, e] : order) {
    if (found && (bound > tp.drop_end || (bound == tp.drop_end && e > tp.exit))) break;
    const MotionResult& back = motion_.queryReturn(*tp.motion, tp.object, after, e);
    if (!back.reachable) continue;
    const double home = walkForward(back.path, tp.lift, v, [](const Vec2&, double) {});
    const double start = earliestDropStart(state, home, e);
    const double end = start + drop;
    if (found && (end > tp.drop_end || (end == tp.drop_end && e > tp.exit))) continue;  // ties: the lower exit
    found = true;
    tp.exit = e;
    tp.back = &back;
    tp.home = home;
    tp.drop_start = start;
    tp.drop_end = end;
  }
  return found;
}

void TimingModel::separate(const DecisionState& state, TripPlan& tp) const {
  const SeparatedTiming timing =
      separation_->retime(tp.motion->path, tp.waits, tp.depart, tp.back ? &tp.back->path : nullptr);
  tp.depart = timing.depart;
  tp.waits = timing.waits;
  tp.lift = timing.lift;
  finishTiming(state, tp);
}

std::optional<TripPlan> TimingModel::plan(const DecisionState& state, int robot, int object, int exit) const {
  if (instance_.exitCount() == 1 && exit > 0) return std::nullopt;
  const double t0 = state.release[robot];
  // Assigned objects not yet lifted at departure. Reused across calls (A* plans every successor);
  // nothing below plan() waits on TBB, so no other task can run on this thread and reuse it.
  thread_local std::vector<PendingLift> standing;
  standing.clear();
  for (const auto& p : state.pending)
    if (p.lift > t0 && (!hasFixed_ || liftKnown(p.object, t0))) standing.push_back(p);
  const ObjectSet fixed = hasFixed_ ? fixedObstacles(state, t0) : ObjectSet{};
  std::sort(standing.begin(), standing.end(), [](auto& a, auto& b) { return a.lift < b.lift; });

  if (!lookahead_) {
    // Depart at the first instant the object is reachable among the objects standing then.
    for (std::size_t i = 0; i <= standing.size(); ++i) {
      const double t = i == 0 ? t0 : standing[i - 1].lift;
      if (auto tp = planAt(state, robot, object, t, state.presentAt(t) | fixed, {}, exit)) {
        if (separation_) separate(state, *tp);
        return tp;
      }
    }
    return std::nullopt;
  }
  // Lookahead: cross the places of the first i pending lifts (waiting for them), avoid the rest.
  std::optional<TripPlan> best;
  const MotionResult* previous = nullptr;
  for (std::size_t i = 0; i <= standing.size(); ++i) {
    ObjectSet obstacles = state.unassigned | fixed;
    for (std::size_t j = i; j < standing.size(); ++j) obstacles.set(standing[j].object);
    const MotionResult& m = motion_.query(object, obstacles, state.exitOf(robot));
    // The same approach as the option before, and it never comes near the object this one also
    // crosses: the same waits, so the same trip to the last bit, which cannot be strictly
    // earlier (an unreachable one is nothing either way). Its timing is skipped.
    if (&m == previous && (!m.reachable || std::isnan(waitArc(m, standing[i - 1].object)))) continue;
    previous = &m;
    // No trip along m ends before t0 + (|m| + its return) / v + pick + drop (waits and the exit
    // only add; each leg's walk rounds up), its return being m retraced with one exit (with
    // several it may end at another home: counted as 0). An option whose bound is not below the
    // best one's drop end cannot be chosen, so it is not timed. The bound is shaved by a relative
    // 1e-12 because m.length sums the legs in another order than the walks (a rounding).
    if (best && m.reachable) {
      const double legs = instance_.exitCount() == 1 ? 2 * m.length : m.length;
      const double floor =
          t0 + (legs / instance_.robot.max_speed) * (1 - 1e-12) + instance_.robot.pick_time + instance_.robot.drop_time;
      if (floor >= best->drop_end) continue;
    }
    auto tp = planOn(state, robot, object, t0, m, std::span(standing).first(i), exit);
    if (tp && (!best || tp->drop_end < best->drop_end)) best = std::move(tp);
  }
  // The separated trip keeps the path of the best unseparated choice; only its timing changes.
  if (best && separation_) separate(state, *best);
  return best;
}

namespace {
// Sorts a short vector in place by `before`, stably: a state holds a few pending lifts and drops,
// and std::sort's call and set-up cost more than the sort (it sorts them the same way: below 16
// elements it is an insertion sort too).
template <class T, class Before>
void insertionSort(std::vector<T>& v, Before before) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    T x = v[i];
    std::size_t j = i;
    for (; j > 0 && before(x, v[j - 1]); --j) v[j] = v[j - 1];
    v[j] = x;
  }
}

void prune(DecisionState& s) {
  const double t = s.earliestRelease();
  std::erase_if(s.pending, [t](const PendingLift& p) { return p.lift <= t; });
  std::erase_if(s.drops, [t](const DropBooking& b) { return b.end + kDropGap <= t; });
  insertionSort(s.pending, [](const PendingLift& a, const PendingLift& b) { return a.object < b.object; });
  insertionSort(s.drops, [](const DropBooking& a, const DropBooking& b) { return a.start < b.start; });
}
}  // namespace

void TimingModel::apply(DecisionState& state, const TripPlan& trip) const {
  state.release[trip.robot] = trip.drop_end;
  state.unassigned.reset(trip.object);
  state.pending.push_back({trip.object, trip.lift});
  state.drops.push_back({trip.drop_start, trip.drop_end, trip.exit});
  if (!state.at_exit.empty()) state.at_exit[trip.robot] = trip.exit;
  state.makespan = std::max(state.makespan, trip.drop_end);
  prune(state);
  if (separation_) separation_->book(materialize(trip));
}

bool TimingModel::idleUntilNextLift(DecisionState& state, int robot) const {
  const double t0 = state.release[robot];
  double next = INFINITY;
  for (const auto& p : state.pending)
    if (p.lift > t0) next = std::min(next, p.lift);
  if (!std::isfinite(next)) return false;
  state.release[robot] = next;
  prune(state);
  return true;
}

Trip TimingModel::materialize(const TripPlan& tp) const {
  const double v = instance_.robot.max_speed;
  Trip trip;
  trip.robot = tp.robot;
  trip.object = instance_.objects[tp.object].id;
  trip.exit = tp.exit;
  trip.grasp = tp.motion->grasp;
  const OutboundGeometry g = outboundGeometry(tp.motion->path, tp.waits);
  walkOut(g, tp.depart, v, tp.waits, [&](const Vec2& p, double t) { trip.path.push_back({p, t}); });
  trip.lift = tp.lift;
  const auto emit = [&](const Vec2& p, double t) { trip.ret.push_back({p, t}); };
  if (tp.back)
    walkForward(tp.back->path, tp.lift, v, emit);
  else
    walkBack(g.points, tp.lift, v, emit);
  trip.drop_start = tp.drop_start;
  trip.drop_end = tp.drop_end;
  return trip;
}

std::optional<Schedule> replay(const TimingModel& model, int robots, const std::vector<Assignment>& order) {
  DecisionState state = model.initialState(robots);
  Schedule schedule;
  for (const auto& a : order) {
    const auto tp = model.plan(state, a.robot, a.object, a.exit);
    if (!tp) return std::nullopt;
    schedule.trips.push_back(model.materialize(*tp));
    model.apply(state, *tp);
  }
  schedule.makespan = state.makespan;
  return schedule;
}

}  // namespace mrcr
