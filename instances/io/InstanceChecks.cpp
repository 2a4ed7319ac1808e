// Instance rules beyond field types (MODEL.md "Instance"); see InstanceChecks.hpp.
#include "instances/io/InstanceChecks.hpp"

#include <sstream>
#include <unordered_map>

#include "engine/model/InputError.hpp"
#include "instances/io/ObjectGeometry.hpp"

namespace mrcr {

namespace {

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
    throw InputError(where + ".width: " + num(x.width) + " is narrower than a robot (2 r = " +
                     num(2 * r) + ")");
  const double wall = wallLength(in, x.side);
  if (x.offset - x.width / 2 < 0 || x.offset + x.width / 2 > wall)
    throw InputError(where + ": the gap [" + num(x.offset - x.width / 2) + ", " +
                     num(x.offset + x.width / 2) + "] is off the " + toString(x.side) +
                     " wall [0, " + num(wall) + "]");
  if (x.capacity < 1) throw InputError(where + ".capacity: must be at least 1");
}

}  // namespace

std::string describeObject(const Instance& instance, int i) {
  return "objects[" + std::to_string(i) + "] (id " + std::to_string(instance.objects[i].id) + ")";
}

void checkInstanceRules(const Instance& in, const std::string& source) {
  const double r = in.robot.radius;
  if (in.width < 2 * r || in.height < 2 * r)
    throw InputError(source + ": workspace: " + num(in.width) + " x " + num(in.height) +
                     " is smaller than a robot (2 r = " + num(2 * r) + ")");
  for (int e = 0; e < static_cast<int>(in.exits.size()); ++e) checkExit(in, e, source);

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
  // All pairs: n <= kMaxObjects keeps this at a few ten thousand exact rectangle tests, fast
  // enough that a spatial index would only add code.
  for (int i = 0; i < in.size(); ++i)
    for (int j = 0; j < i; ++j)
      if (objectsOverlap(in.objects[i], in.objects[j]))
        throw InputError(source + ": " + describeObject(in, i) + ": overlaps object id " +
                         std::to_string(in.objects[j].id));
}

}  // namespace mrcr
