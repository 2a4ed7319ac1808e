// The sub-plan summaries of the subset DP (SubsetDp.hpp, paper Sec. IV-B, Alg. 1) and the
// front of them kept per subset.
//  - SubPlanModel: a sub-plan is a vector of floats: the k robot release times in increasing
//    order, then (only when the exit admits 2 <= c < k robots at once) the ends of the last c
//    drops in increasing order. extend() is the DP's estimate of one more trip (the paper's
//    c_ij): depart at the slot's release, drive 2 d / v, pick, drop as soon as home and an exit
//    slot is free. Drops are served in the order trips are added (a c-server FIFO): any real
//    schedule, listed by drop time, is such an order, so nothing is lost by it. With c = 1 the
//    exit is free at the latest drop end, which is the largest release, so no extra entry is
//    stored; with c >= k the exit never makes anyone wait.
//    float: the estimate only ranks sub-plans; the chosen plan is rebuilt exactly in double.
//  - SubPlanFront: the sub-plans kept for one subset while it is being computed. Entry 0 is the
//    paper's C(M): the best, by makespan and then by the sum of release times, of the extensions
//    of the entries 0 of the subsets below (the `dp` planner keeps only it). With capacity > 1
//    (`dp-pareto`) entries 1.. are the non-dominated extensions of every entry below (componentwise
//    <=; valid because extend() is monotone in every entry), cut to the best capacity - 1 by the
//    same order when there are more. Keeping entry 0 apart means dp-pareto's front always holds
//    dp's own sub-plan, so dp-pareto can never end worse than dp.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

namespace mrcr {

using SubPlanTime = float;

// Which trip made a sub-plan: the object, the robot slot (position in the sorted releases of
// the sub-plan it extends) and that sub-plan's index in its subset's front.
struct SubPlanBack {
  std::uint8_t object, slot, pred;
};
inline constexpr std::uint8_t kNoSubPlan = 0xFF;  // SubPlanBack::object of an empty dense slot

class SubPlanModel {
 public:
  SubPlanModel(int robots, int exitCapacity, double speed, double pick, double drop)
      : k_(robots),
        exitSlots_(exitCapacity > 1 && exitCapacity < robots ? exitCapacity : 0),
        singleDrop_(exitCapacity <= 1),
        speed_(speed),
        pick_(static_cast<SubPlanTime>(pick)),
        drop_(static_cast<SubPlanTime>(drop)) {}

  int robots() const { return k_; }
  int stride() const { return k_ + exitSlots_; }
  // The exit takes one drop at a time (capacity 1): a drop waits for the latest release.
  bool singleDrop() const { return singleDrop_; }
  SubPlanTime dropTime() const { return drop_; }
  // Seconds from departure to the arrival home with the object.
  SubPlanTime tripTime(double length) const { return static_cast<SubPlanTime>(2 * length / speed_) + pick_; }
  // K > 0: the same with k = K known to the compiler (the caller checked robots() == K), so
  // that the DP's hot loop for a fixed k has its loops unrolled; the arithmetic is the same.
  template <int K = 0>
  SubPlanTime makespan(const SubPlanTime* v) const {
    return v[robotsOr<K>() - 1];
  }
  template <int K = 0>
  SubPlanTime releaseSum(const SubPlanTime* v) const {
    SubPlanTime s = 0;
    for (int i = 0; i < robotsOr<K>(); ++i) s += v[i];
    return s;
  }
  // Slots worth trying from `v`: robots with equal release times are interchangeable.
  bool distinctSlot(const SubPlanTime* v, int slot) const { return slot == 0 || v[slot] != v[slot - 1]; }

  // out = from after the robot in `slot` makes a trip of `trip` seconds; returns the position
  // the robot takes among the sorted releases of `out`.
  template <int K = 0>
  int extend(const SubPlanTime* from, int slot, SubPlanTime trip, SubPlanTime* out) const {
    const int k = robotsOr<K>();
    const SubPlanTime home = from[slot] + trip;
    SubPlanTime start = home;
    if (exitSlots_)
      start = std::max(home, from[k]);
    else if (singleDrop_)
      start = std::max(home, from[k - 1]);
    const SubPlanTime end = start + drop_;
    const int pos = insertReplacing(from, k, slot, end, out);
    // The drop that ended first leaves the last-c window (every new drop ends after it).
    if (exitSlots_) insertReplacing(from + k, exitSlots_, 0, end, out + k);
    return pos;
  }

  // (makespan, release sum) lexicographically smaller: the paper's C(M) order.
  template <int K = 0>
  bool better(const SubPlanTime* a, const SubPlanTime* b) const {
    const SubPlanTime ma = makespan<K>(a), mb = makespan<K>(b);
    return ma < mb || (ma == mb && releaseSum<K>(a) < releaseSum<K>(b));
  }
  bool dominates(const SubPlanTime* a, const SubPlanTime* b) const {
    for (int i = 0, s = stride(); i < s; ++i)
      if (a[i] > b[i]) return false;
    return true;
  }

 private:
  // out[0..len) = sorted(from[0..len) without from[drop], with x); returns x's position.
  static int insertReplacing(const SubPlanTime* from, int len, int drop, SubPlanTime x, SubPlanTime* out) {
    int w = 0, pos = -1;
    for (int i = 0; i < len; ++i) {
      if (i == drop) continue;
      if (pos < 0 && x < from[i]) out[pos = w++] = x;
      out[w++] = from[i];
    }
    if (pos < 0) out[pos = w] = x;
    return pos;
  }

  template <int K>
  int robotsOr() const {
    return K > 0 ? K : k_;
  }

  int k_, exitSlots_;
  bool singleDrop_;
  double speed_;
  SubPlanTime pick_, drop_;
};

// The best extension of `dp` (front capacity 1) for k = 2 and an exit of capacity 1:
// SubPlanModel::extend and better written out for a pair (a, b), a <= b, with the same float
// operations in the same order, so the DP's choice is bit for bit the one of the general code.
// Slot 0 gives (b, max(a + t, b) + drop) and slot 1 (if b != a) gives (a, max(b + t, b) + drop):
// the new drop ends after b, so it is the larger entry. The general code's loops and branches
// on the model were most of the DP's instructions per predecessor (cluttered-n26-s1: 10% of the
// time).
struct PairOneDropBest {
  explicit PairOneDropBest(SubPlanTime dropTime) : drop(dropTime) {}
  void offer(SubPlanTime a0, SubPlanTime b0, SubPlanTime trip, int object) {
    put(b0, std::max(a0 + trip, b0) + drop, object, 0);
    if (b0 != a0) put(a0, std::max(b0 + trip, b0) + drop, object, 1);
  }
  SubPlanTime drop;
  SubPlanTime a = 0, b = 0;  // the best so far (releases in increasing order)
  SubPlanBack back{kNoSubPlan, 0, 0};

 private:
  // SubPlanModel::better, releaseSum included: (0 + x0) + x1.
  void put(SubPlanTime x0, SubPlanTime x1, int object, int slot) {
    if (back.object == kNoSubPlan || x1 < b || (x1 == b && (0 + x0) + x1 < (0 + a) + b)) {
      a = x0, b = x1;
      back = {static_cast<std::uint8_t>(object), static_cast<std::uint8_t>(slot), 0};
    }
  }
};

class SubPlanFront {
 public:
  SubPlanFront(const SubPlanModel& model, int capacity)
      : model_(model),
        stride_(model.stride()),
        capacity_(capacity),
        values_(static_cast<std::size_t>(capacity) * stride_),
        backs_(capacity) {}

  void clear() {
    size_ = 0;
    capped_ = false;
  }
  // 0 when the subset has no sub-plan (no valid order removes it first), else 1 + extras.
  int size() const { return size_; }
  bool capped() const { return capped_; }
  const SubPlanTime* value(int i) const { return &values_[static_cast<std::size_t>(i) * stride_]; }
  const SubPlanBack& back(int i) const { return backs_[i]; }

  // A candidate for entry 0 (an extension of a lower subset's entry 0).
  void offerChain(const SubPlanTime* v, SubPlanBack back) {
    if (size_ == 0) {
      put(0, v, back);
      size_ = 1;
    } else if (model_.better(v, value(0))) {
      put(0, v, back);
    }
  }

  // A candidate for the extras (any extension); call after the first offerChain of the subset.
  void offerExtra(const SubPlanTime* v, SubPlanBack back) {
    for (int i = 1; i < size_; ++i)
      if (model_.dominates(value(i), v)) return;
    int kept = 1;  // drop the extras v dominates, keeping the others in place
    for (int i = 1; i < size_; ++i)
      if (!model_.dominates(v, value(i))) {
        if (kept != i) put(kept, value(i), backs_[i]);
        ++kept;
      }
    size_ = kept;
    if (size_ < capacity_) {
      put(size_++, v, back);
      return;
    }
    capped_ = true;
    int worst = 1;
    for (int i = 2; i < size_; ++i)
      if (model_.better(value(worst), value(i))) worst = i;
    if (model_.better(v, value(worst))) put(worst, v, back);
  }

  // Drops the extras entry 0 dominates (it is kept anyway; equal ones too).
  void finish() {
    int kept = 1;
    for (int i = 1; i < size_; ++i)
      if (!model_.dominates(value(0), value(i))) {
        if (kept != i) put(kept, value(i), backs_[i]);
        ++kept;
      }
    if (size_ > 0) size_ = kept;
  }

  // Index of the best entry by makespan, then release sum; -1 when empty.
  int best() const {
    if (size_ == 0) return -1;
    int b = 0;
    for (int i = 1; i < size_; ++i)
      if (model_.better(value(i), value(b))) b = i;
    return b;
  }

 private:
  void put(int i, const SubPlanTime* v, SubPlanBack back) {
    std::copy(v, v + stride_, &values_[static_cast<std::size_t>(i) * stride_]);
    backs_[i] = back;
  }

  const SubPlanModel& model_;
  int stride_, capacity_;
  int size_ = 0;
  bool capped_ = false;
  std::vector<SubPlanTime> values_;
  std::vector<SubPlanBack> backs_;
};

}  // namespace mrcr
