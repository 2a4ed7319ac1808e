// A*'s state storage (parallel/): StateCodec's canonical encoding, including the robot
// symmetry reduction A*'s optimality rests on (identical robots, paper Sec. IV-A; MODEL.md
// "Robots"), and StateTable's duplicate detection across chunk and index growth.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "engine/motion/MotionCostCache.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "engine/timing/TimingModel.hpp"
#include "parallel/StateCodec.hpp"
#include "parallel/StateTable.hpp"
#include "tests/support/RandomRooms.hpp"

using namespace mrcr;

namespace {

std::vector<std::uint64_t> encoded(const StateCodec& codec, const DecisionState& s) {
  std::vector<std::uint64_t> out;
  codec.encode(s, out);
  return out;
}

std::vector<int> members(const ObjectSet& set) {
  std::vector<int> out;
  set.forEach([&](int o) { out.push_back(o); });
  return out;
}

// A state some way into a plan: robots assigned in turn by nextRobot(), objects in index order.
DecisionState advanced(const TimingModel& model, int robots, int assign) {
  DecisionState s = DecisionState::initial(robots, model.instance().size());
  for (int o = 0; o < assign; ++o) {
    const auto trip = model.plan(s, s.nextRobot(), o);
    REQUIRE(trip);
    model.apply(s, *trip);
  }
  return s;
}

}  // namespace

TEST_CASE("StateCodec: decode(encode(s)) is s with its releases sorted", "[search]") {
  const Instance in = test::randomRoom(8, 3);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  const StateCodec codec(3, in.size());
  for (int assign = 0; assign <= 5; ++assign) {
    const DecisionState s = advanced(model, 3, assign);
    DecisionState back;
    const auto words = encoded(codec, s);
    codec.decode(words.data(), back);
    DecisionState sorted = s;
    std::sort(sorted.release.begin(), sorted.release.end());
    CHECK(back == sorted);
    CHECK(encoded(codec, back) == words);
    CHECK(codec.unassignedCount(words.data()) == s.unassigned.count());
    CHECK(codec.releaseSum(words.data()) == Approx(std::accumulate(s.release.begin(), s.release.end(), 0.0)));
    // A makespan above the latest release (a robot that idled) is stored, one word more.
    DecisionState idled = s;
    idled.makespan = *std::max_element(s.release.begin(), s.release.end()) + 0.5;
    const auto more = encoded(codec, idled);
    CHECK(more.size() == words.size() + 1);
    codec.decode(more.data(), back);
    CHECK(back.makespan == idled.makespan);
    CHECK(encoded(codec, back) == more);
  }
}

TEST_CASE("StateCodec: with the drop time, drop ends are derived, to the last bit", "[search]") {
  const Instance in = test::randomRoom(8, 3);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  const StateCodec full(3, in.size()), compact(3, in.size(), in.robot.drop_time);
  for (int assign = 1; assign <= 5; ++assign) {
    DecisionState s = advanced(model, 3, assign);
    if (s.drops.empty()) continue;  // every drop already behind every robot
    DecisionState sorted = s;
    std::sort(sorted.release.begin(), sorted.release.end());
    DecisionState back;
    const auto words = encoded(compact, s);
    CHECK(words.size() + s.drops.size() == encoded(full, s).size());
    compact.decode(words.data(), back);
    CHECK(back == sorted);
    // A drop whose end is not start + drop time (none the timing model books) keeps its end.
    s.drops.back().end += 0.5;
    sorted.drops.back().end += 0.5;
    const auto odd = encoded(compact, s);
    CHECK(odd != words);
    compact.decode(odd.data(), back);
    CHECK(back == sorted);
  }
}

TEST_CASE("StateCodec: robot permutations encode equal, different states differ", "[search]") {
  const Instance in = test::randomRoom(7, 11);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  const StateCodec codec(3, in.size());
  const DecisionState s = advanced(model, 3, 4);
  DecisionState permuted = s;
  std::rotate(permuted.release.begin(), permuted.release.begin() + 1, permuted.release.end());
  REQUIRE(permuted.release != s.release);
  CHECK(encoded(codec, permuted) == encoded(codec, s));

  DecisionState later = s;
  later.makespan += 1e-9;
  CHECK(encoded(codec, later) != encoded(codec, s));
  DecisionState fewer = s;
  fewer.unassigned.reset(members(s.unassigned).front());
  CHECK(encoded(codec, fewer) != encoded(codec, s));
}

// The reduction is sound only if a state and its robot permutation have the same futures: for
// every object the deciding robot can take, both lead to equal canonical successors, and the
// trips differ in nothing but the robot index.
TEST_CASE("StateCodec: permuted states have the same successors", "[search]") {
  for (std::uint64_t seed : {2u, 5u, 9u}) {
    const Instance in = test::randomRoom(7, seed);
    INFO(in.name);
    MotionOracle oracle(in);
    MotionCostCache cache(oracle);
    for (bool lookahead : {true, false}) {
      const TimingModel model(cache, lookahead);
      const StateCodec codec(3, in.size());
      const DecisionState s = advanced(model, 3, 3);
      DecisionState p = s;
      std::reverse(p.release.begin(), p.release.end());
      for (int o : members(s.unassigned)) {
        const auto a = model.plan(s, s.nextRobot(), o);
        const auto b = model.plan(p, p.nextRobot(), o);
        REQUIRE(a.has_value() == b.has_value());
        if (!a) continue;
        CHECK(a->drop_end == b->drop_end);
        CHECK(a->lift == b->lift);
        DecisionState sa = s, pb = p;
        model.apply(sa, *a);
        model.apply(pb, *b);
        CHECK(encoded(codec, sa) == encoded(codec, pb));
      }
    }
  }
}

TEST_CASE("StateTable: stores each distinct encoding once, across chunk and index growth", "[search]") {
  StateTable table;
  std::vector<std::vector<std::uint64_t>> states;
  // Enough states of varying length to move the arena and the nodes from malloc to mapped pages
  // (1 MiB) and to remap them, and to double the index (4096 slots) several times.
  for (std::uint64_t i = 0; i < 300000; ++i) {
    std::vector<std::uint64_t> w(1 + i % 7);
    for (std::size_t j = 0; j < w.size(); ++j) w[j] = i * 0x9E3779B97F4A7C15ULL + j;
    states.push_back(std::move(w));
  }
  std::size_t bytes = table.bytes();
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& w = states[i];
    const auto len = static_cast<std::uint32_t>(w.size());
    const std::size_t mayGrow = table.insertGrowthBytes(len);
    const std::uint32_t id =
        table.insert(w.data(), len, StateCodec::hash(w.data(), len), i ? i - 1 : StateTable::kNoParent,
                     i % 7 == 3 ? -1 : static_cast<int>(i % 100));  // kIdle too
    REQUIRE(id == i);
    CHECK(table.bytes() <= bytes + mayGrow);
    bytes = table.bytes();
  }
  CHECK(table.size() == states.size());
  // Every state is found again (kPresent) and its record is intact after all the growth.
  for (std::size_t i = 0; i < states.size(); i += 997) {
    const auto& w = states[i];
    const auto len = static_cast<std::uint32_t>(w.size());
    CHECK(table.insert(w.data(), len, StateCodec::hash(w.data(), len), 0, 0) == StateTable::kPresent);
    const auto id = static_cast<std::uint32_t>(i);
    CHECK(table.node(id).length() == len);
    CHECK(table.node(id).action() == (i % 7 == 3 ? -1 : static_cast<int>(i % 100)));
    CHECK(table.node(id).parent == (i ? i - 1 : StateTable::kNoParent));
    CHECK(std::equal(w.begin(), w.end(), table.words(id)));
  }
  CHECK(table.size() == states.size());
}

TEST_CASE("StateTable: equal hash tags with different words are different states", "[search]") {
  StateTable table;
  const std::uint64_t a[2] = {1, 2}, b[2] = {1, 3}, c[1] = {1};
  const std::uint64_t sameHash = 42;  // forced collision: only the words can tell them apart
  CHECK(table.insert(a, 2, sameHash, StateTable::kNoParent, 0) == 0);
  CHECK(table.insert(b, 2, sameHash, 0, 1) == 1);
  CHECK(table.insert(c, 1, sameHash, 0, 2) == 2);
  CHECK(table.insert(a, 2, sameHash, 0, 3) == StateTable::kPresent);
  CHECK(table.insert(b, 2, sameHash, 0, 3) == StateTable::kPresent);
  CHECK(table.size() == 3);
}
