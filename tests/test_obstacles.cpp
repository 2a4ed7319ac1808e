// Static obstacles in the motion oracle and feasibility (MODEL.md "Static obstacles", "Reachable"):
// paths go around them (a detour checked against its hand-computed length), grasp points inside
// them are not free, the cache stays exact, an object walled in by obstacles makes the plan
// `infeasible` naming it, and the generator's --obstacles rooms are deterministic and feasible.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "engine/motion/MotionCostCache.hpp"
#include "engine/planner/Feasibility.hpp"
#include "engine/planner/Solve.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceChecks.hpp"
#include "instances/io/InstanceIO.hpp"
#include "instances/io/ObjectGeometry.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/RunCli.hpp"
#include "tests/support/SampleSize.hpp"
#include "tests/support/TempFiles.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;

namespace {

double angleOf(const Vec2& d) { return std::atan2(d.y(), d.x()); }

// A 4 m x 0.2 m wall across the room between home (5, 0.3) and a small box at (5, 8).
Instance wallRoom() {
  Instance in = test::emptyRoom();
  in.name = "wall";
  test::addBox(in, 5.0, 8.0, 0.4, 0.2);
  in.obstacles.push_back(test::makeObject(0, {5.0, 4.0}, 4.0, 0.2));
  return in;
}

}  // namespace

TEST_CASE("paths go around a static obstacle: the detour of hand-computed length", "[obstacles]") {
  const Instance in = wallRoom();
  checkInstanceRules(in, in.name);
  const double r = in.robot.radius;
  // The taut string around the wall's west end (the east one is its mirror image): from home
  // tangent onto the disc of radius r about the corner A = (3, 3.9), along the inflated end
  // x = 2.7 for the wall's thickness 0.2, round the disc about B = (3, 4.1), and tangent from it
  // straight at the box's corner T = (4.8, 7.9), stopping at the grasp reach r + g = 0.4 from it
  // (the line runs inside T's normal cone, so T is the box's nearest point all along it).
  const Vec2 home = in.home(), a(3.0, 3.9), b(3.0, 4.1), t(4.8, 7.9);
  const double to_a = (a - home).norm(), to_t = (t - b).norm();
  const double heading_out = angleOf(a - home) + std::asin(r / to_a);  // disc A on the right
  const double heading_in = angleOf(t - b) - std::asin(r / to_t);      // leaving disc B
  const double hand = std::sqrt(to_a * to_a - r * r) + r * (heading_out - std::numbers::pi / 2) + 0.2 +
                      r * (std::numbers::pi / 2 - heading_in) + std::sqrt(to_t * to_t - r * r) - (r + in.robot.reach);
  const MotionOracle oracle(in);
  const MotionResult m = oracle.compute(0, ObjectSet().with(0));
  REQUIRE(m.reachable);
  INFO("oracle " << m.length << " hand " << hand);
  // The oracle's polygons circumscribe the discs (6 edges per quarter turn) and its band is
  // 1e-5 m inside the reach: a little longer than the string, never shorter beyond that.
  CHECK(m.length >= hand - 1e-4);
  CHECK(m.length <= hand + 0.01);
  CHECK(m.length > 7.9 - r - 0.4 + 0.5);  // the straight approach (blocked) is 7.2 m
  // Every bend keeps clearance r from the wall, and no leg crosses it.
  for (const Vec2& p : m.path) CHECK(in.obstacles[0].distanceTo(p) >= r);
  CHECK(oracle.minimalLength(0) == m.length);
}

TEST_CASE("grasp points inside a static obstacle are not free", "[obstacles]") {
  // A slab touching the box's south side covers the band there, the side home faces.
  Instance in = test::emptyRoom();
  test::addBox(in, 5.0, 6.0, 0.4, 0.2);
  const double free_length = MotionOracle(in).compute(0, ObjectSet().with(0)).length;
  in.obstacles.push_back(test::makeObject(0, {5.0, 5.5}, 2.0, 0.8));
  checkInstanceRules(in, "slab");
  const MotionResult m = MotionOracle(in).compute(0, ObjectSet().with(0));
  REQUIRE(m.reachable);
  const double r = in.robot.radius;
  CHECK(in.obstacles[0].distanceTo(m.grasp) >= r);
  const double reach = in.objects[0].distanceTo(m.grasp);
  CHECK(reach >= r);
  CHECK(reach <= r + in.robot.reach);
  CHECK(m.grasp.y() > 5.9);  // from the west, east or north side, never from under the slab
  CHECK(m.length > free_length + 0.5);
}

TEST_CASE("an object walled in by obstacles makes the plan infeasible, naming it", "[obstacles]") {
  Instance in = test::emptyRoom();
  in.name = "walled";
  test::addBox(in, 5.0, 7.0, 0.4, 0.2);  // id 0, inside the four walls below
  test::addBox(in, 2.0, 5.0, 0.4, 0.2);  // id 1, free
  in.obstacles = {test::makeObject(0, {4.4, 7.0}, 0.2, 1.4), test::makeObject(1, {5.6, 7.0}, 0.2, 1.4),
                  test::makeObject(2, {5.0, 7.6}, 1.0, 0.2), test::makeObject(3, {5.0, 6.4}, 1.0, 0.2)};
  checkInstanceRules(in, in.name);
  const MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  CHECK(neverReachable(cache) == std::vector<int>{0});
  // Alone in the room it is still walled in: the unreachable answer's certificate names objects
  // only (the walls around it are obstacles, in every set).
  const MotionResult& alone = cache.query(0, ObjectSet().with(0));
  CHECK_FALSE(alone.reachable);
  CHECK(alone.care.empty());

  SolveSettings st;
  st.planner = "greedy";
  st.request.robots = 2;
  const SolveOutcome out = solveInstance(in, st);
  CHECK(out.plan.status == PlanStatus::Infeasible);
  CHECK(out.plan.trips.empty());
  CHECK(out.plan.stats.at("unreachable") == nlohmann::json::array({0}));
  CHECK_THAT(out.message, Catch::Contains("objects that can never be reached: 0"));
  CHECK(validatePlan(in, out.plan).valid());
}

TEST_CASE("the motion cache stays exact with obstacles, indexed or exhaustive", "[obstacles]") {
  GeneratorOptions g;
  g.kind = LayoutKind::Cluttered;
  g.objects = 12;
  g.seed = 2;
  g.obstacles = 5;
  const Instance in = generateInstance(g).instance;
  REQUIRE(in.obstacles.size() == 5);
  const MotionOracle oracle(in);
  const MotionOracle exhaustive(in, OracleOptions{.spatial_index = false});
  MotionCostCache cache(oracle);
  std::mt19937_64 rng(7);
  const ObjectSet objects = ObjectSet::firstN(in.size());
  for (int q = 0; q < 300; ++q) {
    const int o = static_cast<int>(rng() % in.size());
    ObjectSet present = ObjectSet::fromMask(rng() & ((1ULL << in.size()) - 1)).with(o);
    const MotionResult& cached = cache.query(o, present);
    const MotionResult direct = oracle.compute(o, present);
    INFO("object " << o << " query " << q);
    REQUIRE(cached.reachable == direct.reachable);
    CHECK(cached.length == direct.length);
    CHECK((direct.care - objects).empty());  // care masks name objects only
    const MotionResult reference = exhaustive.compute(o, present);
    CHECK(reference.reachable == direct.reachable);
    CHECK(reference.length == direct.length);
  }
  CHECK(cache.stats().hits > 0);
}

TEST_CASE("generate --obstacles: deterministic, feasible rooms of every kind", "[obstacles][generator]") {
  // Seeds 1..3 (under sanitizers seed 1: tests/support/SampleSize.hpp).
  const auto seeds = static_cast<std::uint64_t>(test::sampleSize(3, 1));
  for (const LayoutKind kind : {LayoutKind::Scattered, LayoutKind::Cluttered, LayoutKind::Pile}) {
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      GeneratorOptions g;
      g.kind = kind;
      g.objects = 12;
      g.seed = seed;
      g.obstacles = 4;
      const GeneratedInstance first = generateInstance(g);
      const Instance& in = first.instance;
      INFO(in.name);
      CHECK_THAT(in.name, Catch::EndsWith("-m4"));
      CHECK(formatInstance(generateInstance(g).instance) == formatInstance(in));
      REQUIRE(in.obstacles.size() == 4);
      REQUIRE_NOTHROW(checkInstanceRules(in, in.name));
      const double passage = 2 * in.robot.radius + 0.1;
      for (std::size_t i = 0; i < in.obstacles.size(); ++i) {
        CHECK(in.obstacles[i].id == static_cast<int>(i));
        CHECK(in.obstacles[i].distanceTo(in.home()) >= 1.0 + passage);
        for (const Object& o : in.objects) CHECK(objectClearance(o, in.obstacles[i]) >= passage - 1e-9);
        for (std::size_t j = 0; j < i; ++j) CHECK(objectClearance(in.obstacles[j], in.obstacles[i]) >= passage - 1e-9);
      }
      const MotionOracle oracle(in);
      MotionCostCache cache(oracle);
      CHECK(neverReachable(cache).empty());
      // Without --obstacles the stream draws nothing for them: the room of earlier releases.
      g.obstacles = 0;
      CHECK(generateInstance(g).instance.obstacles.empty());
    }
  }
}

TEST_CASE("mrcr generate --obstacles writes a room that loads, and refuses out of range", "[obstacles][cli]") {
  test::TempDir dir;
  const std::string path = dir / "room.json";
  const auto made = test::runCli({"generate", "--kind", "scattered", "-n", "8", "--obstacles", "3", "-o", path});
  REQUIRE(made.exit_code == 0);
  CHECK(loadInstance(path).obstacles.size() == 3);
  const auto bad = test::runCli({"generate", "--obstacles", "300", "-o", dir / "bad.json"});
  CHECK(bad.exit_code != 0);
}
