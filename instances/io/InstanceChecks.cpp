// Instance rules beyond field types (MODEL.md "Instance"); see InstanceChecks.hpp.
#include "instances/io/InstanceChecks.hpp"

#include <sstream>
#include <unordered_map>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "engine/model/InputError.hpp"
#include "instances/io/ObjectGeometry.hpp"

namespace mrcr {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BgPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<BgPoint>;

Box boundingBox(const Object& o) {
  Box b(BgPoint(o.center.x(), o.center.y()), BgPoint(o.center.x(), o.center.y()));
  for (const Vec2& c : o.corners()) bg::expand(b, BgPoint(c.x(), c.y()));
  return b;
}

bgi::rtree<std::pair<Box, int>, bgi::quadratic<16>> objectBoxIndex(const std::vector<Object>& objects) {
  std::vector<std::pair<Box, int>> entries;
  entries.reserve(objects.size());
  for (int i = 0; i < static_cast<int>(objects.size()); ++i) entries.emplace_back(boundingBox(objects[i]), i);
  return {entries.begin(), entries.end()};  // packed (bulk-loaded) tree
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

double wallLength(const Instance& in, Side side) {
  return side == Side::South || side == Side::North ? in.width : in.height;
}

void checkExit(const Instance& in, int e, const std::string& source) {
  const Exit& x = in.exits[e];
  const std::string where = source + ": exits[" + std::to_string(e) + "]";
  const double r = in.robot.radius;
  if (x.width < 2 * r)
    throw InputError(where + ".width: " + num(x.width) + " is narrower than a robot (2 r = " + num(2 * r) + ")");
  const double wall = wallLength(in, x.side);
  if (x.offset - x.width / 2 < 0 || x.offset + x.width / 2 > wall)
    throw InputError(where + ": the gap [" + num(x.offset - x.width / 2) + ", " + num(x.offset + x.width / 2) +
                     "] is off the " + toString(x.side) + " wall [0, " + num(wall) + "]");
  if (x.capacity < 1) throw InputError(where + ".capacity: must be at least 1");
}

// The gap of an exit as an interval of its wall's coordinate (x on south and north, y on west
// and east).
struct Gap {
  double lo, hi;
};

Gap gapOf(const Exit& x) { return {x.offset - x.width / 2, x.offset + x.width / 2}; }

// Two walls that share a corner (one horizontal, one vertical).
bool adjacent(Side a, Side b) {
  const bool a_horizontal = a == Side::South || a == Side::North;
  const bool b_horizontal = b == Side::South || b == Side::North;
  return a_horizontal != b_horizontal;
}

// MODEL.md "Exit": no two exits' gaps overlap. On one wall, their intervals must not overlap
// (touching end to end is allowed: they are two gaps side by side). On adjacent walls, they must
// not both reach the corner the walls share, where they would meet.
void checkExitPair(const Instance& in, int e, int f, const std::string& source) {
  const Exit &a = in.exits[e], &b = in.exits[f];
  const Gap ga = gapOf(a), gb = gapOf(b);
  const std::string where = source + ": exits[" + std::to_string(e) + "]";
  const std::string other = "exits[" + std::to_string(f) + "]";
  if (a.side == b.side) {
    if (ga.lo < gb.hi && gb.lo < ga.hi)
      throw InputError(where + ": the gap [" + num(ga.lo) + ", " + num(ga.hi) + "] overlaps the gap [" + num(gb.lo) +
                       ", " + num(gb.hi) + "] of " + other + " on the " + toString(a.side) + " wall");
    return;
  }
  if (!adjacent(a.side, b.side)) return;
  // The corner's coordinate along each wall: 0 or the wall's length. South and north meet west
  // at x = 0 and east at x = W; west and east meet south at y = 0 and north at y = H.
  auto cornerOn = [&](Side wall, Side towards) {
    const bool high = towards == Side::East || towards == Side::North;
    return high ? wallLength(in, wall) : 0.0;
  };
  auto reaches = [](const Gap& g, double at) { return g.lo <= at && at <= g.hi; };
  if (reaches(ga, cornerOn(a.side, b.side)) && reaches(gb, cornerOn(b.side, a.side)))
    throw InputError(where + ": the gap on the " + std::string(toString(a.side)) + " wall meets the gap of " + other +
                     " on the " + toString(b.side) + " wall at their common corner");
}

std::string describeObstacle(int i) { return "obstacles[" + std::to_string(i) + "]"; }

}  // namespace

std::string describeObject(const Instance& instance, int i) {
  return "objects[" + std::to_string(i) + "] (id " + std::to_string(instance.objects[i].id) + ")";
}

void checkInstanceRules(const Instance& in, const std::string& source) {
  const double r = in.robot.radius;
  if (in.width < 2 * r || in.height < 2 * r)
    throw InputError(source + ": workspace: " + num(in.width) + " x " + num(in.height) +
                     " is smaller than a robot (2 r = " + num(2 * r) + ")");
  for (int e = 0; e < in.exitCount(); ++e) checkExit(in, e, source);
  for (int e = 0; e < in.exitCount(); ++e)
    for (int f = 0; f < e; ++f) checkExitPair(in, e, f, source);

  std::unordered_map<int, int> indexById;
  for (int i = 0; i < in.size(); ++i) {
    const Object& o = in.objects[i];
    if (!insideWorkspace(o, in.width, in.height))
      throw InputError(source + ": " + describeObject(in, i) + ": a corner lies outside the workspace [0, " +
                       num(in.width) + "] x [0, " + num(in.height) + "]");
    const auto [it, fresh] = indexById.emplace(o.id, i);
    if (!fresh)
      throw InputError(source + ": " + describeObject(in, i) + ": duplicate id (also objects[" +
                       std::to_string(it->second) + "])");
  }
  // Overlaps: exact rectangle tests only for pairs whose bounding boxes meet (an R-tree, since n
  // has no cap and all pairs would be quadratic). Reported as the all-pairs loop would: the
  // first object in file order that overlaps an earlier one, with the earliest such one.
  const auto boxes = objectBoxIndex(in.objects);
  for (int i = 0; i < in.size(); ++i) {
    int first = i;
    for (auto it = boxes.qbegin(bgi::intersects(boundingBox(in.objects[i]))); it != boxes.qend(); ++it)
      if (it->second < first && objectsOverlap(in.objects[i], in.objects[it->second])) first = it->second;
    if (first < i)
      throw InputError(source + ": " + describeObject(in, i) + ": overlaps object id " +
                       std::to_string(in.objects[first].id));
  }

  // Static obstacles (MODEL.md "Instance"): inside the workspace (touching a wall is allowed: a
  // wall segment), overlapping no object and no other obstacle, and leaving every exit's home
  // free: an obstacle never moves, so a robot could never stand there to depart or drop (an
  // object covering a home is no loader error, it makes the plan `infeasible`). All pairs
  // against obstacles: the loader bounds their count (InstanceIO.cpp).
  const int m = static_cast<int>(in.obstacles.size());
  for (int i = 0; i < m; ++i) {
    const Object& o = in.obstacles[i];
    if (!insideWorkspace(o, in.width, in.height))
      throw InputError(source + ": " + describeObstacle(i) + ": a corner lies outside the workspace [0, " +
                       num(in.width) + "] x [0, " + num(in.height) + "]");
    for (int j = 0; j < in.size(); ++j)
      if (objectsOverlap(o, in.objects[j]))
        throw InputError(source + ": " + describeObstacle(i) + ": overlaps object id " +
                         std::to_string(in.objects[j].id));
    for (int j = 0; j < i; ++j)
      if (objectsOverlap(o, in.obstacles[j]))
        throw InputError(source + ": " + describeObstacle(i) + ": overlaps " + describeObstacle(j));
    for (int e = 0; e < in.exitCount(); ++e)
      if (o.distanceTo(in.home(e)) < r)
        throw InputError(source + ": " + describeObstacle(i) + ": covers the home of exits[" + std::to_string(e) +
                         "] (closer than r = " + num(r) + " to it), so no robot can depart or drop there");
  }
}

}  // namespace mrcr
