// ObjectSet: a fixed-width bitset of object indices (the paper's sets S, O_NA, O_sub).
// Fixed width (not boost::dynamic_bitset) so that sets are trivially copyable, hash in four
// words and live inside dense tables and lock-free structures without allocation.
#pragma once
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace mrcr {

inline constexpr int kMaxObjects = 256;  // the loader rejects larger instances with a clear error

class ObjectSet {
 public:
  static constexpr int kWords = kMaxObjects / 64;

  constexpr ObjectSet() = default;
  static ObjectSet firstN(int n) {
    ObjectSet s;
    for (int w = 0; w < kWords && n > 0; ++w, n -= 64) s.w_[w] = n >= 64 ? ~0ULL : ((1ULL << n) - 1);
    return s;
  }
  static ObjectSet fromMask(std::uint64_t m) { ObjectSet s; s.w_[0] = m; return s; }

  bool test(int i) const { return (w_[i >> 6] >> (i & 63)) & 1ULL; }
  void set(int i) { w_[i >> 6] |= 1ULL << (i & 63); }
  void reset(int i) { w_[i >> 6] &= ~(1ULL << (i & 63)); }
  ObjectSet with(int i) const { ObjectSet s = *this; s.set(i); return s; }
  ObjectSet without(int i) const { ObjectSet s = *this; s.reset(i); return s; }

  int count() const { int c = 0; for (auto w : w_) c += std::popcount(w); return c; }
  bool empty() const { for (auto w : w_) if (w) return false; return true; }
  bool containsAll(const ObjectSet& o) const { return (*this & o) == o; }
  bool intersects(const ObjectSet& o) const { return !(*this & o).empty(); }
  std::uint64_t low64() const { return w_[0]; }
  // Raw 64-bit words, for compact encodings (engine/search/StateCodec.hpp).
  std::uint64_t word(int w) const { return w_[w]; }
  void setWord(int w, std::uint64_t bits) { w_[w] = bits; }

  ObjectSet operator&(const ObjectSet& o) const { ObjectSet s; for (int i = 0; i < kWords; ++i) s.w_[i] = w_[i] & o.w_[i]; return s; }
  ObjectSet operator|(const ObjectSet& o) const { ObjectSet s; for (int i = 0; i < kWords; ++i) s.w_[i] = w_[i] | o.w_[i]; return s; }
  ObjectSet operator-(const ObjectSet& o) const { ObjectSet s; for (int i = 0; i < kWords; ++i) s.w_[i] = w_[i] & ~o.w_[i]; return s; }
  ObjectSet& operator&=(const ObjectSet& o) { return *this = *this & o; }
  ObjectSet& operator|=(const ObjectSet& o) { return *this = *this | o; }
  ObjectSet& operator-=(const ObjectSet& o) { return *this = *this - o; }
  bool operator==(const ObjectSet&) const = default;

  // Calls f(i) for every member in increasing order.
  template <class F> void forEach(F&& f) const {
    for (int w = 0; w < kWords; ++w)
      for (std::uint64_t b = w_[w]; b; b &= b - 1) f(w * 64 + std::countr_zero(b));
  }

  std::size_t hash() const {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (auto w : w_) { h ^= w + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2); h *= 0xBF58476D1CE4E5B9ULL; }
    return static_cast<std::size_t>(h ^ (h >> 31));
  }

 private:
  std::array<std::uint64_t, kWords> w_{};
};

struct ObjectSetHash { std::size_t operator()(const ObjectSet& s) const { return s.hash(); } };

}  // namespace mrcr
