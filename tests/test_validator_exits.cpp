// The validator on the extended model (MODEL.md "Instance": several exits, static obstacles;
// "A trip" 1, 3, 4): robots start at exit i mod E, each trip departs from the exit the robot is
// at, returns to any exit by any clear way, and drops there within that exit's capacity. One
// valid hand-made plan, and one broken rule per test on top of it.
#include <catch2/catch.hpp>
#include <set>

#include "tests/support/PlanBuilders.hpp"
#include "tests/support/ViolationHelpers.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;
using test::box;
using test::kindsOf;
using test::lines;
using test::makeTrip;

namespace {

// A south exit (0, home S) and a north exit (1, home N); A, B, C in a row across the middle.
// Robot 0 starts at S, carries A straight on to N (through A's own place) and then takes C from
// N back to N; robot 1 starts at N and carries B to S. Both exits drop at once: capacity is per
// exit.
struct TwoExits {
  Instance in = [] {
    Instance i = test::smallInstance({box(1, {5, 5}, 0.4, 0.4), box(2, {2, 5}, 0.4, 0.4), box(3, {8, 5}, 0.4, 0.4)});
    i.exits.push_back(Exit{Side::North, 5.0, 1.0, 1});
    return i;
  }();
  Vec2 S = in.home(0), N = in.home(1);
  int robots = 2;
  int robot_b = 1;
  Vec2 start_c = N;
  std::vector<Vec2> return_c;  // empty: retrace
  int exit_b = 0;

  Plan build() const {
    std::vector<Trip> trips;
    trips.push_back(makeTrip(in, 0, 1, {S, {5, 4.45}}, 0.0, {}, {{5, 4.45}, N}, 1));
    const std::vector<Vec2> back_b = exit_b == 0 ? std::vector<Vec2>{{2, 5.55}, S} : std::vector<Vec2>{};
    trips.push_back(makeTrip(in, robot_b, 2, {N, {2, 5.55}}, 0.0, {}, back_b, exit_b));
    const Vec2 grasp_c = start_c == N ? Vec2(8, 5.55) : Vec2(8, 4.45);
    trips.push_back(makeTrip(in, 0, 3, {start_c, grasp_c}, trips[0].drop_end, {}, return_c, 1));
    return test::makePlan(in, robots, std::move(trips));
  }
};

ValidationReport check(const TwoExits& s, const Plan& p) { return validatePlan(s.in, p); }

}  // namespace

TEST_CASE("validator accepts trips between two exits, returning to either", "[validator]") {
  const TwoExits s;
  const Plan p = s.build();
  // The drops at the two exits overlap in time: each exit has its own capacity 1.
  REQUIRE(p.trips[1].drop_start < p.trips[0].drop_end);
  const ValidationReport r = check(s, p);
  INFO(lines(r));
  CHECK(r.valid());
}

TEST_CASE("validator: a robot's first trip departs from its start exit, robot mod E", "[validator]") {
  TwoExits s;
  s.robots = 3;
  s.robot_b = 2;  // robot 2 starts at exit 0, but trip 1 departs from N
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::PathStart});
  CHECK(r.violations[0].trip == 1);
  CHECK_THAT(r.violations[0].detail, Catch::Contains("of exit 0 where the robot is (its start exit"));
}

TEST_CASE("validator: a later trip departs from the exit of the robot's previous trip", "[validator]") {
  TwoExits s;
  s.start_c = s.S;  // robot 0 dropped A at exit 1 but leaves for C from exit 0
  s.return_c = {{8, 4.45}, s.N};
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::PathStart});
  CHECK(r.violations[0].trip == 2);
  CHECK_THAT(r.violations[0].detail, Catch::Contains("the exit of its trip 0"));
}

TEST_CASE("validator: a return ends at the home of its trip's exit", "[validator]") {
  TwoExits s;
  s.return_c = {{8, 5.55}, s.S};  // trip 2 says exit 1 but comes home at S
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::ReturnEnd});
  CHECK(r.violations[0].trip == 2);
}

TEST_CASE("validator: drops at each exit within that exit's capacity", "[validator]") {
  TwoExits s;
  s.exit_b = 1;  // B back to N too: its drop overlaps A's there
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::ExitCapacity});
  CHECK_THAT(r.violations[0].detail, Catch::Contains("at exit 1 (capacity 1)"));
  s.in.exits[0].capacity = 2;  // the other exit's capacity does not help
  CHECK(kindsOf(check(s, s.build())) == std::set{ViolationKind::ExitCapacity});
  s.in.exits[1].capacity = 2;
  CHECK(check(s, s.build()).valid());
}

TEST_CASE("validator: a path keeps clear of static obstacles", "[validator]") {
  TwoExits s;
  s.in.obstacles.push_back(box(0, {5, 2.0}, 0.4, 0.4));  // on robot 0's way up to A
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::Collision});
  REQUIRE(r.violations.size() == 1);
  const Violation& v = r.violations[0];
  CHECK(v.trip == 0);
  CHECK(v.static_obstacle == 0);
  CHECK(v.obstacle == -1);
  CHECK(v.measured == Approx(0.0));
  CHECK_THAT(v.detail, Catch::Contains("static obstacle 0 on the path"));
}

TEST_CASE("validator: a return keeps clear of static obstacles", "[validator]") {
  TwoExits s;
  // On robot 1's diagonal from B down to S, and present for ever (never lifted, unlike A).
  s.in.obstacles.push_back(box(0, {3.457, 3.0}, 0.4, 0.4));
  const ValidationReport r = check(s, s.build());
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::Collision});
  REQUIRE(r.violations.size() == 1);
  CHECK(r.violations[0].trip == 1);
  CHECK(r.violations[0].static_obstacle == 0);
  CHECK_THAT(r.violations[0].detail, Catch::Contains("on the return"));
}

TEST_CASE("validator: T1 / k is not a bound of a plan with several exits", "[validator]") {
  const TwoExits s;
  Plan p = s.build();
  p.single_robot_optimum = 2 * p.makespan * p.robots;
  CHECK(check(s, p).valid());
}
