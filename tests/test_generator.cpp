// The instance generator (instances/generator; paper Sec. V, Fig. 7): deterministic for a seed,
// every instance feasible and loadable; kind `pile` reproduces the cluttered rooms of earlier
// releases byte for byte; kind `cluttered` varies from seed to seed (pile count, place, size,
// blocking depth); `scattered` has almost nothing blocked (<= 5%). Object sizes stay inside the
// documented ranges (LayoutSampling.hpp).
#include <catch2/catch.hpp>
#include <set>

#include "engine/model/InputError.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/generator/LayoutSampling.hpp"
#include "instances/generator/RoomStats.hpp"
#include "instances/io/InstanceIO.hpp"
#include "instances/io/ObjectGeometry.hpp"
#include "tests/support/RunCli.hpp"
#include "tests/support/SampleSize.hpp"

using namespace mrcr;

namespace {

// Feasibility decided here by removing one reachable object at a time (the definition), not by
// the generator's own round-based test.
bool clearableOneByOne(const Instance& instance) {
  const MotionOracle oracle(instance);
  ObjectSet present = ObjectSet::firstN(instance.size());
  while (!present.empty()) {
    int next = -1;
    present.forEach([&](int o) {
      if (next < 0 && oracle.compute(o, present).reachable) next = o;
    });
    if (next < 0) return false;
    present.reset(next);
  }
  return true;
}

GeneratedInstance generation(LayoutKind kind, int n, std::uint64_t seed, ExitWidth exit = ExitWidth::Narrow) {
  return generateInstance({kind, n, seed, exit});
}

double meanShare(LayoutKind kind, int n, int seeds) {
  double sum = 0;
  for (int seed = 1; seed <= seeds; ++seed) sum += unreachableShare(generation(kind, n, seed).reachable_at_start);
  return sum / seeds;
}

// Objects grouped by "a robot cannot pass between them" (clearance below its diameter), i.e.
// the piles of a room as one sees them.
int clusterCount(const Instance& in) {
  const int n = in.size();
  std::vector<int> group(n);
  for (int i = 0; i < n; ++i) group[i] = i;
  const auto root = [&](int i) {
    while (group[i] != i) i = group[i];
    return i;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (objectClearance(in.objects[i], in.objects[j]) < 2 * in.robot.radius) group[root(i)] = root(j);
  std::set<int> roots;
  for (int i = 0; i < n; ++i) roots.insert(root(i));
  return static_cast<int>(roots.size());
}

Vec2 centroid(const Instance& in) {
  Vec2 sum(0, 0);
  for (const Object& o : in.objects) sum += o.center;
  return sum / in.size();
}

}  // namespace

TEST_CASE("the same options give the same instance, byte for byte", "[generator]") {
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Scattered, LayoutKind::Pile}) {
    const GeneratorOptions options{kind, 12, 42, ExitWidth::Narrow};
    const std::string a = formatInstance(generateInstance(options).instance);
    CHECK(a == formatInstance(generateInstance(options).instance));
    GeneratorOptions other = options;
    other.seed = 43;
    CHECK(a != formatInstance(generateInstance(other).instance));
    // The exit is not part of the random stream: the wide room has the same objects.
    GeneratorOptions wide = options;
    wide.exit = ExitWidth::Wide;
    const Instance w = generateInstance(wide).instance;
    const Instance n = generateInstance(options).instance;
    REQUIRE(w.size() == n.size());
    for (int i = 0; i < n.size(); ++i) CHECK(w.objects[i].center == n.objects[i].center);
  }
}

TEST_CASE("kind pile is the cluttered layout of earlier releases, byte for byte", "[generator]") {
  // tests/data holds files the generator wrote as --kind cluttered before the new layout (two of
  // the bundled instances/paper files of that time and a large room with three piles).
  struct Old {
    const char* file;
    GeneratorOptions options;
  };
  const Old olds[] = {
      {"cluttered-n15-s1.json", {LayoutKind::Pile, 15, 1, ExitWidth::Narrow}},
      {"cluttered-n25-s3-wide.json", {LayoutKind::Pile, 25, 3, ExitWidth::Wide}},
      {"cluttered-n40-s2-w12.json", {LayoutKind::Pile, 40, 2, ExitWidth::Narrow, 12}},
  };
  for (const Old& old : olds) {
    INFO(old.file);
    const std::string text = test::readWhole(std::string(MRCR_SOURCE_DIR) + "/tests/data/" + old.file);
    REQUIRE(!text.empty());
    Instance now = generateInstance(old.options).instance;
    CHECK(now.name.rfind("pile-", 0) == 0);
    now.name.replace(0, 4, "cluttered");  // only the kind's name changed
    CHECK(formatInstance(now) == text);
  }
}

TEST_CASE("generated rooms use MODEL.md's defaults and load back unchanged", "[generator]") {
  const GeneratedInstance narrow = generation(LayoutKind::Cluttered, 10, 3);
  const GeneratedInstance wide = generation(LayoutKind::Scattered, 10, 3, ExitWidth::Wide);
  CHECK(narrow.instance.name == "cluttered-n10-s3");
  CHECK(wide.instance.name == "scattered-n10-s3-wide");
  CHECK(generation(LayoutKind::Pile, 10, 3).instance.name == "pile-n10-s3");
  for (const Instance* in : {&narrow.instance, &wide.instance}) {
    CHECK(in->width == 10);
    CHECK(in->height == 10);
    CHECK(in->robot.radius == 0.3);
    CHECK(in->robot.max_speed == 1.0);
    CHECK(in->robot.pick_time == 5.0);
    CHECK(in->robot.drop_time == 5.0);
    CHECK(in->robot.reach == 0.1);
    REQUIRE(in->exits.size() == 1);
    CHECK(in->exits[0].side == Side::South);
    CHECK(in->exits[0].offset == 5.0);
    // The text a file holds parses back to the same text (and so passes every loader check).
    CHECK(formatInstance(parseInstance(instanceToJson(*in), "generated")) == formatInstance(*in));
  }
  CHECK(narrow.instance.exits[0].width == 1.0);
  CHECK(narrow.instance.exits[0].capacity == 1);
  CHECK(wide.instance.exits[0].width == 2.0);
  CHECK(wide.instance.exits[0].capacity == 2);
  // `reachable_at_start` is the oracle's answer with every object present.
  const MotionOracle oracle(narrow.instance);
  const ObjectSet all = ObjectSet::firstN(narrow.instance.size());
  for (int o = 0; o < narrow.instance.size(); ++o)
    CHECK(narrow.reachable_at_start[o] == oracle.compute(o, all).reachable);
}

TEST_CASE("every generated instance is feasible", "[generator]") {
  // Seeds 1..3 (under sanitizers seed 1: tests/support/SampleSize.hpp).
  const int seeds = test::sampleSize(3, 1);
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Scattered, LayoutKind::Pile})
    for (int n : {5, 15, 25})
      for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
        const Instance in = generation(kind, n, seed).instance;
        INFO(in.name);
        REQUIRE(in.size() == n);
        CHECK(clearableOneByOne(in));
      }
}

TEST_CASE("large cluttered rooms (more piles than the usual three) are generated and feasible", "[generator]") {
  // Under sanitizers n = 40 only (tests/support/SampleSize.hpp).
  const std::vector<int> ns = test::smallSamples() ? std::vector<int>{40} : std::vector<int>{40, 50};
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Pile})
    for (int n : ns) {
      const Instance in = generation(kind, n, 1).instance;
      INFO(in.name);
      REQUIRE(in.size() == n);
      CHECK(clearableOneByOne(in));
    }
}

TEST_CASE("object sizes stay in the documented ranges, bars included", "[generator]") {
  int bars = 0, objects = 0;
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Scattered})
    for (std::uint64_t seed = 1; seed <= 4; ++seed)
      for (const Object& o : generation(kind, 15, seed).instance.objects) {
        ++objects;
        const bool bar = o.length >= kRoomShapes.thin_length_min;
        bars += bar;
        INFO(o.length << " x " << o.width);
        if (bar) {
          CHECK(o.length <= kRoomShapes.thin_length_max);
          CHECK(o.width >= kRoomShapes.thin_width_min);
          CHECK(o.width <= kRoomShapes.thin_width_max);
        } else {
          CHECK(o.length >= kRoomShapes.length_min);
          CHECK(o.length <= kRoomShapes.length_max);
          CHECK(o.width >= kRoomShapes.width_min);
          CHECK(o.width <= kRoomShapes.width_max);
        }
      }
  // One object in four is a bar: of 120, far more than 10 and far fewer than 60.
  CHECK(bars > 10);
  CHECK(bars < 60);
  CHECK(objects == 120);
}

TEST_CASE("cluttered rooms differ from seed to seed; pile rooms do not", "[generator]") {
  std::set<int> clusters;
  double nearest = 1e9, farthest = 0;
  int deepest = 0;
  std::vector<double> tripMeans;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Instance in = generation(LayoutKind::Cluttered, 15, seed).instance;
    clusters.insert(clusterCount(in));
    const double d = (centroid(in) - in.home(0)).norm();
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
    const RoomStats s = measureRoom(in);
    deepest = std::max(deepest, s.chain_depth);
    tripMeans.push_back(s.trip_mean);
  }
  CHECK(clusters.size() >= 2);           // the pile count is drawn
  CHECK(farthest - nearest >= 2.0);      // piles near the exit and far from it
  CHECK(deepest >= 2);                   // real chains: o1 behind o2 behind o3
  CHECK(spreadOf(tripMeans).cv >= 0.1);  // rooms whose trips cost differently
  // The old layout: always the far band, so trips cost alike.
  std::vector<double> pileTrips;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Instance in = generation(LayoutKind::Pile, 15, seed).instance;
    CHECK(centroid(in).y() >= 7.5);
    pileTrips.push_back(measureRoom(in).trip_mean);
  }
  CHECK(spreadOf(pileTrips).cv < 0.05);
}

TEST_CASE("small cluttered rooms hold a near pile, a far pile and a loose object", "[generator]") {
  // ClutteredLayout.cpp rule 0: with n < 10, trips cost differently inside one room, so two
  // robots can split an odd count of them evenly (n = 5 needs a factor 1.5 between trips).
  // Seeds 1..5 (under sanitizers 1..2: tests/support/SampleSize.hpp).
  const auto seeds = static_cast<std::uint64_t>(test::sampleSize(5, 2));
  for (int n = 5; n <= 9; ++n)
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      INFO("n = " << n << ", seed = " << seed);
      const Instance in = generation(LayoutKind::Cluttered, n, seed).instance;
      CHECK(in.size() == n);
      CHECK(clusterCount(in) >= 2);
      CHECK(clearableOneByOne(in));
      double nearest = 1e9, farthest = 0;
      for (const Object& o : in.objects) {
        nearest = std::min(nearest, o.distanceTo(in.home(0)));
        farthest = std::max(farthest, o.distanceTo(in.home(0)));
      }
      // The trip 2 d / v + 10 s: the loose object by a far corner (about 9 m or more away) against
      // the near pile's nearest object (its centre at most halfway, about 6 m): a factor of at
      // least 1.2 by the rule, about 1.4 in most rooms.
      CHECK(2 * farthest + 10 >= 1.2 * (2 * nearest + 10));
    }
}

TEST_CASE("cluttered rooms block a fifth of the objects on average, scattered ones almost none", "[generator]") {
  // Under sanitizers n = 15 only, on as many seeds (tests/support/SampleSize.hpp).
  const std::vector<int> ns = test::smallSamples() ? std::vector<int>{15} : std::vector<int>{10, 15, 20};
  for (int n : ns) {
    INFO("n = " << n);
    CHECK(meanShare(LayoutKind::Cluttered, n, 10) >= 0.2);
    CHECK(meanShare(LayoutKind::Pile, n, 4) >= 0.25);
    for (std::uint64_t seed = 1; seed <= 4; ++seed)
      CHECK(unreachableShare(generation(LayoutKind::Scattered, n, seed).reachable_at_start) <= 0.05);
  }
}

TEST_CASE("bad generator options are input errors", "[generator]") {
  CHECK_THROWS_AS(generateInstance({LayoutKind::Cluttered, 0, 1, ExitWidth::Narrow}), InputError);
  CHECK_THROWS_AS(generateInstance({LayoutKind::Cluttered, -3, 1, ExitWidth::Narrow}), InputError);
  CHECK_THROWS_AS(layoutKindFromString("heaps"), InputError);
  CHECK(layoutKindFromString("pile") == LayoutKind::Pile);
  CHECK_THROWS_AS(exitWidthFromString("huge"), InputError);
}
