// The independent validator (tools/validate, MODEL.md): accepts a hand-made valid plan and
// rejects hand-made broken plans, one broken rule each, naming that rule. Several exits and
// static obstacles: test_validator_exits.cpp; robot separation: test_validator_separation.cpp.
#include <catch2/catch.hpp>
#include <set>

#include "tests/support/PlanBuilders.hpp"
#include "tests/support/ViolationHelpers.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;
using mrcr::test::box;
using mrcr::test::makeTrip;
using test::kindsOf;
using test::lines;

namespace {

// Object A (id 10) stands in the way of B (id 20) behind it; C (id 30) is off to the side.
// Robot 0 takes A straight, then C; robot 1 takes B around A (with a wait) while A is still
// there. The exit has capacity 1 and robot 1's drop queues behind robot 0's second one.
struct Scenario {
  Instance in = test::smallInstance({box(10, {5, 3}, 1.0, 0.4), box(20, {5, 6}, 0.4, 0.4), box(30, {7, 1}, 0.4, 0.4)});
  Vec2 home = in.home(0);
  std::vector<Vec2> path_a{home, {5, 2.45}};
  std::vector<Vec2> return_a;  // empty: retrace path_a
  std::vector<Vec2> path_b{home, {4.0, 2.5}, {4.0, 3.5}, {5, 5.45}};
  std::map<int, double> waits_b{{2, 1.0}};
  double depart_b = 0;
  std::vector<Vec2> path_c{home, {6.45, 1.0}};
  std::vector<Vec2> return_c;  // empty: retrace path_c
  double depart_c_early = 0;   // robot 0 leaves for C this long before its drop of A ends

  Plan build() const {
    std::vector<Trip> trips;
    trips.push_back(makeTrip(in, 0, 10, path_a, 0.0, {}, return_a));
    trips.push_back(makeTrip(in, 1, 20, path_b, depart_b, waits_b));
    trips.push_back(makeTrip(in, 0, 30, path_c, trips[0].drop_end - depart_c_early, {}, return_c));
    test::queueDrops(trips, in.robot.drop_time);
    return test::makePlan(in, 2, std::move(trips));
  }
};

ValidationReport check(const Scenario& s, const Plan& p) { return validatePlan(s.in, p); }

}  // namespace

TEST_CASE("validator accepts a valid plan with a detour, a wait and a queued drop", "[validator]") {
  const Scenario s;
  const Plan p = s.build();
  // The queue is real: robot 1 is home before robot 0's drop of C ends and waits for it.
  REQUIRE(p.trips[1].drop_start > p.trips[1].ret.back().t + 1.0);
  REQUIRE(p.trips[1].drop_start == Approx(p.trips[2].drop_end));
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  CHECK(r.valid());
  CHECK(r.trips_checked);
  CHECK(r.makespan == Approx(p.trips[1].drop_end));
}

TEST_CASE("validator rejects a collision with a present object", "[validator]") {
  Scenario s;
  s.path_b = {s.home, {4.4, 2.5}, {4.4, 3.5}, {5, 5.45}};  // 0.1 from A's side
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::Collision});
  REQUIRE(r.violations.size() == 1);  // on the path only: A is gone before robot 1 returns
  const Violation& v = r.violations[0];
  CHECK(v.trip == 1);
  CHECK(v.robot == 1);
  CHECK(v.object == 20);
  CHECK(v.obstacle == 10);
  CHECK(v.measured == Approx(0.1));
  CHECK(v.limit == Approx(0.3));
  CHECK(v.time > 2.0);
  CHECK(v.time < 4.15);
}

TEST_CASE("validator lookahead: crossing an object's place is valid only after its lift", "[validator]") {
  Scenario s;
  s.path_b = {s.home, {5, 5.45}};  // straight through A, which robot 0 lifts at t = 4.15
  s.waits_b.clear();
  s.depart_b = 2.0;  // reaches A's inflated footprint (y = 2.5) at t = 4.2 > 4.15
  const Plan after = s.build();
  REQUIRE(after.trips[0].lift == Approx(4.15));
  INFO(lines(check(s, after)));
  CHECK(check(s, after).valid());

  s.depart_b = 0.0;  // enters A itself at t = 2.5, before its lift
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::Collision});
  CHECK(r.violations[0].obstacle == 10);
  CHECK(r.violations[0].measured == Approx(0.0));
  CHECK(r.violations[0].time == Approx(2.5));
}

TEST_CASE("validator rejects a segment faster than v", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[0].path[1].t = 1.0;  // 2.15 m in 1 s
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::TooFast});
  CHECK(r.violations[0].measured == Approx(2.15));
  CHECK(r.violations[0].trip == 0);
}

TEST_CASE("validator accepts a return by another way that keeps clear", "[validator]") {
  Scenario s;
  s.return_c = {s.path_c.back(), {5.8, 1.3}, s.home};
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  CHECK(r.valid());
}

TEST_CASE("validator rejects a return through an object still present", "[validator]") {
  Scenario s;
  s.waits_b = {{2, 3.0}};  // robot 1 lifts B at t = 10.6
  // Robot 0 carries A home by way of B's side, 0.15 from it at t = 9.15, before B's lift.
  s.return_a = {s.path_a.back(), {5.9, 2.45}, {5.9, 6.0}, {5.35, 6.0}, {5.9, 5.5}, s.home};
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::Collision});
  const Violation& v = r.violations[0];
  CHECK(v.trip == 0);
  CHECK(v.obstacle == 20);
  CHECK(v.measured == Approx(0.15));
  CHECK(v.time == Approx(9.15));
  CHECK_THAT(v.detail, Catch::Contains("on the return"));
}

TEST_CASE("validator rejects a return faster than v or outside the box", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[2].ret.back().t -= 1.0;  // 1.6 m in 0.6 s
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::TooFast});

  Scenario out;
  out.return_c = {out.path_c.back(), {6.0, 0.1}, out.home};
  const ValidationReport r = check(out, out.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::OutsideBox});
  CHECK_THAT(r.violations[0].detail, Catch::StartsWith("return waypoint 1"));
}

TEST_CASE("validator allows different waits on the return", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  Trip& b = p.trips[1];  // return of B waits 0.5 s at (4, 3.5); its drop is queued anyway
  b.ret = test::timed({b.grasp, {4.0, 3.5}, {4.0, 2.5}, s.home}, b.lift, 1.0, {{1, 0.5}});
  INFO(lines(check(s, p)));
  CHECK(check(s, p).valid());
}

TEST_CASE("validator rejects a pick shorter than pick_time", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[2].lift -= 0.5;
  for (Waypoint& w : p.trips[2].ret) w.t -= 0.5;
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::PickTooShort});
  CHECK(r.violations[0].measured == Approx(1.5));
  CHECK(r.violations[0].limit == Approx(2.0));
}

TEST_CASE("validator rejects a drop shorter than drop_time", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[1].drop_end -= 0.5;
  test::setMakespan(p);
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::DropTooShort});
  CHECK(r.violations[0].measured == Approx(1.5));
}

TEST_CASE("validator rejects a drop before arrival home", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[0].drop_start -= 1.0;
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::DropBeforeArrival});
}

TEST_CASE("validator rejects more robots dropping than the exit's capacity", "[validator]") {
  Scenario s;
  Plan p = s.build();
  Trip& b = p.trips[1];  // drop on arrival instead of queueing behind trip 2
  b.drop_start = b.ret.back().t;
  b.drop_end = b.drop_start + s.in.robot.drop_time;
  test::setMakespan(p);
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::ExitCapacity});
  CHECK(r.violations[0].trip == 1);
  CHECK(r.violations[0].measured == 2);
  CHECK(r.violations[0].time == Approx(b.drop_start));

  s.in.exits[0].capacity = 2;  // a wide exit takes both
  CHECK(check(s, p).valid());
}

TEST_CASE("validator treats drop intervals as half-open", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  REQUIRE(p.trips[1].drop_start == p.trips[2].drop_end);  // back to back: valid
  CHECK(check(s, p).valid());
  p.trips[1].drop_start -= 1e-6;  // overlapping by a microsecond: not
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::ExitCapacity});
}

TEST_CASE("validator rejects overlapping trips of one robot", "[validator]") {
  Scenario s;
  s.depart_c_early = 1.0;
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::TripOverlap});
  CHECK(r.violations[0].trip == 2);
  CHECK(r.violations[0].robot == 0);
}

TEST_CASE("validator rejects an object lifted twice", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips.push_back(makeTrip(s.in, 1, 10, s.path_a, p.trips[1].drop_end));
  test::setMakespan(p);
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::ObjectTwice});
  CHECK(r.violations[0].trip == 3);
  CHECK(r.violations[0].object == 10);
}

TEST_CASE("validator rejects an object never lifted", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips.pop_back();  // C stays
  test::queueDrops(p.trips, s.in.robot.drop_time);
  test::setMakespan(p);
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::ObjectNever});
  CHECK(r.violations[0].object == 30);
  CHECK(r.violations[0].trip == -1);

  p.status = PlanStatus::Timeout;  // the best plan so far of a timeout is a whole plan too
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::ObjectNever});
}

TEST_CASE("validator rejects an unknown object id", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[2].object = 99;
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::UnknownObject, ViolationKind::ObjectNever});
}

TEST_CASE("validator rejects a grasp out of reach", "[validator]") {
  Scenario s;
  s.path_c = {s.home, {6.35, 1.0}};  // 0.45 from C, reach is [0.3, 0.4]
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::GraspReach});
  CHECK(r.violations[0].measured == Approx(0.45));
  CHECK(r.violations[0].limit == Approx(0.4));
}

TEST_CASE("validator rejects a centre outside [r, W-r] x [r, H-r]", "[validator]") {
  Scenario s;
  s.path_c = {s.home, {5.5, 0.1}, {6.45, 1.0}};
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::OutsideBox});
  CHECK(r.violations[0].measured == Approx(0.2));
}

TEST_CASE("validator rejects a path not starting at home", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[0].path[0].p = Vec2(5, 0.5);
  p.trips[0].ret.back().p = Vec2(5, 0.5);
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::PathStart, ViolationKind::ReturnEnd});
  CHECK(r.violations[0].measured == Approx(0.2));
}

TEST_CASE("validator rejects a path that does not end at the grasp", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[0].grasp = Vec2(5, 2.42);
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::PathEnd, ViolationKind::ReturnStart});
}

TEST_CASE("validator rejects a wrong makespan", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.makespan += 1.0;
  const ValidationReport r = check(s, p);
  REQUIRE(kindsOf(r) == std::set{ViolationKind::Makespan});
  CHECK(r.violations[0].limit == Approx(p.makespan - 1.0));
}

TEST_CASE("validator rejects waypoint times that go back", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.trips[1].path[3].t = p.trips[1].path[2].t - 0.5;  // the wait ends before it begins
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::TimeOrder});
}

TEST_CASE("validator rejects a negative departure and a robot index out of range", "[validator]") {
  Scenario s;
  s.depart_b = -1.0;
  CHECK(kindsOf(check(s, s.build())) == std::set{ViolationKind::NegativeTime});

  Plan p = Scenario{}.build();
  p.trips[1].robot = 2;
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::RobotIndex});
}

TEST_CASE("validator checks the header and the claimed bounds", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.instance = "other";
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::InstanceName});

  p = s.build();
  p.lower_bound = p.makespan + 1;
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::LowerBound});
  p.lower_bound = 0;
  p.single_robot_optimum = 2 * p.makespan + 1;  // T1 / k above a valid makespan
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::LowerBound});
}

TEST_CASE("validator holds only retracing one-exit plans to T1 / k", "[validator]") {
  // MODEL.md "Reachable": T1 / k bounds plans whose returns retrace; one that does not may beat
  // it, so the same claimed T1 is no violation there.
  Scenario s;
  s.return_c = {s.path_c.back(), {5.8, 1.3}, s.home};
  Plan p = s.build();
  p.single_robot_optimum = 2 * p.makespan + 1;
  CHECK(check(s, p).valid());
  p.lower_bound = p.makespan + 1;  // lower_bound must hold for every plan
  CHECK(kindsOf(check(s, p)) == std::set{ViolationKind::LowerBound});
}

TEST_CASE("validator rejects trips in a plan whose status says there is none", "[validator]") {
  const Scenario s;
  for (PlanStatus status : {PlanStatus::Infeasible, PlanStatus::OutOfMemory}) {
    Plan p = s.build();
    p.status = status;
    const ValidationReport r = check(s, p);
    INFO(lines(r));
    REQUIRE(kindsOf(r) == std::set{ViolationKind::StatusCarriesTrips});
    CHECK(r.violations[0].measured == 3);
    CHECK_FALSE(r.trips_checked);
    p.trips.clear();
    CHECK(check(s, p).valid());
  }
}

TEST_CASE("validator checks no trips of infeasible plans or timeouts without trips", "[validator]") {
  const Scenario s;
  Plan p = s.build();
  p.status = PlanStatus::Infeasible;
  p.trips.clear();
  ValidationReport r = check(s, p);
  CHECK(r.valid());
  CHECK_FALSE(r.trips_checked);

  p.status = PlanStatus::Timeout;
  r = check(s, p);
  CHECK(r.valid());
  CHECK_FALSE(r.trips_checked);

  p.status = PlanStatus::Solved;  // a solved plan must remove every object
  p.makespan = 0;
  r = check(s, p);
  CHECK(kindsOf(r) == std::set{ViolationKind::ObjectNever});
  CHECK(r.violations.size() == 3);
}

TEST_CASE("validator checks a 200-trip plan and finds a box on its corridor", "[validator]") {
  const Instance in = test::gridInstance();
  const Plan p = test::gridPlan(in, 4);
  REQUIRE(p.trips.size() == 200);
  const ValidationReport r = validatePlan(in, p);
  INFO(lines(r));
  REQUIRE(r.valid());
  // A box nobody lifts on the corridor along the south wall blocks the trips to columns 0 and 1.
  Instance blocked = in;
  blocked.objects.push_back(box(999, {2.0, 0.5}, 0.2, 0.2));
  const ValidationReport b = validatePlan(blocked, p);
  CHECK(kindsOf(b) == std::set{ViolationKind::Collision, ViolationKind::ObjectNever});
  for (const Violation& v : b.violations)
    if (v.kind == ViolationKind::Collision) CHECK(v.obstacle == 999);
}
