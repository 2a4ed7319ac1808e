// The instance generator (instances/generator; issue #2 item 4): deterministic for a seed, every
// instance feasible and loadable, `cluttered` with real blocking (on average >= 25% unreachable
// at the start for n >= 10) and `scattered` with almost none (<= 5%).
#include <catch2/catch.hpp>

#include "engine/model/InputError.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"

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

double meanShare(LayoutKind kind, int n, std::initializer_list<std::uint64_t> seeds) {
  double sum = 0;
  for (std::uint64_t seed : seeds) sum += unreachableShare(generateInstance({kind, n, seed, ExitWidth::Narrow}).start);
  return sum / static_cast<double>(seeds.size());
}

}  // namespace

TEST_CASE("the same options give the same instance, byte for byte", "[generator]") {
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Scattered}) {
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

TEST_CASE("generated rooms use MODEL.md's defaults and load back unchanged", "[generator]") {
  const GeneratedInstance narrow = generateInstance({LayoutKind::Cluttered, 10, 3, ExitWidth::Narrow});
  const GeneratedInstance wide = generateInstance({LayoutKind::Scattered, 10, 3, ExitWidth::Wide});
  CHECK(narrow.instance.name == "cluttered-n10-s3");
  CHECK(wide.instance.name == "scattered-n10-s3-wide");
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
  // `start` is the oracle's answer with every object present.
  const MotionOracle oracle(narrow.instance);
  const ObjectSet all = ObjectSet::firstN(narrow.instance.size());
  for (int o = 0; o < narrow.instance.size(); ++o) {
    CHECK(narrow.start[o].reachable == oracle.compute(o, all).reachable);
    CHECK(narrow.start[o].length == oracle.compute(o, all).length);
  }
}

TEST_CASE("every generated instance is feasible", "[generator]") {
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Scattered})
    for (int n : {5, 15, 25})
      for (std::uint64_t seed : {1, 2, 3}) {
        const Instance in = generateInstance({kind, n, seed, ExitWidth::Narrow}).instance;
        INFO(in.name);
        REQUIRE(in.size() == n);
        CHECK(clearableOneByOne(in));
      }
}

TEST_CASE("large cluttered rooms (more than two piles) are generated and feasible", "[generator]") {
  // n > 30 needs three or more piles, which the far band of the room cannot hold side by side.
  for (int n : {40, 50}) {
    const Instance in = generateInstance({LayoutKind::Cluttered, n, 1, ExitWidth::Narrow}).instance;
    INFO(in.name);
    REQUIRE(in.size() == n);
    CHECK(clearableOneByOne(in));
  }
}

TEST_CASE("cluttered rooms block at least a quarter of the objects, scattered ones almost none", "[generator]") {
  // Issue #2 item 4, on average over seeds, for n >= 10.
  for (int n : {10, 15, 20}) {
    INFO("n = " << n);
    CHECK(meanShare(LayoutKind::Cluttered, n, {1, 2, 3, 4}) >= 0.25);
    CHECK(meanShare(LayoutKind::Scattered, n, {1, 2, 3, 4}) <= 0.05);
  }
}

TEST_CASE("bad generator options are input errors", "[generator]") {
  CHECK_THROWS_AS(generateInstance({LayoutKind::Cluttered, 0, 1, ExitWidth::Narrow}), InputError);
  CHECK_THROWS_AS(generateInstance({LayoutKind::Cluttered, kMaxObjects + 1, 1, ExitWidth::Narrow}), InputError);
  CHECK_THROWS_AS(layoutKindFromString("heaps"), InputError);
  CHECK_THROWS_AS(exitWidthFromString("huge"), InputError);
}
