// CertificateList: its search answers as a newest-first walk over every certificate would, for
// one-word and wide (n > 256) sets, across segment boundaries and from a snapshot on, and
// readers searching while a writer appends see only whole entries (engine/motion/CertificateList).
#include <atomic>
#include <catch2/catch.hpp>
#include <random>
#include <thread>
#include <vector>

#include "engine/motion/CertificateList.hpp"

using namespace mrcr;

namespace {

ObjectSet randomSet(std::mt19937_64& rng, int n, double p) {
  std::bernoulli_distribution coin(p);
  ObjectSet s;
  for (int i = 0; i < n; ++i)
    if (coin(rng)) s.set(i);
  return s;
}

MotionResult blocked(const ObjectSet& certificate) {
  MotionResult m;
  m.care = certificate;
  return m;
}

// The answer a newest-first walk over entries [from, to) gives (the linked list it replaced).
const MotionResult* reference(const std::vector<const MotionResult*>& added, const ObjectSet& present, std::size_t from,
                              std::size_t to) {
  for (std::size_t i = to; i-- > from;)
    if (present.containsAll(added[i]->care)) return added[i];
  return nullptr;
}

}  // namespace

TEST_CASE("CertificateList finds the newest certificate a set contains, as a walk over all would", "[cache]") {
  for (const int n : {20, 64, 300}) {
    std::mt19937_64 rng(static_cast<unsigned>(n));
    CertificateList list(n);
    std::vector<const MotionResult*> added;
    for (int e = 0; e < 2000; ++e) {  // segments of 256, 512 and 1024 entries, and part of a fourth
      // Small certificates (a few objects each) so that some sets contain several of them.
      added.push_back(&list.add(blocked(randomSet(rng, n, 3.0 / n))));
      if (e % 97 != 0) continue;
      for (int q = 0; q < 20; ++q) {
        const ObjectSet present = randomSet(rng, n, 0.7);
        const std::size_t to = list.size();
        CHECK(list.find(present, 0, to) == reference(added, present, 0, to));
        const std::size_t from = to / 3;
        CHECK(list.find(present, from, to) == reference(added, present, from, to));
      }
    }
  }
}

TEST_CASE("CertificateList readers see whole entries while a writer appends", "[cache][parallel]") {
  constexpr int n = 40;
  CertificateList list(n);
  std::mt19937_64 rng(7);
  std::vector<ObjectSet> certificates;
  certificates.reserve(3000);
  for (int e = 0; e < 3000; ++e) certificates.push_back(randomSet(rng, n, 4.0 / n));
  std::thread writer([&] {
    for (const ObjectSet& c : certificates) list.add(blocked(c));
  });
  // Catch2's assertions are not thread-safe: the readers count, the test checks after the join.
  std::atomic<int> found{0}, wrong{0};
  std::vector<std::thread> readers;
  readers.reserve(2);
  for (int t = 0; t < 2; ++t)
    readers.emplace_back([&, t] {
      std::mt19937_64 local(static_cast<unsigned>(t));
      for (int q = 0; q < 3000; ++q) {
        const ObjectSet present = randomSet(local, n, 0.8);
        const std::size_t to = list.size();
        if (const MotionResult* answer = list.find(present, 0, to)) {
          found.fetch_add(1, std::memory_order_relaxed);
          if (!present.containsAll(answer->care)) wrong.fetch_add(1, std::memory_order_relaxed);
        }
      }
    });
  writer.join();
  for (std::thread& r : readers) r.join();
  CHECK(list.size() == certificates.size());
  CHECK(found.load() > 0);
  CHECK(wrong.load() == 0);
}
