// The several-exit T1's dense fill (SeveralExitDp.hpp): every state, for rooms where nearly every
// set is reached.
#include <algorithm>
#include <array>
#include <bit>

#include "heuristics/SeveralExitDp.hpp"

namespace mrcr {

// The fill of every state, bottom-up in blocks of 2^kBlockBits consecutive masks: a block
// reads only itself and the blocks with one high bit fewer, so the blocks of one high
// popcount run in parallel and every read streams through memory. Where nearly every set is
// reached (a scattered room) this beats the marked fill's scattered reads.
double SeveralExitDp::solveDense() {
  dense_ = true;
  layers_.assign(n_ + 1, {});
  unreachable_.assign(n_ + 1, {});
  reached_.reset();
  const int blockBits = std::min(n_, kBlockBits);
  const int highBits = n_ - blockBits;
  std::vector<std::vector<Mask>> blocks(highBits + 1);
  for (Mask j = 0; j < (Mask{1} << highBits); ++j) blocks[std::popcount(j)].push_back(j);
  blockBits_ = blockBits;
  for (const auto& layer : blocks) {
    phase_ = Phase::Dense;
    blocks_ = &layer;
    runParallel(layer.size());
    widenKeys();
  }
  return value_[((Mask{1} << n_) - 1) * exits_];
}

void SeveralExitDp::computeBlock(Mask first, Mask count) {
  std::array<double, kMaxExitsInDp> c{};
  std::array<double, kMaxExitsInDp> best{};
  for (Mask r = first; r != first + count; ++r) {
    double* out = &value_[r * exits_];
    if (r == 0) {
      std::fill(out, out + exits_, 0.0);
      continue;
    }
    std::fill(best.begin(), best.begin() + exits_, kInf);
    for (Mask bits = r; bits; bits &= bits - 1) {
      const int o = std::countr_zero(bits);
      const double* below = &value_[(r & ~(Mask{1} << o)) * exits_];
      for (int a = 0; a < exits_; ++a) {
        tripCosts(o, a, r, c.data(), 0);
        for (int b = 0; b < exits_; ++b) best[a] = std::min(best[a], c[b] + below[b]);
      }
    }
    std::copy(best.begin(), best.begin() + exits_, out);
  }
}

}  // namespace mrcr
