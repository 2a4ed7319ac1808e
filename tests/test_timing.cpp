// The timing model (MODEL.md "A trip", "Lookahead"): trip times, the exit queue, lookahead waits.
#include <catch2/catch.hpp>

#include "engine/timing/TimingModel.hpp"
#include "engine/timing/TripWalk.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/Rooms.hpp"

using namespace mrcr;

TEST_CASE("a straight trip: depart, drive at top speed, pick, retrace, drop", "[timing]") {
  Instance in = test::emptyRoom();
  test::addBox(in, 5.0, 4.0, 0.4, 0.2);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  DecisionState s = DecisionState::initial(1, 1);
  const auto tp = model.plan(s, 0, 0);
  REQUIRE(tp);
  const double d = tp->motion->length;
  CHECK(d == Approx(4.0 - 0.1 - 0.4 - 0.3).margin(0.02));  // home (5, 0.3) to the band below the box
  CHECK(tp->depart == 0);
  CHECK(tp->arrive == Approx(d).epsilon(1e-8));
  CHECK(tp->lift == Approx(d + 5).epsilon(1e-8));
  CHECK(tp->home == Approx(2 * d + 5).epsilon(1e-8));
  CHECK(tp->drop_start == tp->home);
  CHECK(tp->drop_end == Approx(2 * d + 10).epsilon(1e-8));
  const Trip trip = model.materialize(*tp);
  REQUIRE(trip.path.size() >= 2);
  CHECK(trip.path.front().t == 0);
  CHECK(trip.path.back().t == tp->arrive);
  CHECK(trip.ret.front().t == tp->lift);
  CHECK(trip.ret.back().t == tp->home);
  CHECK((trip.ret.back().p - in.home()).norm() < 1e-12);
  model.apply(s, *tp);
  CHECK(s.done());
  CHECK(s.makespan == tp->drop_end);
}

TEST_CASE("an exit of capacity 1 queues the second drop", "[timing]") {
  Instance in = test::emptyRoom();
  test::addBox(in, 3.0, 3.0, 0.4, 0.2);
  test::addBox(in, 7.0, 3.0, 0.4, 0.2);  // mirror image: both trips take equally long
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  DecisionState s = DecisionState::initial(2, 2);
  const auto a = model.plan(s, 0, 0);
  REQUIRE(a);
  model.apply(s, *a);
  const auto b = model.plan(s, 1, 1);
  REQUIRE(b);
  CHECK(b->home == Approx(a->home).epsilon(1e-9));
  CHECK(b->drop_start >= a->drop_end);
  CHECK(b->drop_start == Approx(a->drop_end).margin(1e-5));

  in.exits[0].capacity = 2;
  MotionOracle wideOracle(in);
  MotionCostCache wideCache(wideOracle);
  const TimingModel wide(wideCache, true);
  DecisionState w = DecisionState::initial(2, 2);
  wide.apply(w, *wide.plan(w, 0, 0));
  CHECK(wide.plan(w, 1, 1)->drop_start == Approx(a->drop_start).epsilon(1e-9));
}

TEST_CASE("lookahead: a robot heads for the pocket's prize and waits for the plug's lift", "[timing]") {
  const Instance in = test::pocketRoom();
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  constexpr int prize = 3, plug = 4;
  REQUIRE_FALSE(cache.query(prize, ObjectSet::firstN(in.size())).reachable);

  const TimingModel on(cache, true);
  DecisionState s = DecisionState::initial(2, in.size());
  const auto plugTrip = on.plan(s, 0, plug);
  REQUIRE(plugTrip);
  on.apply(s, *plugTrip);
  const auto prizeTrip = on.plan(s, 1, prize);
  REQUIRE(prizeTrip);
  CHECK(prizeTrip->depart == 0);
  REQUIRE(prizeTrip->waits.size() == 1);
  CHECK(prizeTrip->waits[0].until == plugTrip->lift);
  CHECK(prizeTrip->arrive > plugTrip->lift);
  // The robot waits outside the plug's footprint: clearance >= r at the wait point.
  const Trip trip = on.materialize(*prizeTrip);
  for (const auto& w : trip.path)
    if (w.t <= plugTrip->lift) CHECK(in.objects[plug].distanceTo(w.p) >= in.robot.radius);

  // Without lookahead the robot may only leave once the plug is gone.
  const TimingModel off(cache, false);
  DecisionState s2 = DecisionState::initial(2, in.size());
  off.apply(s2, *off.plan(s2, 0, plug));
  const auto late = off.plan(s2, 1, prize);
  REQUIRE(late);
  CHECK(late->depart == plugTrip->lift);
  CHECK(late->waits.empty());
  CHECK(late->drop_end >= prizeTrip->drop_end);
}

TEST_CASE("walks over a path's measured legs time it exactly as walks over its points", "[timing]") {
  // TimingModel times trips over MotionResult::legs; materialize() writes the points' walk.
  const Instance in = generateInstance({LayoutKind::Scattered, 12, 3, ExitWidth::Narrow}).instance;
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const double v = in.robot.max_speed;
  int walked = 0;
  for (int o = 0; o < in.size(); ++o) {
    const MotionResult& m = cache.query(o, ObjectSet::firstN(in.size()));
    if (!m.reachable) continue;
    REQUIRE(m.legs.size() + 1 == m.path.size());
    for (const double t : {0.0, 3.25, 187.123456789}) {
      CHECK(walkLegsOut(m.legs, t, v) == walkOut(outboundGeometry(m.path, {}), t, v, {}, [](const Vec2&, double) {}));
      CHECK(walkLegsBack(m.legs, t, v) == walkBack(m.path, t, v, [](const Vec2&, double) {}));
    }
    ++walked;
  }
  CHECK(walked > 0);
}
