// GraspTarget: the grasp band and its fixed samples (paper Sec. II-B).
#include "engine/motion/GraspTarget.hpp"

namespace mrcr {

GraspTarget::GraspTarget(const Object& object, double inner, double outer, int samples_per_side,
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
      local.push_back(from + e * ((i + 0.5) / samples_per_side) + outer_ * outward);
    // The midpoint of the corner arc around `to`, at 45 degrees to both sides.
    local.push_back(to + outer_ * Vec2(to.x() > 0 ? 1 : -1, to.y() > 0 ? 1 : -1).normalized());
  }
  for (const Vec2& l : local) {
    Sample s;
    s.position = rect_.toWorld(l);
    s.in_free_box = graph.inFreeBox(s.position);
    s.covered_by = graph.coveringObjects(s.position);
    samples_.push_back(s);
  }
}

}  // namespace mrcr
