// ViewerData: see ViewerData.hpp.
#include "instances/render/ViewerData.hpp"

namespace mrcr {
namespace {

nlohmann::json xy(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }

nlohmann::json rectangleJson(const Object& o) {
  nlohmann::json corners = nlohmann::json::array();
  for (const Vec2& c : o.corners()) corners.push_back(xy(c));
  return {{"id", o.id}, {"center", xy(o.center)}, {"corners", corners}};
}

nlohmann::json waypointsJson(const std::vector<Waypoint>& waypoints) {
  nlohmann::json out = nlohmann::json::array();
  for (const Waypoint& w : waypoints) out.push_back({w.p.x(), w.p.y(), w.t});
  return out;
}

}  // namespace

nlohmann::json viewerInstanceJson(const Instance& instance) {
  nlohmann::json exits = nlohmann::json::array(), objects = nlohmann::json::array(),
                 obstacles = nlohmann::json::array();
  for (int e = 0; e < instance.exitCount(); ++e) {
    const Exit& x = instance.exits[e];
    exits.push_back({{"side", toString(x.side)},
                     {"offset", x.offset},
                     {"width", x.width},
                     {"capacity", x.capacity},
                     {"centre", xy(instance.exitCenter(e))},
                     {"home", xy(instance.home(e))}});
  }
  for (const Object& o : instance.objects) objects.push_back(rectangleJson(o));
  for (const Object& o : instance.obstacles) obstacles.push_back(rectangleJson(o));
  return {{"name", instance.name},           {"width", instance.width}, {"height", instance.height},
          {"radius", instance.robot.radius}, {"exits", exits},          {"objects", objects},
          {"obstacles", obstacles}};
}

nlohmann::json viewerPlanJson(const Instance& instance, const Plan& plan, const std::string& label) {
  nlohmann::json trips = nlohmann::json::array();
  for (const Trip& t : plan.trips)
    trips.push_back({{"robot", t.robot},
                     {"object", instance.indexOfId(t.object)},
                     {"exit", t.exit},
                     {"path", waypointsJson(t.path)},
                     {"lift", t.lift},
                     {"ret", waypointsJson(t.ret)},
                     {"drop", {t.drop_start, t.drop_end}}});
  return {{"label", label},        {"planner", plan.planner},   {"status", toString(plan.status)},
          {"robots", plan.robots}, {"makespan", plan.makespan}, {"separated", plan.separated},
          {"trips", trips}};
}

}  // namespace mrcr
