// CareMask: ellipse masks for reachable answers and wall certificates for unreachable ones
// (see CareMask.hpp for the exactness argument).
#include "engine/motion/CareMask.hpp"

#include <algorithm>
#include <cmath>

#include "engine/geometry/RoundedRect.hpp"

namespace mrcr {

namespace {

constexpr double kLadderRatio = 1.02;
constexpr double kLadderFloor = 0.01;  // lengths below this share the lowest rung
constexpr double kCertificateTolerance = 100 * VisibilityGraph::kTolerance;

double crossProduct(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double ladderRung(double length) {
  const double padded = std::max(length * (1 + 1e-6) + 1e-9, kLadderFloor);
  return std::pow(kLadderRatio, std::ceil(std::log(padded) / std::log(kLadderRatio)));
}

}  // namespace

ReachableCare::ReachableCare(const Instance& instance, const VisibilityGraph& graph, double grasp_reach, Vec2 home)
    : instance_(instance),
      graph_(graph),
      grasp_reach_(grasp_reach),
      home_(std::move(home)),
      per_object_(instance.size()),
      built_(std::make_unique<std::once_flag[]>(instance.size())) {}

void ReachableCare::build(int o) const {
  const Vec2& home = home_;
  PerObject& p = per_object_[o];
  const Vec2 c_o = instance_.objects[o].center;
  p.focus_slack = OrientedRect(instance_.objects[o]).halfDiagonal() + grasp_reach_;
  std::vector<std::pair<double, int>> keyed;
  for (int j = 0; j < instance_.size(); ++j) {
    if (j == o) continue;
    const ConvexPolygon& poly = graph_.polygon(j);
    const Vec2& c = poly.boundingCenter();
    keyed.emplace_back((c - home).norm() + (c - c_o).norm() - 2 * poly.boundingRadius(), j);
  }
  std::sort(keyed.begin(), keyed.end());
  for (const auto& [key, j] : keyed) {
    p.keys.push_back(key);
    p.objects.push_back(j);
  }
}

ObjectSet ReachableCare::careFor(int o, double length) const {
  std::call_once(built_[o], [&] { build(o); });
  const PerObject& p = per_object_[o];
  const double bound = ladderRung(length) + p.focus_slack;
  const auto count = std::upper_bound(p.keys.begin(), p.keys.end(), bound) - p.keys.begin();
  ObjectSet care;
  for (std::ptrdiff_t k = 0; k < count; ++k) care.set(p.objects[k]);
  return care;
}

ObjectSet pathCare(const VisibilityGraph& graph, const Vec2& a, const Vec2& b, double length, int self) {
  const double bound = ladderRung(length);
  ObjectSet care;
  for (int j = 0; j < graph.objectCount(); ++j) {
    if (j == self) continue;
    const ConvexPolygon& poly = graph.polygon(j);
    const Vec2& c = poly.boundingCenter();
    if ((c - a).norm() + (c - b).norm() - 2 * poly.boundingRadius() <= bound) care.set(j);
  }
  return care;
}

namespace {

// Does a shortest path from home reach some point of polygon j's boundary? (See CareMask.hpp.)
bool boundaryReachable(const VisibilityGraph& graph, const ObjectSet& present, const std::vector<int>& settled, int j,
                       const Vec2& box_lo, const Vec2& box_hi) {
  const auto corner_seen = [&](const Vec2& c) {
    if ((c.array() < box_lo.array() - kCertificateTolerance).any() ||
        (c.array() > box_hi.array() + kCertificateTolerance).any())
      return false;
    if (VisibilityGraph::anyPresent(graph.coveringObjects(c, kCertificateTolerance), present)) return false;
    for (int u : settled)
      if (graph.segmentFree(graph.vertex(u).position, c, present, kCertificateTolerance)) return true;
    return false;
  };
  const ConvexPolygon& pj = graph.polygon(j);
  const auto& vj = pj.vertices();
  // The present polygons whose edges may cross pj's: those whose boxes meet pj's box.
  Vec2 lo = vj.front(), hi = vj.front();
  for (const Vec2& v : vj) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::vector<int> near;
  graph.polygonsNear(lo, hi, near);
  std::erase_if(near, [&](int k) { return k == j || !present.test(k); });
  for (int i = 0; i < pj.size(); ++i) {
    const Vec2& a = vj[i];
    const Vec2 d = vj[(i + 1) % pj.size()] - a;
    // Crossings with the four box edges.
    for (int axis = 0; axis < 2; ++axis) {
      for (double wall : {box_lo[axis], box_hi[axis]}) {
        if (d[axis] == 0) continue;
        const double t = (wall - a[axis]) / d[axis];
        if (t >= 0 && t <= 1 && corner_seen(a + t * d)) return true;
      }
    }
    // Crossings with the edges of overlapping present polygons.
    bool seen = false;
    for (int k : near) {
      const ConvexPolygon& pk = graph.polygon(k);
      if (seen || (pk.boundingCenter() - pj.boundingCenter()).norm() > pk.boundingRadius() + pj.boundingRadius())
        continue;
      const auto& vk = pk.vertices();
      for (int m = 0; m < pk.size() && !seen; ++m) {
        const Vec2& p = vk[m];
        const Vec2 e = vk[(m + 1) % pk.size()] - p;
        const double den = crossProduct(d, e);
        if (std::abs(den) <= 1e-15 * d.norm() * e.norm()) continue;  // parallel: the ends are found elsewhere
        const double t = crossProduct(p - a, e) / den, s = crossProduct(p - a, d) / den;
        if (t >= -1e-9 && t <= 1 + 1e-9 && s >= -1e-9 && s <= 1 + 1e-9)
          seen = corner_seen(a + std::clamp(t, 0.0, 1.0) * d);
      }
    }
    if (seen) return true;
  }
  return false;
}

}  // namespace

ObjectSet unreachableCertificate(const VisibilityGraph& graph, const ObjectSet& present,
                                 const std::vector<int>& settled, int o, int home) {
  if (!graph.usable(home, present)) {
    ObjectSet covering;
    for (int j : graph.vertex(home).covered_by)
      if (j != o && present.test(j)) covering.set(j);
    return covering;
  }
  ObjectSet certificate;
  for (int v : settled)
    if (graph.vertex(v).owner >= 0) certificate.set(graph.vertex(v).owner);
  const Vec2& box_lo = graph.freeBoxLow();
  const Vec2& box_hi = graph.freeBoxHigh();
  // Obstacles (bits from objectCount() on) stand in every set: whether they touch R never matters.
  (present - certificate).without(o).forEach([&](int j) {
    if (j < graph.objectCount() && boundaryReachable(graph, present, settled, j, box_lo, box_hi)) certificate.set(j);
  });
  return certificate.without(o);
}

}  // namespace mrcr
