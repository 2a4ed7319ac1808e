#include "heuristics/PartitionBound.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

namespace mrcr {

double PartitionBound::operator()(const DecisionState& s) const {
  const double base = bounds_.remaining(s);
  const int m = s.unassigned.count();
  if (s.robots() != 2 || m < 2 || m > kMaxObjects) return base;
  thread_local std::vector<double> p;
  p.clear();
  s.unassigned.forEach([&](int o) { p.push_back(bounds_.minimalTrip(o)); });
  double total = 0;
  for (double x : p) total += x;
  const double ra = s.release[0], rb = s.release[1];
  const double drop = bounds_.exitCapacity() == 1 ? bounds_.dropTime() : 0.0;
  // The two one-sided splits: one robot takes every remaining trip.
  double best = std::min(std::max(ra + total, rb), std::max(ra, rb + total));
  // Every other split, in Gray-code order: one object changes side per step.
  double sumA = 0;
  const std::uint32_t splits = std::uint32_t{1} << m;
  for (std::uint32_t i = 1; i < splits; ++i) {
    const int flip = std::countr_zero(i);
    const std::uint32_t gray = i ^ (i >> 1);
    sumA += (gray >> flip) & 1u ? p[flip] : -p[flip];
    if (gray == splits - 1) continue;  // all on robot a: counted above
    const double x = ra + sumA, y = rb + (total - sumA);
    best = std::min(best, std::max(std::max(x, y), std::min(x, y) + drop));
  }
  // The running sum drifts by at most one rounding per step; shaving a relative 1e-10 keeps the
  // bound below the exact value (2^18 steps at 1e-16 each are far less).
  return std::max(base, best * (1 - 1e-10));
}

}  // namespace mrcr
