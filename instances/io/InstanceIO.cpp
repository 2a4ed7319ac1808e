// Reading and writing mrcr-instance/1 files (MODEL.md "Instance file"); see InstanceIO.hpp.
// Field types and presence are checked here, field by field (JsonFields); the rules relating
// fields to each other (bounds, overlaps, exits) are InstanceChecks.
#include "instances/io/InstanceIO.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "engine/model/ObjectSet.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/InstanceChecks.hpp"
#include "instances/io/JsonFields.hpp"

namespace mrcr {

namespace {

constexpr const char* kFormat = "mrcr-instance/1";

Side parseSide(const JsonFields& f) {
  const std::string s = f.string("side");
  for (Side side : {Side::South, Side::North, Side::West, Side::East})
    if (s == toString(side)) return side;
  f.fail("side", "expected one of south, north, west, east, got \"" + s + "\"");
}

RobotSpec parseRobot(const JsonFields& f, double workspaceWidth) {
  f.rejectUnknown({"radius", "max_speed", "pick_time", "drop_time", "reach"});
  RobotSpec robot;
  robot.radius = f.positiveNumber("radius");
  robot.max_speed = f.positiveNumber("max_speed");
  // Default: the time to travel half the workspace side at top speed (paper Sec. V).
  const double halfSideTime = workspaceWidth / (2 * robot.max_speed);
  robot.pick_time = f.has("pick_time") ? f.positiveNumber("pick_time") : halfSideTime;
  robot.drop_time = f.has("drop_time") ? f.positiveNumber("drop_time") : halfSideTime;
  // Positive, not merely non-negative: a zero reach leaves grasp points only at distance exactly
  // r, which a motion planner keeping a safety margin can never use.
  robot.reach = f.has("reach") ? f.positiveNumber("reach") : 0.1;
  return robot;
}

Exit parseExit(const JsonFields& f, double robotRadius) {
  f.rejectUnknown({"side", "offset", "width", "capacity"});
  Exit x;
  x.side = parseSide(f);
  x.offset = f.number("offset");
  x.width = f.positiveNumber("width");
  if (f.has("capacity")) {
    const long long c = f.integer("capacity");
    if (c < 1) f.fail("capacity", "must be at least 1, got " + std::to_string(c));
    if (c > INT_MAX) f.fail("capacity", "out of range");
    x.capacity = static_cast<int>(c);
  } else {
    // MODEL.md default max(1, floor(width / 2r)), clamped in double before the cast so that a
    // huge width cannot overflow the int.
    const double fit = std::floor(x.width / (2 * robotRadius));
    x.capacity = static_cast<int>(std::clamp(fit, 1.0, static_cast<double>(INT_MAX)));
  }
  return x;
}

// The rectangle fields shared by objects and static obstacles.
void parseRectangle(const JsonFields& f, Object& o) {
  const auto c = f.numberPair("center");
  o.center = Vec2(c[0], c[1]);
  const auto s = f.numberPair("size");
  if (!(s[0] > 0) || !(s[1] > 0)) f.fail("size", "length and width must be positive");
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

// nlohmann reports where parsing stopped as `byte`: the count of characters read, the offending
// one included. Line and column (1-based, columns in bytes) are what an editor shows.
std::string lineAndColumn(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(std::max<std::size_t>(byte, 1), text.size() + 1);
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i + 1 < end; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return "line " + std::to_string(line) + ", column " + std::to_string(end - lineStart);
}

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 1, column 5:
// syntax error ..."; keep only the description after the position.
std::string parseErrorDescription(const nlohmann::json::parse_error& e) {
  const std::string what = e.what();
  const std::size_t at = what.find("parse error");
  const std::size_t colon = at == std::string::npos ? at : what.find(": ", at);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

nlohmann::ordered_json toOrderedJson(const Instance& in) {
  using oj = nlohmann::ordered_json;
  oj exits = oj::array();
  for (const Exit& x : in.exits)
    exits.push_back({{"side", toString(x.side)}, {"offset", x.offset}, {"width", x.width},
                     {"capacity", x.capacity}});
  oj objects = oj::array();
  for (const Object& o : in.objects)
    objects.push_back({{"id", o.id},
                       {"center", {o.center.x(), o.center.y()}},
                       {"size", {o.length, o.width}},
                       {"yaw", o.yaw}});
  const RobotSpec& r = in.robot;
  oj j = {{"format", kFormat},
          {"name", in.name},
          {"workspace", {{"width", in.width}, {"height", in.height}}},
          {"exits", exits},
          {"robot", {{"radius", r.radius}, {"max_speed", r.max_speed}, {"pick_time", r.pick_time},
                     {"drop_time", r.drop_time}, {"reach", r.reach}}},
          {"objects", objects}};
  // Only when there are any, so that files without obstacles keep their bytes.
  if (!in.obstacles.empty()) {
    oj obstacles = oj::array();
    for (const Object& o : in.obstacles)
      obstacles.push_back({{"center", {o.center.x(), o.center.y()}},
                           {"size", {o.length, o.width}},
                           {"yaw", o.yaw}});
    j["obstacles"] = std::move(obstacles);
  }
  return j;
}

}  // namespace

Instance parseInstance(const nlohmann::json& j, const std::string& source) {
  const JsonFields top(j, source, "");
  top.rejectUnknown({"format", "name", "workspace", "exits", "robot", "objects", "obstacles"});
  const std::string format = top.string("format");
  if (format != kFormat) top.fail("format", "expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");

  Instance in;
  in.name = top.string("name");
  const JsonFields ws = top.object("workspace");
  ws.rejectUnknown({"width", "height"});
  in.width = ws.positiveNumber("width");
  in.height = ws.positiveNumber("height");
  in.robot = parseRobot(top.object("robot"), in.width);

  const nlohmann::json& exits = top.array("exits");
  if (exits.empty()) top.fail("exits", "at least one exit is required");
  for (std::size_t e = 0; e < exits.size(); ++e)
    in.exits.push_back(parseExit(JsonFields(exits[e], source, "exits[" + std::to_string(e) + "]"),
                                 in.robot.radius));

  const nlohmann::json& objects = top.array("objects");
  if (objects.size() > static_cast<std::size_t>(kMaxObjects))
    top.fail("objects", std::to_string(objects.size()) + " objects, at most " +
                            std::to_string(kMaxObjects) + " are supported");
  for (std::size_t i = 0; i < objects.size(); ++i)
    in.objects.push_back(parseObject(JsonFields(objects[i], source, "objects[" + std::to_string(i) + "]")));

  if (top.has("obstacles")) {
    const nlohmann::json& obstacles = top.array("obstacles");
    // The same bound as objects: it keeps the loader's pairwise checks and every later
    // consumer's obstacle loops within what the engine is built for.
    if (obstacles.size() > static_cast<std::size_t>(kMaxObjects))
      top.fail("obstacles", std::to_string(obstacles.size()) + " obstacles, at most " +
                                std::to_string(kMaxObjects) + " are supported");
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      in.obstacles.push_back(parseObstacle(
          JsonFields(obstacles[i], source, "obstacles[" + std::to_string(i) + "]"), static_cast<int>(i)));
  }

  checkInstanceRules(in, source);
  return in;
}

Instance loadInstance(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": " + lineAndColumn(text, e.byte) + ": malformed JSON: " +
                     parseErrorDescription(e));
  }
  return parseInstance(j, path);
}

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
