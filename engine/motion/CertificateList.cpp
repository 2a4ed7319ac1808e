// CertificateList: packed, append-only certificates of unreachable answers (CertificateList.hpp).
#include "engine/motion/CertificateList.hpp"

#include <algorithm>
#include <bit>
#include <vector>

namespace mrcr {

CertificateList::CertificateList(int objects) : words_(std::max(1, (objects + 63) / 64)) {}

CertificateList::~CertificateList() {
  for (auto& s : segments_) delete s.load(std::memory_order_relaxed);
}

int CertificateList::segmentOf(std::size_t i) { return static_cast<int>(std::bit_width(i / kBase + 1)) - 1; }

const MotionResult* CertificateList::find(const ObjectSet& present, std::size_t from, std::size_t to) const {
  if (to <= from) return nullptr;
  // The objects absent from `present`: a certificate holds when it has none of them.
  std::uint64_t inlineAbsent[ObjectSet::kInlineWords];
  std::vector<std::uint64_t> wideAbsent;
  std::uint64_t* absent = inlineAbsent;
  if (words_ > ObjectSet::kInlineWords) wideAbsent.resize(static_cast<std::size_t>(words_)), absent = wideAbsent.data();
  for (int w = 0; w < words_; ++w) absent[w] = ~present.word(w);
  for (int s = segmentOf(to - 1); s >= 0; --s) {
    const std::size_t start = segmentStart(s);
    const std::size_t lo = std::max(from, start), hi = std::min(to, segmentStart(s + 1));
    if (hi <= lo) break;  // this segment and the ones below lie under `from`
    const Segment& seg = *segments_[s].load(std::memory_order_acquire);
    const std::uint64_t* c = seg.words.get();
    std::size_t i = hi - start;
    const std::size_t l = lo - start;
    if (words_ == 1) {  // n <= 64: one word per certificate, four tested per step (newest first)
      const std::uint64_t a = absent[0];
      // One branch per four certificates: the least of their masked words is 0 exactly when one
      // of them has no absent object (holds); then the loop below picks the newest of them.
      while (i >= l + 4 && std::min({c[i - 1] & a, c[i - 2] & a, c[i - 3] & a, c[i - 4] & a}) != 0) i -= 4;
      while (i > l)
        if ((c[--i] & a) == 0) return seg.answers[i];
      continue;
    }
    while (i > l) {
      const std::uint64_t* e = c + --i * static_cast<std::size_t>(words_);
      int w = 0;
      while (w < words_ && (e[w] & absent[w]) == 0) ++w;
      if (w == words_) return seg.answers[i];
    }
  }
  return nullptr;
}

const MotionResult& CertificateList::add(MotionResult answer) {
  const MotionResult& kept = store_.emplace_back(std::move(answer));
  const std::size_t i = count_.load(std::memory_order_relaxed);
  const int s = segmentOf(i);
  Segment* seg = segments_[s].load(std::memory_order_relaxed);
  if (!seg) {
    const std::size_t capacity = kBase << s;
    seg = new Segment{std::make_unique_for_overwrite<std::uint64_t[]>(capacity * static_cast<std::size_t>(words_)),
                      std::make_unique_for_overwrite<const MotionResult*[]>(capacity)};
    segments_[s].store(seg, std::memory_order_release);
  }
  const std::size_t at = i - segmentStart(s);
  for (int w = 0; w < words_; ++w) seg->words[at * static_cast<std::size_t>(words_) + w] = kept.care.word(w);
  seg->answers[at] = &kept;
  count_.store(i + 1, std::memory_order_release);  // publishes the entry whole
  return kept;
}

}  // namespace mrcr
