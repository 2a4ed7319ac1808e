// ObjectSet: a set of object indices with no upper bound on n (the paper's sets S, O_NA, O_sub;
// MODEL.md "Instance" puts no cap on the number of objects).
//
// Design: the split between "no cap" and "fixed width".
//  - The first kInlineBits = 256 objects live in four inline words; objects beyond them in a heap
//    extension that exists only once such an object is added. So every set of an instance with
//    n <= 256 is exactly what this type was before (four words, no allocation when copied,
//    hashed or compared), and the model, the loader, the oracle, the cache and the heuristic
//    planners (greedy, mcts, lower bounds) handle thousands of objects with the same code.
//  - The exact planners keep fixed-width encodings where they need them: the subset DP tables
//    (dp, dp-pareto) index subsets by one 64-bit mask (kMaxSubsetDpObjects), A*'s StateCodec
//    stores the unassigned set as ceil(n/64) raw words and decodes into the inline words, the
//    single-robot DP (crp-dp, T1) memoises inline sets. Each refuses an instance wider than it
//    (PlannerCapabilities::max_objects, checked by `mrcr solve` before anything runs), so their hot
//    paths never touch the heap extension.
// Not boost::dynamic_bitset: it always allocates, which the exact planners' per-state copies
// and per-lookup cache keys cannot afford, and it has no small-buffer variant.
// Invariant: words beyond the last set bit may be zero in either part; equality and hashing
// ignore trailing zero words, so equal sets hash alike whatever their storage.
#pragma once
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

namespace mrcr {

class ObjectSet {
 public:
  static constexpr int kInlineWords = 4;
  static constexpr int kInlineBits = kInlineWords * 64;  // objects that never touch the heap

  ObjectSet() = default;
  ObjectSet(const ObjectSet& o) : w_(o.w_) { copyExtension(o); }
  ObjectSet(ObjectSet&& o) noexcept : w_(o.w_), extra_(o.extra_), ext_(std::move(o.ext_)) { o.extra_ = 0; }
  ObjectSet& operator=(const ObjectSet& o) {
    if (this != &o) {
      w_ = o.w_;
      copyExtension(o);
    }
    return *this;
  }
  ObjectSet& operator=(ObjectSet&& o) noexcept {
    w_ = o.w_;
    extra_ = o.extra_;
    ext_ = std::move(o.ext_);
    o.extra_ = 0;
    return *this;
  }
  ~ObjectSet() = default;

  static ObjectSet firstN(int n) {
    ObjectSet s;
    for (int w = 0; n > 0; ++w, n -= 64) s.setWord(w, n >= 64 ? ~0ULL : ((1ULL << n) - 1));
    return s;
  }
  static ObjectSet fromMask(std::uint64_t m) {
    ObjectSet s;
    s.w_[0] = m;
    return s;
  }

  bool test(int i) const { return (word(i >> 6) >> (i & 63)) & 1ULL; }
  void set(int i) { mutableWord(i >> 6) |= 1ULL << (i & 63); }
  void reset(int i) {
    if ((i >> 6) < words()) mutableWord(i >> 6) &= ~(1ULL << (i & 63));
  }
  ObjectSet with(int i) const {
    ObjectSet s = *this;
    s.set(i);
    return s;
  }
  ObjectSet without(int i) const {
    ObjectSet s = *this;
    s.reset(i);
    return s;
  }

  int count() const {
    int c = 0;
    for (auto w : w_) c += std::popcount(w);
    for (std::uint32_t i = 0; i < extra_; ++i) c += std::popcount(ext_[i]);
    return c;
  }
  bool empty() const {
    for (auto w : w_)
      if (w) return false;
    for (std::uint32_t i = 0; i < extra_; ++i)
      if (ext_[i]) return false;
    return true;
  }
  bool containsAll(const ObjectSet& o) const {
    for (int i = 0; i < kInlineWords; ++i)
      if (o.w_[i] & ~w_[i]) return false;
    for (std::uint32_t i = 0; i < o.extra_; ++i)
      if (o.ext_[i] & ~extraWord(i)) return false;
    return true;
  }
  bool intersects(const ObjectSet& o) const {
    for (int i = 0; i < kInlineWords; ++i)
      if (w_[i] & o.w_[i]) return true;
    for (std::uint32_t i = 0, m = std::min(extra_, o.extra_); i < m; ++i)
      if (ext_[i] & o.ext_[i]) return true;
    return false;
  }
  std::uint64_t low64() const { return w_[0]; }
  // Raw 64-bit words, for compact encodings (parallel/StateCodec.hpp). Reading past the
  // stored words gives 0; writing past them grows the set.
  int words() const { return kInlineWords + static_cast<int>(extra_); }
  std::uint64_t word(int w) const {
    return w < kInlineWords ? w_[w] : extraWord(static_cast<std::uint32_t>(w - kInlineWords));
  }
  void setWord(int w, std::uint64_t bits) {
    if (w < kInlineWords || bits || w < words()) mutableWord(w) = bits;
  }

  ObjectSet operator&(const ObjectSet& o) const {
    ObjectSet s = *this;
    s &= o;
    return s;
  }
  ObjectSet operator|(const ObjectSet& o) const {
    ObjectSet s = *this;
    s |= o;
    return s;
  }
  ObjectSet operator-(const ObjectSet& o) const {
    ObjectSet s = *this;
    s -= o;
    return s;
  }
  ObjectSet& operator&=(const ObjectSet& o) {
    for (int i = 0; i < kInlineWords; ++i) w_[i] &= o.w_[i];
    for (std::uint32_t i = 0; i < extra_; ++i) ext_[i] &= o.extraWord(i);
    return *this;
  }
  ObjectSet& operator|=(const ObjectSet& o) {
    for (int i = 0; i < kInlineWords; ++i) w_[i] |= o.w_[i];
    if (o.extra_ > extra_) grow(o.extra_);
    for (std::uint32_t i = 0; i < o.extra_; ++i) ext_[i] |= o.ext_[i];
    return *this;
  }
  ObjectSet& operator-=(const ObjectSet& o) {
    for (int i = 0; i < kInlineWords; ++i) w_[i] &= ~o.w_[i];
    for (std::uint32_t i = 0, m = std::min(extra_, o.extra_); i < m; ++i) ext_[i] &= ~o.ext_[i];
    return *this;
  }
  bool operator==(const ObjectSet& o) const {
    // The inline words XOR-ed word by word, not std::array's ==: that compiles to a memcmp call,
    // and the memos of the motion-cost cache and the bounds compare sets at every lookup.
    std::uint64_t diff = 0;
    for (int i = 0; i < kInlineWords; ++i) diff |= w_[i] ^ o.w_[i];
    return diff == 0 && ((extra_ | o.extra_) == 0 || extraEqual(o));
  }

  // Calls f(i) for every member in increasing order.
  template <class F>
  void forEach(F&& f) const {
    for (int w = 0; w < kInlineWords; ++w)
      for (std::uint64_t b = w_[w]; b; b &= b - 1) f(w * 64 + std::countr_zero(b));
    for (std::uint32_t w = 0; w < extra_; ++w)
      for (std::uint64_t b = ext_[w]; b; b &= b - 1) f((kInlineWords + static_cast<int>(w)) * 64 + std::countr_zero(b));
  }

  // Each inline word times an odd constant of its own, the four products XOR-ed, then one
  // xor-shift-multiply round: four independent multiplies instead of a chain of four rounds, and
  // the memos of the motion-cost cache and the bounds hash a set at nearly every lookup. Equal
  // sets hash equally whatever their extra words' capacity (trailing zero words are skipped).
  std::size_t hash() const {
    std::uint64_t h = (w_[0] * 0x9E3779B97F4A7C15ULL) ^ (w_[1] * 0xC2B2AE3D27D4EB4FULL) ^
                      (w_[2] * 0x165667B19E3779F9ULL) ^ (w_[3] * 0xD6E8FEB86659FD93ULL);
    if (extra_ > 0) h = extraHash(h);
    h ^= h >> 32;
    h *= 0xBF58476D1CE4E5B9ULL;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }

 private:
  // The words beyond the inline ones (out of line: rare, and it kept == from being inlined).
  [[gnu::noinline]] bool extraEqual(const ObjectSet& o) const {
    for (std::uint32_t i = 0, m = std::max(extra_, o.extra_); i < m; ++i)
      if (extraWord(i) != o.extraWord(i)) return false;
    return true;
  }

  [[gnu::noinline]] std::uint64_t extraHash(std::uint64_t h) const {
    std::uint32_t used = extra_;
    while (used > 0 && ext_[used - 1] == 0) --used;
    for (std::uint32_t i = 0; i < used; ++i) h = (h ^ ext_[i]) * 0x94D049BB133111EBULL + i;
    return h;
  }

  std::uint64_t extraWord(std::uint32_t i) const { return i < extra_ ? ext_[i] : 0; }
  std::uint64_t& mutableWord(int w) {
    if (w < kInlineWords) return w_[w];
    const auto i = static_cast<std::uint32_t>(w - kInlineWords);
    if (i >= extra_) grow(std::max(i + 1, extra_ * 2));
    return ext_[i];
  }
  void grow(std::uint32_t extra) {
    auto bigger = std::make_unique<std::uint64_t[]>(extra);  // zero-filled
    std::copy_n(ext_.get(), extra_, bigger.get());
    ext_ = std::move(bigger);
    extra_ = extra;
  }
  void copyExtension(const ObjectSet& o) {
    if (o.extra_ == 0) {
      if (extra_) std::fill_n(ext_.get(), extra_, 0);
      return;
    }
    if (extra_ < o.extra_) {
      ext_ = std::make_unique_for_overwrite<std::uint64_t[]>(o.extra_);
      extra_ = o.extra_;
    }
    std::copy_n(o.ext_.get(), o.extra_, ext_.get());
    std::fill(ext_.get() + o.extra_, ext_.get() + extra_, 0);
  }

  std::array<std::uint64_t, kInlineWords> w_{};
  std::uint32_t extra_ = 0;               // words in ext_
  std::unique_ptr<std::uint64_t[]> ext_;  // objects kInlineBits and up
};

struct ObjectSetHash {
  std::size_t operator()(const ObjectSet& s) const { return s.hash(); }
};

}  // namespace mrcr
