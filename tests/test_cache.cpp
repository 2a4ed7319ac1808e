// MotionCostCache: cached answers equal fresh oracle answers under concurrent use, and repeated
// or care-equivalent queries hit (engine/motion/MotionCostCache).
#include <catch2/catch.hpp>
#include <random>
#include <thread>
#include <vector>

#include "engine/motion/MotionCostCache.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/TestInstances.hpp"

using namespace mrcr;

namespace {

// f(i) for i in [0, n) on four plain threads taking every fourth index, so neighbouring
// queries (and the repeated second half) run at the same time. Plain threads rather than TBB:
// ThreadSanitizer sees all of their synchronisation, so the cache itself is what it checks.
template <class F>
void forEachConcurrently(std::size_t n, const F& f) {
  constexpr std::size_t kThreads = 4;
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < n; i += kThreads) f(i);
    });
  for (std::thread& th : threads) th.join();
}

struct Query {
  int o;
  ObjectSet present;
};

std::vector<Query> randomQueries(const Instance& inst, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, inst.size() - 1);
  std::uniform_real_distribution<double> keep(0.3, 0.95);
  std::vector<Query> queries;
  for (int q = 0; q < count; ++q) {
    const double p = keep(rng);
    std::bernoulli_distribution coin(p);
    ObjectSet s;
    for (int i = 0; i < inst.size(); ++i)
      if (coin(rng)) s.set(i);
    const int o = pick(rng);
    queries.push_back({o, s.with(o)});
  }
  return queries;
}

}  // namespace

TEST_CASE("concurrent cached answers equal fresh computations", "[cache][parallel]") {
  const Instance inst = test::randomCluttered(24, 21);
  const MotionOracle oracle(inst);
  MotionCostCache cache(oracle);
  // Repeat the query list so that threads race on the same misses and then hit.
  std::vector<Query> queries = randomQueries(inst, 300, 4);
  const std::vector<Query> again = queries;
  queries.insert(queries.end(), again.begin(), again.end());
  std::vector<const MotionResult*> answers(queries.size());
  forEachConcurrently(queries.size(),
                      [&](std::size_t i) { answers[i] = &cache.query(queries[i].o, queries[i].present); });
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const MotionResult fresh = oracle.compute(queries[i].o, queries[i].present);
    REQUIRE(answers[i]->reachable == fresh.reachable);
    if (fresh.reachable) REQUIRE(answers[i]->length == fresh.length);
  }
  const auto stats = cache.stats();
  CHECK(stats.hits + stats.misses == queries.size());
  // Two threads may miss the same key at once (both compute, one answer is kept), so how many
  // of the repeated queries hit depends on timing; once the parallel phase is over, all do.
  CHECK(stats.entries <= stats.misses);
  CHECK(stats.entries > 0);
  for (const Query& q : queries) cache.query(q.o, q.present);
  const auto after = cache.stats();
  CHECK(after.misses == stats.misses);
  CHECK(after.hits == stats.hits + queries.size());
}

TEST_CASE("a cached answer serves sets that differ outside its care mask", "[cache]") {
  Instance inst = test::emptyInstance();
  test::addObject(inst, {5, 3}, 0.6, 0.3);    // 0: near home
  test::addObject(inst, {8.5, 9}, 0.6, 0.3);  // 1: far behind the target
  test::addObject(inst, {1, 9}, 0.6, 0.3);    // 2: far away
  const MotionOracle oracle(inst);
  MotionCostCache cache(oracle);
  const MotionResult& first = cache.query(0, ObjectSet::firstN(3));
  REQUIRE(first.reachable);
  REQUIRE_FALSE(first.care.test(2));
  const MotionResult& second = cache.query(0, ObjectSet::firstN(2));
  CHECK(&second == &first);
  const auto stats = cache.stats();
  CHECK(stats.hits == 1);
  CHECK(stats.misses == 1);
  CHECK(stats.hitRate() == Approx(0.5));
  CHECK(stats.miss_seconds > 0);
}

TEST_CASE("concurrent cached answers are exact on a cluttered room where most sets block", "[cache][parallel]") {
  // Unreachable answers are cached by certificate ("S contains B"), reachable ones by care mask
  // levels; mostly-full sets make both kinds common, and threads race on the same misses.
  const Instance inst = generateInstance({LayoutKind::Pile, 20, 7, ExitWidth::Narrow}).instance;
  const MotionOracle oracle(inst);
  MotionCostCache cache(oracle);
  std::mt19937_64 rng(8);
  std::vector<Query> queries;
  for (int q = 0; q < 400; ++q) {
    std::bernoulli_distribution coin(q % 2 ? 0.9 : 0.6);
    ObjectSet s;
    for (int i = 0; i < inst.size(); ++i)
      if (coin(rng)) s.set(i);
    queries.push_back({std::uniform_int_distribution<int>(0, inst.size() - 1)(rng), s});
  }
  const std::vector<Query> again = queries;
  queries.insert(queries.end(), again.begin(), again.end());
  std::vector<const MotionResult*> answers(queries.size());
  forEachConcurrently(queries.size(),
                      [&](std::size_t i) { answers[i] = &cache.query(queries[i].o, queries[i].present); });
  int unreachable = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const MotionResult fresh = oracle.compute(queries[i].o, queries[i].present);
    REQUIRE(answers[i]->reachable == fresh.reachable);
    if (fresh.reachable) REQUIRE(answers[i]->length == fresh.length);
    unreachable += !fresh.reachable;
  }
  CHECK(unreachable > 100);
  CHECK(unreachable < static_cast<int>(queries.size()) - 100);
  const auto stats = cache.stats();
  CHECK(stats.hits + stats.misses == queries.size());
  CHECK(stats.entries <= stats.misses);
}
