// Instances beyond the old 256-object cap (engine/model/ObjectSet.hpp; MODEL.md "Instance" puts no
// cap on n): the set type itself, the loader and generator at n = 2000, the exact planners'
// refusal of instances wider than their fixed-width encodings, the indexed motion oracle against
// the exhaustive one (engine/motion/PolygonIndex.hpp), and a greedy plan at n = 600 that the
// independent validator accepts.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/LargeRooms.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/SampleSize.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;

namespace {

// The paper's densest rooms hold 25 objects in 10 x 10 m (Sec. V); these keep that density,
// `mrcr generate --kind scattered --objects N --size 2 sqrt(N)`.
double roomSide(int n) { return std::round(20.0 * std::sqrt(n)) / 10.0; }

}  // namespace

TEST_CASE("object sets beyond the inline words", "[large][objectset]") {
  ObjectSet a;
  a.set(3);
  a.set(1999);
  ObjectSet b = ObjectSet::firstN(300);
  CHECK(a.count() == 2);
  CHECK(a.test(1999));
  CHECK_FALSE(a.test(1998));
  CHECK_FALSE(a.test(5000));  // past the stored words: absent, no growth needed
  CHECK(b.count() == 300);
  CHECK((a & b).count() == 1);
  CHECK((a | b).count() == 301);
  CHECK((b - a).count() == 299);
  CHECK(a.intersects(b));
  CHECK_FALSE(a.without(3).intersects(b));
  CHECK((a | b).containsAll(a));
  CHECK_FALSE(b.containsAll(a));
  // Equal sets are equal and hash alike whatever words they keep.
  ObjectSet c = a.without(1999);
  ObjectSet d;
  d.set(3);
  CHECK(c == d);
  CHECK(c.hash() == d.hash());
  std::vector<int> members;
  (a | ObjectSet::fromMask(1)).forEach([&](int i) { members.push_back(i); });
  CHECK(members == std::vector<int>{0, 3, 1999});
  ObjectSet copy = a;
  copy.reset(1999);
  CHECK(a.test(1999));  // a deep copy
  ObjectSet moved = std::move(copy);
  CHECK(moved == d);
}

TEST_CASE("loader at n = 2000, generator beyond the old cap", "[large][generator][io]") {
  const Instance grid = test::gridRoom(2000, 7);
  const Instance back = parseInstance(nlohmann::json::parse(formatInstance(grid)), "round-trip");
  REQUIRE(back.size() == 2000);
  CHECK(back.objects.back().center == grid.objects.back().center);
  // The overlap check (an R-tree now) still names the first overlapping pair in file order.
  nlohmann::json j = instanceToJson(grid);
  j["objects"][1500]["center"] = j["objects"][1200]["center"];
  try {
    parseInstance(j, "bad.json");
    FAIL("an overlapping object was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("objects[1500]"));
    CHECK_THAT(e.what(), Catch::Contains("overlaps object id 1200"));
  }
  // The generator's own feasibility check runs the motion oracle on every object: n = 300 keeps
  // this test quick while passing the old cap of 256.
  const GeneratedInstance g = generateInstance({LayoutKind::Scattered, 300, 7, ExitWidth::Narrow, roomSide(300)});
  CHECK(g.instance.size() == 300);
}

TEST_CASE("exact planners refuse instances wider than their encodings", "[large][planner]") {
  const Instance big = test::gridRoom(300, 3);
  const Instance mid = test::randomRoom(63, 5, 0.02, 0.7, 1.5, 9.3, 9.3);
  const auto refusal = [](const Instance& in, const std::string& planner) {
    SolveSettings st;
    st.planner = planner;
    try {
      solveInstance(in, st);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  for (const std::string planner : {"astar", "crp-dp"})
    CHECK_THAT(refusal(big, planner), Catch::Contains("planner " + planner + " handles at most 256 objects"));
  for (const std::string planner : {"dp", "dp-pareto"})
    CHECK_THAT(refusal(mid, planner), Catch::Contains("planner " + planner + " handles at most 62 objects"));
}

TEST_CASE("indexed oracle equals the exhaustive one on random rooms", "[large][motion]") {
  std::vector<Instance> rooms = {
      test::randomRoom(40, 11),
      test::randomRoom(60, 12, 0.01, 0.6, 1.2, 9.4, 9.4),
      generateInstance({LayoutKind::Cluttered, 30, 13, ExitWidth::Narrow}).instance,
      generateInstance({LayoutKind::Pile, 25, 14, ExitWidth::Wide}).instance,
      generateInstance({LayoutKind::Scattered, 120, 15, ExitWidth::Narrow, roomSide(120)}).instance,
  };
  OracleOptions exhaustive;
  exhaustive.spatial_index = false;
  std::mt19937_64 rng(99);
  int reachable = 0, unreachable = 0;
  // Under sanitizers two present sets per room (tests/support/SampleSize.hpp).
  const std::vector<double> keeps =
      test::smallSamples() ? std::vector<double>{1.0, 0.5} : std::vector<double>{1.0, 0.8, 0.5, 0.2};
  for (const Instance& in : rooms) {
    const MotionOracle indexed(in), reference(in, exhaustive);
    for (double keep : keeps) {
      std::bernoulli_distribution coin(keep);
      ObjectSet present;
      for (int i = 0; i < in.size(); ++i)
        if (coin(rng)) present.set(i);
      for (int o = 0; o < in.size(); ++o) {
        const MotionResult a = indexed.compute(o, present), b = reference.compute(o, present);
        INFO(in.name << " object " << o << " keep " << keep);
        REQUIRE(a.reachable == b.reachable);
        CHECK(a.length == b.length);  // the same search on the same predicates: bit for bit
        CHECK(a.care == b.care);
        (a.reachable ? reachable : unreachable)++;
      }
    }
  }
  WARN("indexed vs exhaustive oracle: " << reachable << " reachable, " << unreachable << " unreachable answers agree");
  CHECK(reachable > 200);
  CHECK(unreachable > test::sampleSize(20, 10));
}

TEST_CASE("greedy plans a 600-object room that validates", "[large][greedy]") {
  const int n = 600;
  const Instance in = test::gridRoom(n, 21);
  test::SolveCall call;
  call.robots = 20;
  const Plan plan = test::solveValidated(in, call);
  CHECK(plan.status == PlanStatus::Solved);
  CHECK(static_cast<int>(plan.trips.size()) == n);
}

TEST_CASE("a bundled large room regenerates byte for byte", "[large][generator]") {
  // tools/scripts/make-large-instances.sh writes instances/large/ with `mrcr generate`; the
  // smallest room with four exits and ten obstacles stands for all of them.
  const std::string path = std::string(MRCR_SOURCE_DIR) + "/instances/large/scattered-n100-s1-w20-m10-e4.json";
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream bundled;
  bundled << in.rdbuf();
  GeneratorOptions options;
  options.kind = LayoutKind::Scattered;
  options.objects = 100;
  options.seed = 1;
  options.size = 20;
  options.exits = 4;
  options.obstacles = 10;
  CHECK(formatInstance(generateInstance(options).instance) == bundled.str());
}
