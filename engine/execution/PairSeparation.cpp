#include "engine/execution/PairSeparation.hpp"

#include <algorithm>

namespace mrcr {

double closestApproach(const Vec2& d0, const Vec2& d1) {
  const Vec2 dd = d1 - d0;
  const double len = dd.squaredNorm();
  const double s = len == 0 ? 0 : std::clamp(-d0.dot(dd) / len, 0.0, 1.0);
  return (d0 + s * dd).norm();
}

double allowedFraction(const Vec2& a0, const Vec2& move, const Vec2& b0, const Vec2& b1, double separation) {
  const auto apart = [&](double f) { return closestApproach(a0 - b0, a0 + f * move - b1) >= separation; };
  if (apart(1)) return 1;
  double lo = 0, hi = 1;  // apart(lo) holds, apart(hi) does not
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (apart(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace mrcr
