// MotionCostCache: lazy shared cache of d(o, S) keyed by care masks.
// An answer is valid for every S' with (S' & care) == (S & care) (engine/motion/CareMask.hpp).
// Per object two structures that readers search without a lock (writers add under a per-object
// mutex):
//  - unreachable answers, as their certificates B (B is part of S, so the condition reads
//    "S' contains B"), in a CertificateList (packed words, tested newest first). They get a list
//    of their own because certificates are nearly all distinct: as "levels" below they made
//    hundreds of levels per object and every lookup paid one hash probe per level (bench_motion,
//    n = 25: 916 certificate levels against 39 reachable ones);
//  - reachable answers, in "levels" (a lock-free singly linked list, newest first): one per
//    distinct care mask (the ellipse masks take at most n + 1 values per object), each a
//    concurrent map (S & care) -> answer.
// Two threads may compute the same miss at once; both answers are equal, the first one kept
// (an unreachable one is looked for again under the lock among the certificates added since the
// lookup's own search, so the list is searched whole once per miss, not twice).
// A lookup probes the levels before it walks the certificates: a reachable and an unreachable
// answer can never both hold for one set, so the order changes no answer, and the levels are a
// few hash probes where the certificates of a cluttered room are thousands (a several-exit DP
// over subsets spent most of its time walking them for objects that were reachable).
// In front of both, each thread keeps a direct-mapped memo of exact queries, a row of answers per
// set S (RowMemo below): a search asks the same (o, S) again and again (every state with the
// same unassigned set asks it for each object), and walking the certificate list and one hash
// probe per level for each of them was most of the hit path's cost. Answers never move or die before their cache, and
// each cache has a serial number that the memo checks, so an entry can never point into another (or a destroyed) cache.
// Several exits: the per-object lists are per (object, exit), slot o * E + e, so with one exit
// every slot, hash and memo key is the one it always was. Returns (grasp point -> a chosen home)
// are kept in levels of their own per (approach answer, exit): the approach answer fixes the
// object and the grasp point, and a return's care mask is its ellipse (CareMask.hpp, pathCare);
// unreachable returns go to a certificate list of their own, as unreachable approaches do (a
// DP over every subset meets thousands of them, and one level per certificate made every return
// lookup walk them all: 64% of the several-exit T1's time on cluttered-n16-s1-e2).
#include "engine/motion/MotionCostCache.hpp"

#include <tbb/concurrent_unordered_map.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <deque>
#include <mutex>
#include <vector>

#include "engine/motion/CertificateList.hpp"

namespace mrcr {

namespace {

struct Level {
  explicit Level(const ObjectSet& c, const Level* n) : care(c), next(n) {}
  const ObjectSet care;
  const Level* const next;
  // Nodes never move, so references to stored answers stay valid.
  mutable tbb::concurrent_unordered_map<ObjectSet, MotionResult, ObjectSetHash> answers;
};

std::atomic<std::uint64_t> nextSerial{1};

struct ObjectLevels {
  explicit ObjectLevels(int objects) : blocked(objects) {}
  std::atomic<const Level*> head{nullptr};
  CertificateList blocked;
  std::mutex adding;
};

struct ReturnKey {
  const MotionResult* approach;
  int exit;
  bool operator==(const ReturnKey&) const = default;
};
// Mixed (splitmix64's finaliser): answers are aligned heap nodes, so a raw pointer's low bits are
// nearly constant, and tbb::concurrent_unordered_map picks buckets by the low bits: unmixed, a
// DP over every subset walked one bucket chain of thousands of keys per return lookup.
struct ReturnKeyHash {
  std::size_t operator()(const ReturnKey& k) const {
    std::uint64_t h = reinterpret_cast<std::uintptr_t>(k.approach) ^ (static_cast<std::uint64_t>(k.exit) << 48);
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBULL;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

}  // namespace

struct MotionCostCache::Impl {
  Impl(int n, int exit_count)
      : objects(n), exits(exit_count), serial(nextSerial.fetch_add(1, std::memory_order_relaxed)) {
    for (std::size_t i = 0; i < std::size_t(n) * exit_count; ++i) per_object.emplace_back(n);
  }
  ~Impl() {
    for (ObjectLevels& levels : per_object) release(levels);
    for (auto& entry : returns) release(*entry.second);
  }
  static void release(ObjectLevels& levels) {
    for (const Level* l = levels.head.load(); l;) {
      const Level* next = l->next;
      delete l;
      l = next;
    }
  }

  // The answer kept for an unreachable miss: an equivalent one another thread stored meanwhile
  // (among the certificates past the `searched` ones the caller's lookup tested), or this one.
  const MotionResult& addBlocked(ObjectLevels& levels, const ObjectSet& present, MotionResult computed,
                                 std::size_t searched) {
    std::lock_guard lock(levels.adding);
    if (const MotionResult* b = levels.blocked.find(present, searched, levels.blocked.size())) return *b;
    entries.fetch_add(1, std::memory_order_relaxed);
    return levels.blocked.add(std::move(computed));
  }

  const Level& levelFor(ObjectLevels& levels, const ObjectSet& care) {
    std::lock_guard lock(levels.adding);
    const Level* head = levels.head.load(std::memory_order_acquire);
    for (const Level* l = head; l; l = l->next)
      if (l->care == care) return *l;
    const Level* added = new Level(care, head);
    levels.head.store(added, std::memory_order_release);
    return *added;
  }

  // Hits are counted in cache-line-sized shards picked by thread: one shared counter would be
  // written by every query of every thread, and that line bouncing between cores cost parallel
  // A* a sizeable share of its speedup. A shard has one writer up to kHitShards threads, so a hit
  // is a relaxed load and store, not a locked add (a full barrier on x86, some twenty cycles at
  // each of the twenty-odd queries of an A* expansion); beyond, threads sharing a shard may lose
  // a count of this statistic. Misses are rare and stay plain atomics.
  struct alignas(64) HitShard {
    std::atomic<std::uint64_t> n{0};
    void count() { n.store(n.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed); }
  };
  static constexpr std::size_t kHitShards = 64;
  static std::size_t shardOfThisThread() {
    static std::atomic<std::size_t> next{0};
    thread_local const std::size_t shard = next.fetch_add(1, std::memory_order_relaxed) % kHitShards;
    return shard;
  }

  // The shared structure's answer (no memo).
  const MotionResult& lookup(const MotionOracle& oracle, int o, const ObjectSet& present, int exit);

  const int objects, exits;
  std::deque<ObjectLevels> per_object;  // slot o * exits + e (a deque: the mutexes cannot move)
  // Per (approach answer, exit): the return levels (only their `head` and `adding` are used).
  tbb::concurrent_unordered_map<ReturnKey, std::unique_ptr<ObjectLevels>, ReturnKeyHash> returns;
  std::mutex adding_return;
  const std::uint64_t serial;  // unique per cache in this process (the memos' key)
  HitShard hits[kHitShards];
  std::atomic<std::uint64_t> misses{0}, miss_nanoseconds{0}, entries{0};
};

MotionCostCache::MotionCostCache(const MotionOracle& oracle)
    : oracle_(oracle), impl_(std::make_unique<Impl>(oracle.instance().size(), oracle.exitCount())) {}

MotionCostCache::~MotionCostCache() = default;

namespace {

// The per-thread memo in front of the shared structure (see the file's header): rows keyed by
// present set, direct-mapped by the set's hash, each the answers of every (object, exit) slot
// asked with that set. One A* state's children ask every object against one or two sets, and
// the states with the same objects left ask them again: a row is found once per set, not once
// per object (the memo it replaced, per (object, set), hashed the set and loaded a slot that was
// rarely in L1 at each of the fifty queries of an expansion), and the same bytes hold the answers
// of five times as many sets.
class RowMemo {
 public:
  // The answer slot of `slot` in the row of `present` for the cache `serial` (nullptr: not asked
  // yet; the caller stores the answer there).
  const MotionResult*& find(std::uint64_t serial, std::size_t width, std::size_t slot, const ObjectSet& present) {
    if (serial != serial_ || width != width_) reset(serial, width);
    if (keys_[last_] == present) return answers_[last_ * width_ + slot];  // the usual case
    const std::size_t row = present.hash() & (keys_.size() - 1);
    if (!(keys_[row] == present)) {
      keys_[row] = present;
      std::fill_n(answers_.begin() + static_cast<std::ptrdiff_t>(row * width_), width_, nullptr);
    }
    last_ = row;
    return answers_[row * width_ + slot];
  }

 private:
  void reset(std::uint64_t serial, std::size_t width) {
    // At most 2 MiB of answers per thread (scattered-n22 ran 1 % faster than with 512 KiB), 64
    // rows at least (instances of thousands of objects), 2^14 at most.
    constexpr std::size_t kAnswerBytes = std::size_t{2} << 20, kPointer = sizeof(std::uintptr_t);
    std::size_t rows = 64;
    while (rows * 2 * width * kPointer <= kAnswerBytes && rows < (std::size_t{1} << 14)) rows *= 2;
    serial_ = serial;
    width_ = width;
    // An empty key set cannot be told from a real empty present set: every row starts with the
    // empty set and no answers, which is what it is.
    keys_.assign(rows, ObjectSet{});
    answers_.assign(rows * width, nullptr);
    last_ = 0;
  }
  std::uint64_t serial_ = 0;
  std::size_t width_ = 0, last_ = 0;
  std::vector<ObjectSet> keys_;  // each row's present set
  std::vector<const MotionResult*> answers_;
};

}  // namespace

const MotionResult& MotionCostCache::query(int o, const ObjectSet& present, int exit) {
  thread_local RowMemo memo;
  const std::size_t width = static_cast<std::size_t>(impl_->objects) * static_cast<std::size_t>(impl_->exits);
  const MotionResult*& known = memo.find(
      impl_->serial, width,
      static_cast<std::size_t>(o) * static_cast<std::size_t>(impl_->exits) + static_cast<std::size_t>(exit), present);
  if (known) {
    impl_->hits[Impl::shardOfThisThread()].count();
    return *known;
  }
  const MotionResult& answer = impl_->lookup(oracle_, o, present, exit);
  known = &answer;
  return answer;
}

MotionCostCache::Nearest MotionCostCache::queryNearest(int o, const ObjectSet& present) {
  Nearest best{&query(o, present, 0), 0};
  for (int e = 1; e < impl_->exits; ++e) {
    const MotionResult& m = query(o, present, e);
    if (m.reachable && (!best.answer->reachable || m.length < best.answer->length)) best = {&m, e};
  }
  return best;
}

const MotionResult& MotionCostCache::queryReturn(const MotionResult& approach, int o, const ObjectSet& present,
                                                 int exit) {
  const ReturnKey key{&approach, exit};
  auto found = impl_->returns.find(key);
  if (found == impl_->returns.end()) {
    std::lock_guard lock(impl_->adding_return);
    found = impl_->returns.find(key);
    if (found == impl_->returns.end())
      found = impl_->returns.emplace(key, std::make_unique<ObjectLevels>(impl_->objects)).first;
  }
  ObjectLevels& levels = *found->second;
  for (const Level* l = levels.head.load(std::memory_order_acquire); l; l = l->next) {
    const auto hit = l->answers.find(present & l->care);
    if (hit != l->answers.end()) {
      impl_->hits[Impl::shardOfThisThread()].count();
      return hit->second;
    }
  }
  const std::size_t searched = levels.blocked.size();
  if (const MotionResult* b = levels.blocked.find(present, 0, searched)) {
    impl_->hits[Impl::shardOfThisThread()].count();
    return *b;
  }
  const auto start = std::chrono::steady_clock::now();
  MotionResult computed = oracle_.computeReturn(o, approach.grasp, present, exit);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  impl_->misses.fetch_add(1, std::memory_order_relaxed);
  impl_->miss_nanoseconds.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count(),
                                    std::memory_order_relaxed);
  if (!computed.reachable) return impl_->addBlocked(levels, present, std::move(computed), searched);
  const Level& level = impl_->levelFor(levels, computed.care);
  const ObjectSet k = present & computed.care;
  const auto [it, inserted] = level.answers.emplace(k, std::move(computed));
  if (inserted) impl_->entries.fetch_add(1, std::memory_order_relaxed);
  return it->second;
}

const MotionResult& MotionCostCache::Impl::lookup(const MotionOracle& oracle, int o, const ObjectSet& present,
                                                  int exit) {
  ObjectLevels& levels = per_object[std::size_t(o) * exits + exit];
  for (const Level* l = levels.head.load(std::memory_order_acquire); l; l = l->next) {
    const auto found = l->answers.find(present & l->care);
    if (found != l->answers.end()) {
      hits[shardOfThisThread()].count();
      return found->second;
    }
  }
  const std::size_t searched = levels.blocked.size();
  if (const MotionResult* b = levels.blocked.find(present, 0, searched)) {
    hits[shardOfThisThread()].count();
    return *b;
  }
  const auto start = std::chrono::steady_clock::now();
  MotionResult computed = oracle.compute(o, present, exit);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  misses.fetch_add(1, std::memory_order_relaxed);
  miss_nanoseconds.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count(),
                             std::memory_order_relaxed);
  if (!computed.reachable) return addBlocked(levels, present, std::move(computed), searched);
  const Level& level = levelFor(levels, computed.care);
  const ObjectSet key = present & computed.care;
  const auto [it, inserted] = level.answers.emplace(key, std::move(computed));
  if (inserted) entries.fetch_add(1, std::memory_order_relaxed);
  return it->second;
}

MotionCostCache::Stats MotionCostCache::stats() const {
  Stats s;
  for (const auto& shard : impl_->hits) s.hits += shard.n.load();
  s.misses = impl_->misses.load();
  s.miss_seconds = static_cast<double>(impl_->miss_nanoseconds.load()) * 1e-9;
  s.entries = impl_->entries.load();
  return s;
}

}  // namespace mrcr
