// CertificateList: the unreachable answers of one (object, exit) of MotionCostCache (paper Sec. V;
// MODEL.md "Reachable"), each valid for every present set that contains its certificate B.
// Certificates are nearly all distinct, so a lookup that finds none tests every one of them: the
// subset DP's blocker trees ask the cache about new sets only, and most of those lookups are
// misses that test the whole list (about 20 us each on cluttered-n24-s1, a fifth of the DP's
// time). A linked list of heap nodes, as before, made that a chain of dependent loads over three
// cache lines per certificate, and with two threads each walker pulled the nodes the other had
// written; here the certificates are ceil(n / 64) words each, packed in arrays the scan reads in
// order, newest first (as the list did: the answer returned for a set is the same).
// Concurrency: one writer at a time (the cache's per-object mutex) appends; readers take no lock.
// Entries live in segments that never move (segment s holds kBase << s of them), an entry is
// written whole before the count that covers it is published (release, read with acquire).
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>

#include "engine/model/ObjectSet.hpp"
#include "engine/motion/MotionResult.hpp"

namespace mrcr {

class CertificateList {
 public:
  explicit CertificateList(int objects);
  ~CertificateList();
  CertificateList(const CertificateList&) = delete;
  CertificateList& operator=(const CertificateList&) = delete;

  // Entries published so far: a reader tests entries [0, size()) as it saw them.
  std::size_t size() const { return count_.load(std::memory_order_acquire); }

  // The newest answer among entries [from, to) (to <= a size() seen) whose certificate `present`
  // contains; null if none. A writer that found nothing below `from` before, without the lock,
  // tests only the entries added since.
  const MotionResult* find(const ObjectSet& present, std::size_t from, std::size_t to) const;

  // Appends an unreachable answer (its care mask is its certificate). Only one writer at a time.
  const MotionResult& add(MotionResult answer);

 private:
  static constexpr std::size_t kBase = 256;  // entries of segment 0
  static constexpr int kSegments = 48;       // kBase (2^48 - 1) entries: never reached
  struct Segment {
    std::unique_ptr<std::uint64_t[]> words;  // capacity * words_ certificate words
    std::unique_ptr<const MotionResult*[]> answers;
  };
  static int segmentOf(std::size_t i);
  static std::size_t segmentStart(int s) { return kBase * ((std::size_t{1} << s) - 1); }

  const int words_;  // 64-bit words per certificate: ceil(n / 64), at least 1
  std::atomic<std::size_t> count_{0};
  std::atomic<Segment*> segments_[kSegments] = {};
  std::deque<MotionResult> store_;  // the answers (the writer's only; they never move)
};

}  // namespace mrcr
