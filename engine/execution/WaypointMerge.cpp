#include "engine/execution/WaypointMerge.hpp"

namespace mrcr {

std::vector<Waypoint> mergeCollinear(const std::vector<Waypoint>& steps, double tolerance) {
  std::vector<Waypoint> out;
  std::vector<Waypoint> dropped;  // the steps merged into the last kept segment
  for (const Waypoint& w : steps) {
    if (out.size() >= 2) {
      // Replace the last kept point b by w when a -> w at constant velocity passes within
      // `tolerance` of where the robot was at b's time and at every step merged before.
      const Waypoint& a = out[out.size() - 2];
      const double span = w.t - a.t;
      bool fits = span > 0;
      const auto near = [&](const Waypoint& q) {
        return (a.p + (q.t - a.t) / span * (w.p - a.p) - q.p).norm() <= tolerance;
      };
      if (fits) fits = near(out.back());
      for (std::size_t i = 0; fits && i < dropped.size(); ++i) fits = near(dropped[i]);
      if (fits) {
        dropped.push_back(out.back());
        out.back() = w;
        continue;
      }
    }
    dropped.clear();
    out.push_back(w);
  }
  return out;
}

}  // namespace mrcr
