// SubsetNumbering: the combinatorial number system over the subsets of {0..n-1} of one size
// (colex order), so that the subset DP (paper Sec. IV-B, Alg. 1) can store each popcount layer
// as a dense array indexed by rank: C(n, m) slots for layer m instead of a 2^n table per layer or
// a hash map. Colex order is the numeric order of the masks, so Gosper's hack walks a layer rank
// by rank, and unrank() gives each parallel chunk its first mask.
// Written by hand: it is a few lines of arithmetic that no installed library provides for masks.
#pragma once
#include <array>
#include <bit>
#include <cstdint>

namespace mrcr {

class SubsetNumbering {
 public:
  static constexpr int kMaxElements = 62;  // C(62, 31) < 2^63 keeps every rank and sum in range

  explicit SubsetNumbering(int n) : n_(n) {
    for (int a = 0; a <= kMaxElements; ++a) {
      binom_[a][0] = 1;
      for (int b = 1; b <= a; ++b) binom_[a][b] = binom_[a - 1][b - 1] + (b < a ? binom_[a - 1][b] : 0);
    }
  }

  int elements() const { return n_; }
  // C(a, b), 0 when b > a.
  std::uint64_t binom(int a, int b) const { return b < 0 || b > a ? 0 : binom_[a][b]; }
  std::uint64_t layerSize(int m) const { return binom(n_, m); }

  // Colex rank of `mask` among the masks of its popcount: sum over its members b_1 < ... < b_m
  // of C(b_i, i).
  std::uint64_t rank(std::uint64_t mask) const {
    std::uint64_t r = 0;
    int i = 1;
    for (; mask; mask &= mask - 1, ++i) r += binom_[std::countr_zero(mask)][i];
    return r;
  }

  // The mask of popcount m whose rank is r.
  std::uint64_t unrank(std::uint64_t r, int m) const {
    std::uint64_t mask = 0;
    int c = n_;
    for (int i = m; i >= 1; --i) {
      do --c;
      while (binom(c, i) > r);
      r -= binom(c, i);
      mask |= 1ULL << c;
    }
    return mask;
  }

  // The next mask of the same popcount in numeric (= colex) order (Gosper's hack; the division
  // by the lowest bit is a shift, a 64-bit division took a few per cent of the DP).
  static std::uint64_t next(std::uint64_t mask) {
    const std::uint64_t low = mask & -mask;
    const std::uint64_t ripple = mask + low;
    return ripple | (((mask ^ ripple) >> 2) >> std::countr_zero(mask));
  }

  // The members of `mask` in increasing order (bits[i]) and the rank of mask \ {bits[i]} in the
  // layer below (out[i]); returns the popcount. O(m) for all of them: the members below the
  // removed one keep their position, those above move down by one.
  int predecessorRanks(std::uint64_t mask, int* bits, std::uint64_t* out) const {
    int m = 0;
    for (std::uint64_t b = mask; b; b &= b - 1) bits[m++] = std::countr_zero(b);
    std::uint64_t above = 0;  // sum over l > i of C(b_l, l - 1), positions counted from 1
    for (int i = m - 1; i >= 0; --i) {
      out[i] = above;
      above += binom_[bits[i]][i];
    }
    std::uint64_t below = 0;  // sum over l < i of C(b_l, l)
    for (int i = 0; i < m; ++i) {
      out[i] += below;
      below += binom_[bits[i]][i + 1];
    }
    return m;
  }

  // Moves (bits, out) of predecessorRanks from `mask` to next(mask), given the m bits of
  // `mask`; returns next(mask). The next mask's lowest L bits differ (L = the length of `mask`'s
  // lowest run of ones) and the others keep their position, so only the first L entries are
  // recomputed, and the ranks of the others all move by one difference (the change of the low
  // members' part of the rank): O(L) table reads and m additions, where predecessorRanks reads
  // the table 2m times. A layer in colex order has L = 1 for most masks. Unsigned arithmetic
  // wraps, so the difference may be negative.
  std::uint64_t nextPredecessorRanks(std::uint64_t mask, int m, int* bits, std::uint64_t* out) const {
    const int t = std::countr_zero(mask);
    const int L = std::countr_one(mask >> t);
    // Old: A = sum over j < L - 1 of C(b_j, j + 1) (b_j = t + j), low = A + C(b_(L-1), L).
    std::uint64_t a = 0;
    for (int j = 0; j < L - 1; ++j) a += binom_[t + j][j + 1];
    const std::uint64_t oldLow = a + binom_[t + L - 1][L];
    const std::uint64_t suffix = out[L - 1] - a;  // sum over j >= L of C(b_j, j)
    // New low members: 0 .. L-2, then t + L.
    for (int j = 0; j < L - 1; ++j) bits[j] = j;
    bits[L - 1] = t + L;
    std::uint64_t below = 0;  // sum over j < i of C(b'_j, j + 1)
    for (int i = 0; i < L; ++i) {
      out[i] = below;
      below += binom_[bits[i]][i + 1];
    }
    std::uint64_t above = suffix;  // sum over j > i of C(b'_j, j)
    for (int i = L - 1; i >= 0; --i) {
      out[i] += above;
      above += binom_[bits[i]][i];
    }
    const std::uint64_t delta = below - oldLow;
    for (int i = L; i < m; ++i) out[i] += delta;
    return next(mask);
  }

 private:
  int n_;
  std::array<std::array<std::uint64_t, kMaxElements + 1>, kMaxElements + 1> binom_{};
};

}  // namespace mrcr
