// Mailbox: how HDA* workers (parallel/HdaStar.hpp) hand generated states to their owners, in
// batches (Kishimoto et al.: one lock per batch, not per state).
// A batch is a run of records, [length | action << 32][f][parent][hash][length words]; the same
// format holds a worker's own children between their generation and their storing.
// Batch buffers are recycled: a worker keeps the buffers of the batches it has stored and fills
// them with its next outgoing batches, so that a batch costs neither an allocation nor the
// reallocations of a vector grown from empty, nor a free on another thread than the one that
// allocated it (glibc returns such a free to the owning arena under its lock).
#pragma once
#include <algorithm>
#include <atomic>
#include <bit>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

namespace mrcr {

using Batch = std::vector<std::uint64_t>;

inline constexpr std::size_t kRecordHeader = 4;
// The action of a donated record (HdaSearch: an owner's open state handed to an idle worker to
// expand): its `parent` is the state's own node reference, and `f` its open entry's f.
inline constexpr int kDonated = -2;         // not refined yet
inline constexpr int kDonatedRefined = -3;  // refined

inline void appendRecord(Batch& b, const std::uint64_t* words, std::uint32_t length, int action, double f,
                         std::uint64_t parent, std::uint64_t hash) {
  b.push_back(length | (std::uint64_t(static_cast<std::uint32_t>(action)) << 32));
  b.push_back(std::bit_cast<std::uint64_t>(f));
  b.push_back(parent);
  b.push_back(hash);
  b.insert(b.end(), words, words + length);
}

// The record of `b` that starts at word `at`, read back.
struct Record {
  const std::uint64_t* words;
  std::uint32_t length;
  int action;
  double f;
  std::uint64_t parent, hash;
  std::size_t next;  // where the next record starts
};
inline Record recordAt(const Batch& b, std::size_t at) {
  const auto length = static_cast<std::uint32_t>(b[at] & 0xFFFFFFFFu);
  return {b.data() + at + kRecordHeader,    length,    static_cast<std::int32_t>(b[at] >> 32),
          std::bit_cast<double>(b[at + 1]), b[at + 2], b[at + 3],
          at + kRecordHeader + length};
}

// Calls visit(words, length, f, parent, hash, action) for each record of `b`.
template <class Visit>
void forEachRecord(const Batch& b, Visit&& visit) {
  for (std::size_t i = 0; i < b.size();) {
    const Record r = recordAt(b, i);
    visit(r.words, r.length, r.f, r.parent, r.hash, r.action);
    i = r.next;
  }
}

// Calls visit(record) for each record of `batches` in order, and ahead(record) for each record
// `lead` records before its visit (across the ends of batches), so that the cache misses a visit
// will take can be started while the records before it are visited.
template <class Ahead, class Visit>
void forEachRecordAhead(const std::vector<Batch>& batches, int lead, Ahead&& ahead, Visit&& visit) {
  struct Cursor {
    std::size_t batch = 0, at = 0;
  };
  const auto valid = [&batches](Cursor& c) {  // moves past the ends of batches; false at the end
    while (c.batch < batches.size() && c.at >= batches[c.batch].size()) c = {c.batch + 1, 0};
    return c.batch < batches.size();
  };
  Cursor front;
  const auto fetchNext = [&] {
    if (!valid(front)) return;
    const Record r = recordAt(batches[front.batch], front.at);
    ahead(r);
    front.at = r.next;
  };
  for (int n = 0; n < lead; ++n) fetchNext();
  for (Cursor c; valid(c);) {
    fetchNext();
    const Record r = recordAt(batches[c.batch], c.at);
    visit(r);
    c.at = r.next;
  }
}

// The least of `least` and the f of the records of `b` from word `from` on.
inline double leastF(const Batch& b, double least, std::size_t from = 0) {
  for (std::size_t i = from; i < b.size();) {
    const Record r = recordAt(b, i);
    least = std::min(least, r.f);
    i = r.next;
  }
  return least;
}

struct alignas(64) Mailbox {  // a line of its own: the sending and the owning thread both write it
  std::mutex mutex;
  std::condition_variable wake;
  std::vector<Batch> batches;
  std::atomic<std::size_t> waiting{0};  // batches.size(), written under the mutex, read without
};

// A worker's spare batch buffers (never shared).
class BatchPool {
 public:
  explicit BatchPool(std::size_t reserveWords = 0) : reserve_(reserveWords) {}
  void setReserve(std::size_t words) { reserve_ = words; }
  // An empty buffer with room for a batch.
  Batch take() {
    if (spare_.empty()) {
      Batch b;
      b.reserve(reserve_);
      return b;
    }
    Batch b = std::move(spare_.back());
    spare_.pop_back();
    return b;
  }
  // Keeps a stored batch's buffer (up to kKeep of them; more are freed).
  void give(Batch&& b) {
    if (spare_.size() >= kKeep) return;
    b.clear();
    spare_.push_back(std::move(b));
  }
  std::size_t bytes() const {
    std::size_t n = 0;
    for (const auto& b : spare_) n += b.capacity() * sizeof(std::uint64_t);
    return n;
  }

 private:
  static constexpr std::size_t kKeep = 16;
  std::size_t reserve_;
  std::vector<Batch> spare_;
};

}  // namespace mrcr
