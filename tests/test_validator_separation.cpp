// Robot-robot separation in the validator (MODEL.md "Motion: robot-robot separation", "Inside
// and outside"): the continuous-time closest approach of two robots both inside, against closed
// cases and dense sampling, and the `separated` claim as a rule.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>

#include "tests/support/PlanBuilders.hpp"
#include "tests/support/SampleSize.hpp"
#include "tests/support/ViolationHelpers.hpp"
#include "tools/validate/Separation.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;
using test::kindsOf;
using test::lines;

namespace {

// A trip whose path and return are the given timed polylines; only the waypoints matter to
// measureSeparation.
Trip movingTrip(int robot, std::vector<Waypoint> path, std::vector<Waypoint> ret) {
  Trip t;
  t.robot = robot;
  t.path = std::move(path);
  t.ret = std::move(ret);
  return t;
}

Plan planOf(std::vector<Trip> trips) {
  Plan p;
  p.robots = 0;
  for (const Trip& t : trips) p.robots = std::max(p.robots, t.robot + 1);
  p.trips = std::move(trips);
  return p;
}

// Position of trip t at instant `at` (linear between waypoints), for brute-force sampling.
std::optional<Vec2> sampledPosition(const Trip& t, double at) {
  std::vector<Waypoint> w = t.path;
  w.insert(w.end(), t.ret.begin(), t.ret.end());
  if (at < w.front().t || at > w.back().t) return std::nullopt;
  for (std::size_t i = 1; i < w.size(); ++i)
    if (at <= w[i].t) {
      const double dt = w[i].t - w[i - 1].t;
      return dt > 0 ? Vec2(w[i - 1].p + (at - w[i - 1].t) / dt * (w[i].p - w[i - 1].p)) : w[i].p;
    }
  return w.back().p;
}

double sampledMinimum(const Plan& p, double until, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= samples; ++s) {
    const double at = until * s / samples;
    for (std::size_t i = 0; i < p.trips.size(); ++i)
      for (std::size_t j = i + 1; j < p.trips.size(); ++j) {
        if (p.trips[i].robot == p.trips[j].robot) continue;
        const auto a = sampledPosition(p.trips[i], at), b = sampledPosition(p.trips[j], at);
        if (a && b) best = std::min(best, (*a - *b).norm());
      }
  }
  return best;
}

}  // namespace

TEST_CASE("separation: the closest approach between waypoints, exactly", "[validator][separation]") {
  // Head-on on parallel lanes 0.5 apart: the waypoints are 10 m apart, the robots pass at t=5.
  const Plan p = planOf({movingTrip(0, {{{0, 0}, 0}, {{10, 0}, 10}}, {{{10, 0}, 10}}),
                         movingTrip(1, {{{10, 0.5}, 0}, {{0, 0.5}, 10}}, {{{0, 0.5}, 10}})});
  const SeparationMeasure m = measureSeparation(p, 0.6);
  REQUIRE(m.closest);
  CHECK(m.closest->distance == Approx(0.5));
  CHECK(m.closest->time == Approx(5.0));
  CHECK(m.closest->robot_a == 0);
  CHECK(m.closest->robot_b == 1);
  REQUIRE(m.below_limit.size() == 1);
  CHECK(measureSeparation(p, 0.5 - 1e-9).below_limit.empty());
}

TEST_CASE("separation: a waiting robot and a passing one, on different segment breaks", "[validator][separation]") {
  // Robot 1 waits at (5, 1) from t=2 to t=8 and then leaves; robot 0 passes it at t=5 at 0.3.
  const Plan p = planOf({movingTrip(0, {{{2, 1.3}, 2}, {{8, 1.3}, 8}}, {{{8, 1.3}, 8}}),
                         movingTrip(1, {{{5, 4}, 0}, {{5, 1}, 2}, {{5, 1}, 8}}, {{{5, 1}, 8}, {{5, 4}, 10}})});
  const SeparationMeasure m = measureSeparation(p, 0);
  REQUIRE(m.closest);
  CHECK(m.closest->distance == Approx(0.3));
  CHECK(m.closest->time == Approx(5.0));
  CHECK(m.closest->trip_a == 0);
  CHECK(m.closest->trip_b == 1);
}

TEST_CASE("separation counts only robots inside at the same instant", "[validator][separation]") {
  // Robot 0 is home at t=5; robot 1 departs from that same home at t=6: never both inside.
  const Vec2 home(5, 0.3), far(5, 6);
  Plan p = planOf({movingTrip(0, {{home, 0}, {far, 2.5}}, {{far, 2.5}, {home, 5}}),
                   movingTrip(1, {{home, 6}, {far, 8.5}}, {{far, 8.5}, {home, 11}})});
  CHECK_FALSE(measureSeparation(p, 0.6).closest);
  // Departing at the instant of the other's arrival at the same home: both inside then, 0 apart.
  for (Waypoint& w : p.trips[1].path) w.t -= 1;
  for (Waypoint& w : p.trips[1].ret) w.t -= 1;
  const SeparationMeasure m = measureSeparation(p, 0.6);
  REQUIRE(m.closest);
  CHECK(m.closest->distance == Approx(0.0).margin(1e-12));
  CHECK(m.closest->time == Approx(5.0));
  // Two trips of one robot are never compared with each other.
  p.trips[1].robot = 0;
  CHECK_FALSE(measureSeparation(p, 0.6).closest);
}

TEST_CASE("separation equals the minimum over dense sampling of random timed polylines", "[validator][separation]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(0, 4), gap(0.2, 0.7);
  // Under sanitizers the first 10 trials (tests/support/SampleSize.hpp).
  const int trials = mrcr::test::sampleSize(40, 10);
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Trip> trips;
    for (int robot = 0; robot < 3; ++robot)
      for (int trip = 0; trip < 2; ++trip) {
        std::vector<Waypoint> path, ret;
        double t = robot * 0.4 + trip * 4.0;
        for (int i = 0; i < 5; ++i, t += gap(rng)) path.push_back({{coord(rng), coord(rng)}, t});
        ret.push_back({path.back().p, path.back().t + gap(rng)});  // a wait at the grasp
        t = ret.back().t;
        for (int i = 0; i < 3; ++i) ret.push_back({{coord(rng), coord(rng)}, t += gap(rng)});
        trips.push_back(movingTrip(robot, path, ret));
      }
    const Plan p = planOf(trips);
    const SeparationMeasure m = measureSeparation(p, 0);
    const double sampled = sampledMinimum(p, 12.0, 24000);
    REQUIRE(m.closest);
    // Exact is never above a sample, and below it by at most what two robots can close in one
    // sample step (speeds here are below 4 sqrt 2 / 0.2 m/s: 2 * 28.3 m/s * 0.0005 s < 0.03 m).
    CHECK(m.closest->distance <= sampled + 1e-9);
    CHECK(m.closest->distance >= sampled - 0.05);
  }
}

TEST_CASE("validator reports the smallest robot distance and checks a separation claim", "[validator][separation]") {
  const Instance in = test::smallInstance({test::box(10, {5, 3}, 1.0, 0.4), test::box(30, {7, 1}, 0.4, 0.4)});
  const Vec2 home = in.home(0);
  std::vector<Trip> trips{test::makeTrip(in, 0, 10, {home, {5, 2.45}}, 0.0),
                          test::makeTrip(in, 1, 30, {home, {6.45, 1.0}}, 0.0)};
  test::queueDrops(trips, in.robot.drop_time);
  Plan p = test::makePlan(in, 2, trips);

  // Both robots depart from the one home at t=0: 0 apart. Ignoring other robots, that is valid.
  ValidationReport r = validatePlan(in, p);
  INFO(lines(r));
  REQUIRE(r.valid());
  REQUIRE(r.closest_robots);
  CHECK(r.closest_robots->distance == Approx(0.0).margin(1e-12));
  CHECK(r.closest_robots->time == Approx(0.0).margin(1e-12));
  CHECK_THAT(describeSeparation(r, p), Catch::StartsWith("smallest robot distance 0 m"));

  // Claimed separated, it breaks exactly that rule, naming both robots, their trips and when.
  p.separated = true;
  r = validatePlan(in, p);
  INFO(lines(r));
  REQUIRE(kindsOf(r) == std::set{ViolationKind::Separation});
  REQUIRE(r.violations.size() == 1);
  const Violation& v = r.violations[0];
  CHECK(v.robot == 0);
  CHECK(v.trip == 0);
  CHECK(v.time == Approx(0.0).margin(1e-12));
  CHECK(v.limit == Approx(0.6));
  CHECK_THAT(v.detail, Catch::Contains("robots 0 and 1 (trips 0 and 1)"));

  // Robot 1 departs once robot 0 waits at its grasp 2.15 m up, and is still picking when robot
  // 0 comes home: the two are never closer than 2r, so the claim holds.
  p.trips[1] = test::makeTrip(in, 1, 30, {home, {6.45, 1.0}}, 2.5);
  std::vector<Trip> shifted = p.trips;
  test::queueDrops(shifted, in.robot.drop_time);
  p = test::makePlan(in, 2, shifted);
  p.separated = true;
  r = validatePlan(in, p);
  INFO(lines(r));
  REQUIRE(r.valid());
  REQUIRE(r.closest_robots);
  CHECK(r.closest_robots->distance >= 0.6);
  CHECK(r.closest_robots->distance == Approx(sampledMinimum(p, p.makespan, 200000)).margin(1e-3));
  CHECK_THAT(describeSeparation(r, p), Catch::EndsWith(")") && Catch::Contains("(separated"));
}

TEST_CASE("validator says when no two robots are inside at once", "[validator][separation]") {
  const Instance in = test::smallInstance({test::box(10, {5, 3}, 1.0, 0.4)});
  Plan p = test::makePlan(in, 2, {test::makeTrip(in, 1, 10, {in.home(0), {5, 2.45}}, 0.0)});
  p.separated = true;
  const ValidationReport r = validatePlan(in, p);
  INFO(lines(r));
  REQUIRE(r.valid());
  CHECK_FALSE(r.closest_robots);
  CHECK(describeSeparation(r, p) == "no two robots inside at once");
}

TEST_CASE("separation of 20 robots and 2000 dense trips agrees with the lanes they keep", "[validator][separation]") {
  // Robot i shuttles up and down its own lane x = 0.5 + 0.45 i with a waypoint every 0.05 s;
  // neighbours' lanes are 0.45 apart and they run 0.01 s apart, so they are exactly 0.45 apart
  // once per trip, when they meet at the same height just after the turn at the top.
  std::vector<Trip> trips;
  for (int robot = 0; robot < 20; ++robot) {
    const double x = 0.5 + 0.45 * robot;
    double t = 0.01 * robot;
    for (int trip = 0; trip < 100; ++trip) {
      std::vector<Waypoint> path, ret;
      for (int i = 0; i <= 100; ++i) path.push_back({{x, 0.3 + 0.05 * i}, t + 0.05 * i});
      t += 5.0;
      for (int i = 0; i <= 100; ++i) ret.push_back({{x, 5.3 - 0.05 * i}, t + 0.05 * i});
      t += 5.0 + 0.5;
      trips.push_back(movingTrip(robot, path, ret));
    }
  }
  const Plan p = planOf(trips);
  const SeparationMeasure m = measureSeparation(p, 0.45 + 1e-9);
  REQUIRE(m.closest);
  CHECK(m.closest->distance == Approx(0.45));
  CHECK(m.closest->robot_b == m.closest->robot_a + 1);
  // Exactly the 19 * 100 pairs of neighbours' trips that overlap in time come that close.
  CHECK(m.below_limit.size() == std::size_t{19} * 100);
}
