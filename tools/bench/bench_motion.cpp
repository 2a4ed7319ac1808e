// bench_motion: time per motion-cost query d(o, S) and the cache's hit rate
// over the sets a subset DP visits. Prints two markdown tables:
//  1. generated cluttered rooms, n = 10, 25, 50: DP-like walks (start with every object present,
//     query d(o, S) for every o in S, remove a random reachable object, repeat until empty), as
//     the DP, A* and MCTS planners visit states. Per query: the bare oracle (no cache), the cache
//     cold (a fresh cache fed the walk: misses and hits as they come) and warm (the same queries
//     again on the filled cache); the cold pass's hit rate, its misses and time per miss.
//  2. the full subset DP for n = 10..14: every present set S of the removal closure (the sets
//     reachable from "all present" by removing reachable objects), layer by popcount from the
//     full set down, querying d(o, S) for every o in S: the hit rate the DP itself gets.
// Single thread, timed in CPU time; the cache's concurrency is tested in tests/test_cache.cpp.
//   bench_motion [--n 10,25,50] [--walks 40] [--seeds 1-3] [--dp-n 10-14] [--arc-segments 6]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <ctime>
#include <random>
#include <sstream>
#include <unordered_set>

#include "engine/motion/MotionCostCache.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"

namespace mrcr::bench::bench_motion {

namespace {

using mrcr::bench::ints;
using mrcr::bench::split;

// Timings are this thread's CPU time, not wall time: the machine is shared, and CPU time stays
// meaningful while other jobs run. (So the time per miss is derived here: the cold pass's time
// less its hits at the warm pass's time per query, over its misses. The cache's own miss_seconds
// is wall time.)
struct Clock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};

double secondsSince(double start) { return Clock::now() - start; }

struct Query {
  int o;
  mrcr::ObjectSet present;
};

// The queries of `walks` random removal sequences, in visiting order.
std::vector<Query> walkQueries(const mrcr::MotionOracle& oracle, int walks, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int n = oracle.instance().size();
  std::vector<Query> queries;
  for (int w = 0; w < walks; ++w) {
    mrcr::ObjectSet present = mrcr::ObjectSet::firstN(n);
    while (!present.empty()) {
      std::vector<int> reachable;
      present.forEach([&](int o) {
        queries.push_back({o, present});
        if (oracle.compute(o, present).reachable) reachable.push_back(o);
      });
      if (reachable.empty()) break;  // infeasible; generated rooms never are
      present.reset(reachable[std::uniform_int_distribution<std::size_t>(0, reachable.size() - 1)(rng)]);
    }
  }
  return queries;
}

struct PassFigures {
  double seconds = 0;
  mrcr::MotionCostCache::Stats stats;
};

PassFigures runPass(mrcr::MotionCostCache& cache, const std::vector<Query>& queries) {
  const auto before = cache.stats();
  const auto start = Clock::now();
  double sink = 0;
  for (const Query& q : queries) sink += cache.query(q.o, q.present).reachable;
  PassFigures f;
  f.seconds = secondsSince(start);
  f.stats = cache.stats();
  f.stats.hits -= before.hits;
  f.stats.misses -= before.misses;
  f.stats.miss_seconds -= before.miss_seconds;
  if (sink < 0) std::puts("");  // keeps the loop from being optimised away
  return f;
}

mrcr::OracleOptions oracleOptions;  // --arc-segments

void walkTable(const std::vector<int>& ns, const std::vector<int>& seeds, int walks) {
  std::printf("## d(o, S) over DP-like walks (cluttered, %d walks per room, single thread)\n\n", walks);
  std::printf(
      "| n | rooms | queries | oracle us/query | cold us/query | warm us/query | cold hit rate | misses | us/miss | "
      "cache entries |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : ns) {
    double oracle_s = 0, cold_s = 0, warm_s = 0, miss_s = 0;  // CPU seconds
    std::uint64_t queries = 0, hits = 0, misses = 0, entries = 0;
    for (int seed : seeds) {
      const mrcr::Instance inst = mrcr::generateInstance({mrcr::LayoutKind::Cluttered, n,
                                                          static_cast<std::uint64_t>(seed), mrcr::ExitWidth::Narrow})
                                      .instance;
      const mrcr::MotionOracle oracle(inst, oracleOptions);
      const std::vector<Query> qs = walkQueries(oracle, walks, static_cast<std::uint64_t>(seed));
      {
        // The walk above already built the graph's lazy edge lists, so the bare-oracle time is the
        // steady state a long search sees, not the first query's set-up.
        const auto start = Clock::now();
        double sink = 0;
        for (const Query& q : qs) sink += oracle.compute(q.o, q.present).length;
        oracle_s += secondsSince(start);
        if (sink < 0) std::puts("");
      }
      mrcr::MotionCostCache cache(oracle);
      const PassFigures cold = runPass(cache, qs);
      const PassFigures warm = runPass(cache, qs);
      cold_s += cold.seconds;
      warm_s += warm.seconds;
      queries += qs.size();
      hits += cold.stats.hits;
      misses += cold.stats.misses;
      const double warm_per_query = warm.seconds / static_cast<double>(qs.size());
      miss_s += cold.seconds - static_cast<double>(cold.stats.hits) * warm_per_query;
      entries += cache.stats().entries;
    }
    const double q = static_cast<double>(queries);
    std::printf("| %d | %zu | %llu | %.2f | %.2f | %.3f | %.4f | %llu | %.1f | %llu |\n", n, seeds.size(),
                static_cast<unsigned long long>(queries), 1e6 * oracle_s / q, 1e6 * cold_s / q, 1e6 * warm_s / q,
                static_cast<double>(hits) / q, static_cast<unsigned long long>(misses),
                misses ? 1e6 * miss_s / static_cast<double>(misses) : 0.0, static_cast<unsigned long long>(entries));
    std::fflush(stdout);
  }
  std::printf("\n");
}

void dpTable(const std::vector<int>& ns, int seed) {
  std::printf("## Full subset DP over the removal closure (cluttered seed %d, single thread)\n\n", seed);
  std::printf(
      "| n | sets visited | queries (each (o, S) once) | misses | hit rate | cache entries | us/query | total s |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int n : ns) {
    const mrcr::Instance inst = mrcr::generateInstance({mrcr::LayoutKind::Cluttered, n,
                                                        static_cast<std::uint64_t>(seed), mrcr::ExitWidth::Narrow})
                                    .instance;
    const mrcr::MotionOracle oracle(inst, oracleOptions);
    mrcr::MotionCostCache cache(oracle);
    // Layer by layer from the full set down: the next layer is every S - o with o reachable in S.
    std::vector<mrcr::ObjectSet> layer{mrcr::ObjectSet::firstN(n)};
    std::uint64_t sets = 0, queries = 0;
    const auto start = Clock::now();
    while (!layer.empty()) {
      std::unordered_set<mrcr::ObjectSet, mrcr::ObjectSetHash> next;
      for (const mrcr::ObjectSet& s : layer) {
        ++sets;
        s.forEach([&](int o) {
          ++queries;
          if (cache.query(o, s).reachable) next.insert(s.without(o));
        });
      }
      next.erase(mrcr::ObjectSet());
      layer.assign(next.begin(), next.end());
    }
    const double seconds = secondsSince(start);
    const auto st = cache.stats();
    std::printf("| %d | %llu | %llu | %llu | %.4f | %llu | %.2f | %.2f |\n", n, static_cast<unsigned long long>(sets),
                static_cast<unsigned long long>(queries), static_cast<unsigned long long>(st.misses), st.hitRate(),
                static_cast<unsigned long long>(st.entries), 1e6 * seconds / static_cast<double>(queries), seconds);
    std::fflush(stdout);
  }
  std::printf("\n");
}

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"Benchmark the motion-cost oracle and its cache"};
  std::string ns = "10,25,50", seeds = "1-3", dp_ns = "10-14";
  int walks = 40, dp_seed = 1;
  app.add_option("--n", ns, "object counts of the walk table")->capture_default_str();
  app.add_option("--seeds", seeds, "cluttered seeds per n (walk table)")->capture_default_str();
  app.add_option("--walks", walks, "random removal sequences per room")->capture_default_str();
  app.add_option("--dp-n", dp_ns, "object counts of the full-DP table (empty: skip)")->capture_default_str();
  app.add_option("--dp-seed", dp_seed, "cluttered seed of the full-DP table")->capture_default_str();
  app.add_option("--arc-segments", oracleOptions.arc_segments, "oracle polygon edges per quarter circle")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::printf("oracle: %d polygon edges per quarter circle\n\n", oracleOptions.arc_segments);
  walkTable(ints(ns), ints(seeds), walks);
  if (!dp_ns.empty()) dpTable(ints(dp_ns), dp_seed);
  return 0;
}

}  // namespace mrcr::bench::bench_motion

MRCR_BENCH_PROGRAM(bench_motion, mrcr::bench::bench_motion::benchMain)
