// GraspTarget: the grasp band and its fixed samples (paper Sec. II-B).
#include "engine/motion/GraspTarget.hpp"

#include <algorithm>

namespace mrcr {

GraspTarget::GraspTarget(const Object& object, int self, double inner, double outer, int samples_per_side,
                         const VisibilityGraph& graph)
    : rect_(object), inner_(inner), outer_(outer) {
  const double a = rect_.halfLength(), b = rect_.halfWidth();
  const Vec2 corners[4] = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  std::vector<Vec2> local;
  for (int k = 0; k < 4; ++k) {
    const Vec2& from = corners[k];
    const Vec2& to = corners[(k + 1) % 4];
    const Vec2 e = to - from;
    const Vec2 outward = Vec2(e.y(), -e.x()).normalized();  // corners are counter-clockwise
    for (int i = 0; i < samples_per_side; ++i)
      local.emplace_back(from + e * ((i + 0.5) / samples_per_side) + outer_ * outward);
    // The midpoint of the corner arc around `to`, at 45 degrees to both sides.
    local.emplace_back(to + outer_ * Vec2(to.x() > 0 ? 1 : -1, to.y() > 0 ? 1 : -1).normalized());
  }
  std::vector<Vec2> world;
  world.reserve(local.size());
  for (const Vec2& l : local) world.push_back(rect_.toWorld(l));
  // Ends of free arcs: the curve's crossings with the edges of every polygon that can reach it.
  const auto crossings = [&](const Vec2& a, const Vec2& b, std::vector<Vec2>& out) {
    double t0 = 0, t1 = 0;
    if (!rect_.lineInterval(a, b - a, outer_, t0, t1)) return;
    for (double t : {t0, t1})
      if (t >= 0 && t <= 1) out.emplace_back(a + t * (b - a));
  };
  // The curve lies within `reach` of the centre, so polygons whose box misses that square cannot
  // cross it; ascending indices keep the candidates in the order of an exhaustive loop.
  const double reach = rect_.halfDiagonal() + outer_;
  std::vector<int> near;
  graph.polygonsNear(rect_.center() - Vec2(reach, reach), rect_.center() + Vec2(reach, reach), near);
  for (int j : near) {
    const ConvexPolygon& p = graph.polygon(j);
    if (j == self || (p.boundingCenter() - rect_.center()).norm() > p.boundingRadius() + reach) continue;
    for (int i = 0; i < p.size(); ++i) crossings(p.vertices()[i], p.vertices()[(i + 1) % p.size()], world);
  }
  // ... and with the edges of the free box, put exactly on them (the box test is exact).
  const Vec2& lo = graph.freeBoxLow();
  const Vec2& hi = graph.freeBoxHigh();
  for (int axis = 0; axis < 2; ++axis)
    for (double wall : {lo[axis], hi[axis]}) {
      Vec2 a = lo, b = hi;
      a[axis] = b[axis] = wall;
      std::vector<Vec2> on;
      crossings(a, b, on);
      for (Vec2& x : on) {
        x[axis] = wall;
        world.push_back(x);
      }
    }
  for (const Vec2& w : world) {
    Sample s;
    s.position = w;
    s.in_free_box = graph.inFreeBox(s.position);
    s.covered_by = graph.coveringObjects(s.position);
    if (s.in_free_box && std::find(s.covered_by.begin(), s.covered_by.end(), self) == s.covered_by.end())
      samples_.push_back(std::move(s));
  }
}

}  // namespace mrcr
