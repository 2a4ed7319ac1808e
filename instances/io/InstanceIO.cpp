// Reading and writing mrcr-instance/1 files (MODEL.md "Instance file"); see InstanceIO.hpp.
// Field types and presence are checked here, field by field (JsonFields); the rules relating
// fields to each other (bounds, overlaps, exits) are InstanceChecks.
#include "instances/io/InstanceIO.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "engine/model/InputError.hpp"
#include "engine/model/ObjectSet.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/InstanceChecks.hpp"
#include "instances/io/JsonFields.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr {

namespace {

constexpr const char* kInstanceFormat = "mrcr-instance/1";

// Ranges of the numbers (metres, m/s, seconds). They keep every derived time finite with a wide
// margin: a leg is at most a few thousand visibility-graph edges of at most kMaxLength, so at
// most ~1e10 m, taking at most 1e10 / kMinSpeed = 1e16 s, and a plan of n trips of two legs plus
// pick and drop ends before ~1e16 * 3n s, far below the largest double (1.8e308) for any n a
// file can hold (MODEL.md "Instance" puts no cap on n).
// Lengths and speed have a floor so that ratios (capacity = width / 2r) stay representable.
constexpr double kMinLength = 1e-6, kMaxLength = 1e6;  // workspace, sizes, radius, reach, exit
constexpr double kMinSpeed = 1e-6, kMaxSpeed = 1e6;
constexpr double kMaxActionTime = 1e9;      // pick and drop, in (0, 1e9]
constexpr std::size_t kMaxObstacles = 256;  // static obstacles per instance
constexpr int kMaxCapacity = 1'000'000;     // robots at an exit at once

Side parseSide(const JsonFields& f) {
  const std::string s = f.string("side");
  for (Side side : {Side::South, Side::North, Side::West, Side::East})
    if (s == toString(side)) return side;
  f.fail("side", "expected one of south, north, west, east, got \"" + shownText(s) + "\"");
}

RobotSpec parseRobot(const JsonFields& f, double workspaceWidth) {
  f.rejectUnknown({"radius", "max_speed", "pick_time", "drop_time", "reach"});
  RobotSpec robot;
  robot.radius = f.numberIn("radius", kMinLength, kMaxLength);
  robot.max_speed = f.numberIn("max_speed", kMinSpeed, kMaxSpeed);
  // Default: the time to travel half the workspace side at top speed (paper Sec. V).
  const double halfSideTime = workspaceWidth / (2 * robot.max_speed);
  robot.pick_time = f.has("pick_time") ? f.numberIn("pick_time", 0, kMaxActionTime) : halfSideTime;
  robot.drop_time = f.has("drop_time") ? f.numberIn("drop_time", 0, kMaxActionTime) : halfSideTime;
  // Positive, not merely non-negative: a zero reach leaves grasp points only at distance exactly
  // r, which a motion planner keeping a safety margin can never use.
  robot.reach = f.has("reach") ? f.numberIn("reach", kMinLength, kMaxLength) : 0.1;
  return robot;
}

Exit parseExit(const JsonFields& f, double robotRadius) {
  f.rejectUnknown({"side", "offset", "width", "capacity"});
  Exit x;
  x.side = parseSide(f);
  x.offset = f.number("offset");
  x.width = f.numberIn("width", kMinLength, kMaxLength);
  if (f.has("capacity")) {
    const long long c = f.integer("capacity");
    if (c < 1) f.fail("capacity", "must be at least 1, got " + std::to_string(c));
    if (c > kMaxCapacity) f.fail("capacity", "must be at most " + std::to_string(kMaxCapacity));
    x.capacity = static_cast<int>(c);
  } else {
    // MODEL.md default max(1, floor(width / 2r)), clamped in double before the cast so that a
    // huge width cannot overflow the int.
    const double fit = std::floor(x.width / (2 * robotRadius));
    x.capacity = static_cast<int>(std::clamp(fit, 1.0, static_cast<double>(kMaxCapacity)));
  }
  return x;
}

// The rectangle fields shared by objects and static obstacles.
void parseRectangle(const JsonFields& f, Object& o) {
  const auto c = f.numberPair("center");
  o.center = Vec2(c[0], c[1]);
  const auto s = f.numberPair("size");
  if (!(s[0] > 0) || !(s[1] > 0)) f.fail("size", "length and width must be positive");
  if (!(s[0] >= kMinLength && s[0] <= kMaxLength && s[1] >= kMinLength && s[1] <= kMaxLength))
    f.fail("size", "length and width must be in [1e-06, 1e+06]");
  o.length = s[0];
  o.width = s[1];
  o.yaw = f.number("yaw");
}

Object parseObject(const JsonFields& f) {
  f.rejectUnknown({"id", "center", "size", "yaw"});
  Object o;
  const long long id = f.integer("id");
  if (id < 0 || id > INT_MAX) f.fail("id", "must be a non-negative integer below 2^31");
  o.id = static_cast<int>(id);
  parseRectangle(f, o);
  return o;
}

// MODEL.md "Static obstacles": the form of an object without an id; Instance keeps its index
// in the file as the id.
Object parseObstacle(const JsonFields& f, int index) {
  f.rejectUnknown({"center", "size", "yaw"});
  Object o;
  o.id = index;
  parseRectangle(f, o);
  return o;
}

nlohmann::ordered_json toOrderedJson(const Instance& in) {
  using oj = nlohmann::ordered_json;
  oj exits = oj::array();
  for (const Exit& x : in.exits)
    exits.push_back({{"side", toString(x.side)}, {"offset", x.offset}, {"width", x.width}, {"capacity", x.capacity}});
  oj objects = oj::array();
  for (const Object& o : in.objects)
    objects.push_back(
        {{"id", o.id}, {"center", {o.center.x(), o.center.y()}}, {"size", {o.length, o.width}}, {"yaw", o.yaw}});
  const RobotSpec& r = in.robot;
  oj j = {{"format", kInstanceFormat},
          {"name", in.name},
          {"workspace", {{"width", in.width}, {"height", in.height}}},
          {"exits", exits},
          {"robot",
           {{"radius", r.radius},
            {"max_speed", r.max_speed},
            {"pick_time", r.pick_time},
            {"drop_time", r.drop_time},
            {"reach", r.reach}}},
          {"objects", objects}};
  // Only when there are any, so that files without obstacles keep their bytes.
  if (!in.obstacles.empty()) {
    oj obstacles = oj::array();
    for (const Object& o : in.obstacles)
      obstacles.push_back({{"center", {o.center.x(), o.center.y()}}, {"size", {o.length, o.width}}, {"yaw", o.yaw}});
    j["obstacles"] = std::move(obstacles);
  }
  return j;
}

}  // namespace

Instance parseInstance(const nlohmann::json& j, const std::string& source) {
  const JsonFields top(j, source, "");
  top.rejectUnknown({"format", "name", "workspace", "exits", "robot", "objects", "obstacles"});
  const std::string format = top.string("format");
  if (format != kInstanceFormat)
    top.fail("format", "expected \"" + std::string(kInstanceFormat) + "\", got \"" + shownText(format) + "\"");

  Instance in;
  in.name = top.string("name");
  const JsonFields ws = top.object("workspace");
  ws.rejectUnknown({"width", "height"});
  in.width = ws.numberIn("width", kMinLength, kMaxLength);
  in.height = ws.numberIn("height", kMinLength, kMaxLength);
  in.robot = parseRobot(top.object("robot"), in.width);

  const nlohmann::json& exits = top.array("exits");
  if (exits.empty()) top.fail("exits", "at least one exit is required");
  for (std::size_t e = 0; e < exits.size(); ++e)
    in.exits.push_back(parseExit(JsonFields(exits[e], source, "exits[" + std::to_string(e) + "]"), in.robot.radius));

  const nlohmann::json& objects = top.array("objects");
  for (std::size_t i = 0; i < objects.size(); ++i)
    in.objects.push_back(parseObject(JsonFields(objects[i], source, "objects[" + std::to_string(i) + "]")));

  if (top.has("obstacles")) {
    const nlohmann::json& obstacles = top.array("obstacles");
    // A bound that keeps the loader's pairwise obstacle checks and every later consumer's
    // obstacle loops (the validator tests each trip against each obstacle) within reach.
    if (obstacles.size() > kMaxObstacles)
      top.fail("obstacles", std::to_string(obstacles.size()) + " obstacles, at most " + std::to_string(kMaxObstacles) +
                                " are supported");
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      in.obstacles.push_back(
          parseObstacle(JsonFields(obstacles[i], source, "obstacles[" + std::to_string(i) + "]"), static_cast<int>(i)));
  }

  checkInstanceRules(in, source);
  return in;
}

Instance loadInstance(const std::string& path) { return parseInstance(loadJsonFile(path), path); }

nlohmann::json instanceToJson(const Instance& instance) { return nlohmann::json(toOrderedJson(instance)); }

std::string formatInstance(const Instance& instance) {
  // Laid out by hand around nlohmann's compact dump: one line per top-level field and per object,
  // in the order of MODEL.md, so files diff well and read like the spec.
  const nlohmann::ordered_json j = toOrderedJson(instance);
  std::string out = "{\n";
  for (auto it = j.begin(); it != j.end(); ++it) {
    out += "  \"" + it.key() + "\": ";
    if ((it.key() == "objects" || it.key() == "obstacles") && !it->empty()) {
      out += "[\n";
      for (std::size_t i = 0; i < it->size(); ++i)
        out += "    " + (*it)[i].dump() + (i + 1 < it->size() ? ",\n" : "\n");
      out += "  ]";
    } else {
      out += it->dump();
    }
    out += std::next(it) == j.end() ? "\n" : ",\n";
  }
  return out + "}\n";
}

void saveInstance(const Instance& instance, const std::string& path) {
  writeFileAtomically(path, formatInstance(instance));
}

}  // namespace mrcr
