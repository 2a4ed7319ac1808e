#include "engine/planners/SubsetDpMotion.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <memory>
#include <mutex>
#include <new>

#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

SubsetDpMotion::SubsetDpMotion(MotionCostCache& cache, DpMotionMode mode, std::function<float(double)> tripTime)
    : cache_(cache),
      mode_(mode),
      tripTime_(std::move(tripTime)),
      trees_(std::make_unique<Tree[]>(static_cast<std::size_t>(cache.instance().size()))),
      memos_([this] { return Memo(*this, cache_.instance().size()); }) {
  for (int o = 0; o < cache.instance().size(); ++o) polygons_.emplace_back(cache.oracle().inflatedPolygon(o));
}

void SubsetDpMotion::pathBlockers(int o, const std::vector<Vec2>& path, std::vector<std::int8_t>& order,
                                  std::uint64_t& mask) const {
  // The oracle's own test of a free path (VisibilityGraph: no polygon interior entered deeper
  // than its tolerance, no vertex strictly inside a polygon), object by object along the path.
  constexpr double tol = VisibilityGraph::kTolerance;
  mask = 0;
  order.clear();
  const int n = static_cast<int>(polygons_.size());
  for (std::size_t i = 0; i < path.size(); ++i)
    for (int j = 0; j < n; ++j) {
      if (j == o || (mask >> j & 1)) continue;
      const ConvexPolygon& p = polygons_[j];
      if (p.containsStrictly(path[i], tol) || (i > 0 && p.segmentEntersInterior(path[i - 1], path[i], tol))) {
        mask |= 1ULL << j;
        order.push_back(static_cast<std::int8_t>(j));
      }
    }
}

SubsetDpMotion::Memo::Memo(SubsetDpMotion& owner, int objects)
    : owner_(&owner),
      tree_(owner.mode_ == DpMotionMode::BlockerTree),
      answers_(objects),
      last_(2 * static_cast<std::size_t>(objects)) {}

void SubsetDpMotion::build(int o, std::uint64_t standing, Draft& draft) const {
  const MotionResult& m = *cache_.queryNearest(o, ObjectSet::fromMask(standing)).answer;
  draft.order.clear();
  draft.blockers = 0;
  if (m.reachable) {
    draft.length = m.length;
    pathBlockers(o, m.path, draft.order, draft.blockers);
  } else {
    draft.length = std::numeric_limits<double>::infinity();
  }
}

const SubsetDpMotion::Node* SubsetDpMotion::publish(int o, std::atomic<const Node*>& slot, const Draft& draft) {
  Tree& tree = trees_[static_cast<std::size_t>(o)];
  const std::lock_guard<std::mutex> lock(tree.publishing);
  // Under the lock a relaxed load sees any earlier publication of this slot (made under it too).
  if (const Node* there = slot.load(std::memory_order_relaxed)) return there;
  const std::size_t size = draft.order.size();
  using Child = std::atomic<const Node*>;
  static_assert(alignof(Child) <= alignof(Node) && sizeof(Node) % alignof(Child) == 0);
  const std::size_t bytes =
      (sizeof(Node) + size * (sizeof(Child) + 1) + alignof(Node) - 1) / alignof(Node) * alignof(Node);
  if (bytes > tree.left) {
    const std::size_t block = std::max(kBlockBytes, bytes);
    tree.blocks.push_back(std::make_unique<std::byte[]>(block));
    tree.free = tree.blocks.back().get();
    tree.left = block;
  }
  std::byte* at = tree.free;
  tree.free += bytes;
  tree.left -= bytes;
  ++tree.nodes;
  auto* child = reinterpret_cast<Child*>(at + sizeof(Node));
  for (std::size_t i = 0; i < size; ++i) new (child + i) Child(nullptr);
  auto* order = reinterpret_cast<std::int8_t*>(child + size);
  std::copy(draft.order.begin(), draft.order.end(), order);
  const Node* node = new (at)
      Node{draft.blockers, draft.length, tripTime_(draft.length), static_cast<std::uint32_t>(size), order, child};
  slot.store(node, std::memory_order_release);  // the node's fields happen before any reader's acquire
  return node;
}

double SubsetDpMotion::Memo::lengthMiss(int o, std::uint64_t present) {
  if (!tree_) return exact(o, present);
  Last* last = &last_[2 * static_cast<std::size_t>(o)];
  // The answer before the last one: colex order toggles the low objects back and forth, so a
  // query that misses the last answer sometimes meets the one before it (they swap places).
  if ((present & last[1].care) == last[1].key) {
    std::swap(last[0], last[1]);
    return last[0].length;
  }
  SubsetDpMotion& owner = *owner_;
  std::atomic<const Node*>& root = owner.trees_[static_cast<std::size_t>(o)].root;
  const Node* node = root.load(std::memory_order_acquire);
  if (!node) {
    owner.build(o, 0, draft_);
    node = owner.publish(o, root, draft_);
  }
  std::uint64_t standing = 0;  // T of `node`
  std::uint64_t seen = 0;      // G: the objects whose presence decided the descent
  for (;;) {
    if ((node->blockers & present) == 0) {  // free in S (or T unreachable): all its blockers decide
      seen |= node->blockers;
      last[1] = last[0];
      last[0] = {seen, present & seen, node->length, node->trip};
      return node->length;
    }
    // Only order[0..i] decide the branch: the first present blocker along the path, and that
    // the ones before it are absent.
    std::size_t i = 0;
    while (!(present >> node->order[i] & 1)) seen |= 1ULL << node->order[i++];
    seen |= 1ULL << node->order[i];
    standing |= 1ULL << node->order[i];
    std::atomic<const Node*>& slot = node->child[i];
    const Node* next = slot.load(std::memory_order_acquire);
    if (!next) {
      owner.build(o, standing, draft_);
      next = owner.publish(o, slot, draft_);
    }
    node = next;
  }
}

double SubsetDpMotion::Memo::exact(int o, std::uint64_t present) {
  auto& answers = answers_[o];
  for (std::size_t i = 0; i < answers.size(); ++i) {
    if ((present & answers[i].care) != answers[i].key) continue;
    // Move the hit one place forward: answers that cover many sets drift to the front.
    if (i > 0) std::swap(answers[i], answers[i - 1]), --i;
    return answers[i].length;
  }
  // d from the nearest home: the least over the exits, valid where every exit's answer is.
  const ObjectSet standing = ObjectSet::fromMask(present);
  std::uint64_t care = 0;
  double length = std::numeric_limits<double>::infinity();
  for (int e = 0; e < owner_->cache_.instance().exitCount(); ++e) {
    const MotionResult& m = owner_->cache_.query(o, standing, e);
    care |= m.care.low64();
    if (m.reachable) length = std::min(length, m.length);
  }
  answers.push_back({care, present & care, length});
  return length;
}

std::uint64_t SubsetDpMotion::Memo::nodes() const {
  std::uint64_t total = 0;
  for (const auto& a : answers_) total += a.size();
  return total;
}

std::uint64_t SubsetDpMotion::answers() const {
  std::uint64_t total = 0;
  for (const auto& memo : memos_) total += memo.nodes();
  const int n = cache_.instance().size();
  for (int o = 0; o < n; ++o) {
    Tree& tree = trees_[static_cast<std::size_t>(o)];
    const std::lock_guard<std::mutex> lock(tree.publishing);
    total += tree.nodes;
  }
  return total;
}

}  // namespace mrcr
