// SnapshotSvg: see SnapshotSvg.hpp.
#include "instances/render/SnapshotSvg.hpp"

#include <algorithm>
#include <cmath>

#include "instances/render/LabelPlacer.hpp"
#include "instances/render/PlanState.hpp"
#include "instances/render/SvgPrimitives.hpp"

namespace mrcr {
namespace {

using svg::fmt;

constexpr double kFont = 11, kCharWidth = 6.5, kLineHeight = 16;
constexpr const char* kObjectFill = "#d8c8a8";
constexpr const char* kObjectEdge = "#6b5a3a";
constexpr const char* kSnapshotObstacleFill = "#5f6b78";

// "r3": built by appending, as `"r" + std::string` trips a false -Wrestrict in GCC 12.
std::string robotName(int robot) {
  std::string s = "r";
  s += std::to_string(robot);
  return s;
}

std::string withCarried(std::string s, const std::string& separator, int carriedId) {
  if (carriedId >= 0) {
    s += separator;
    s += std::to_string(carriedId);
  }
  return s;
}

double textWidth(const std::string& text) { return kCharWidth * static_cast<double>(text.size()) + 4; }

std::string text(double x, double y, const std::string& s, const std::string& extra = "") {
  return "  <text x=\"" + fmt(x) + "\" y=\"" + fmt(y) + "\" font-size=\"" + fmt(kFont) + "\"" + extra + ">" +
         svg::escapeXml(s) + "</text>\n";
}

// A label centred on (x, y), with a leader line from the anchor when it was moved away.
void drawLabel(std::string& out, double ax, double ay, const svg::PlacedLabel& at, const std::string& s) {
  if (at.leader)
    out += "  <line x1=\"" + fmt(ax) + "\" y1=\"" + fmt(ay) + "\" x2=\"" + fmt(at.x) + "\" y2=\"" + fmt(at.y) +
           "\" stroke=\"#888\" stroke-width=\"0.8\"/>\n";
  out += "  <rect x=\"" + fmt(at.x - textWidth(s) / 2) + "\" y=\"" + fmt(at.y - 7) + "\" width=\"" + fmt(textWidth(s)) +
         "\" height=\"14\" fill=\"#fff\" fill-opacity=\"0.8\"/>\n";
  out += text(at.x, at.y + 4, s, " text-anchor=\"middle\"");
}

// The corners of object `o` moved so that its centre is at `p` (a carried object rides along).
std::array<Vec2, 4> cornersAt(const Object& o, const Vec2& p) {
  std::array<Vec2, 4> corners = o.corners();
  for (Vec2& c : corners) c += p - o.center;
  return corners;
}

}  // namespace

std::string renderSnapshotSvg(const Instance& in, const Plan& plan, double time) {
  const PlanState state = planStateAt(in, plan, time);
  // 60 px per metre up to a 15 m room, then whatever keeps the picture about 900 px wide.
  const double scale = std::min(svg::kPixelsPerMetre, 900.0 / std::max(in.width, in.height));
  const svg::Canvas c{in.height, scale, svg::kMargin};
  const double widthPx = 2 * c.margin + in.width * scale, roomBottom = c.y(0);
  const double rPx = in.robot.radius * scale;

  std::string body;
  for (Side side : {Side::South, Side::North, Side::West, Side::East}) svg::drawWall(body, c, in, side);
  for (int e = 0; e < in.exitCount(); ++e)
    body += "  <circle cx=\"" + fmt(c.x(in.home(e).x())) + "\" cy=\"" + fmt(c.y(in.home(e).y())) + "\" r=\"" +
            fmt(rPx) + "\" fill=\"none\" stroke=\"#2e8b57\" stroke-dasharray=\"3,2\"/>\n";
  for (const Object& o : in.obstacles)
    body += svg::polygon(c, o.corners(), std::string("fill=\"") + kSnapshotObstacleFill + "\"");
  for (int i = 0; i < in.size(); ++i)
    if (state.present[i])
      body += svg::polygon(c, in.objects[i].corners(),
                           std::string("fill=\"") + kObjectFill + "\" stroke=\"" + kObjectEdge + "\"");

  svg::LabelPlacer labels({0, 0, widthPx, roomBottom + c.margin});
  std::string labelText;
  // Robots first: their discs may not be covered, and their labels matter most.
  for (int r = 0; r < plan.robots; ++r) {
    const RobotAt& at = state.robots[r];
    if (!at.inside) continue;
    const double x = c.x(at.position.x()), y = c.y(at.position.y());
    body += "  <circle cx=\"" + fmt(x) + "\" cy=\"" + fmt(y) + "\" r=\"" + fmt(rPx) + "\" fill=\"" +
            svg::robotColour(r) + "\"><title>robot " + std::to_string(r) + ", " + toString(at.phase) +
            "</title></circle>\n";
    if (at.carried >= 0)
      body += svg::polygon(c, cornersAt(in.objects[at.carried], at.position),
                           std::string("fill=\"none\" stroke=\"") + kObjectEdge + "\" stroke-width=\"1.5\"");
    labels.block({x - rPx, y - rPx, x + rPx, y + rPx});
  }
  for (int r = 0; r < plan.robots; ++r) {
    const RobotAt& at = state.robots[r];
    if (!at.inside) continue;
    const std::string s = withCarried(robotName(r), " + ", at.carried >= 0 ? in.objects[at.carried].id : -1);
    const double x = c.x(at.position.x()), y = c.y(at.position.y());
    if (const auto placed = labels.place(x + rPx + textWidth(s) / 2, y - rPx, textWidth(s), 14))
      drawLabel(labelText, x, y, *placed, s);
  }
  // Ids go beside their objects, never on one: every present object is blocked first, and an id
  // starts just above its object's box.
  std::vector<svg::Box> objectBoxes(in.size());
  for (int i = 0; i < in.size(); ++i) {
    if (!state.present[i]) continue;
    svg::Box& b = objectBoxes[i];
    b = {1e300, 1e300, -1e300, -1e300};
    for (const Vec2& p : in.objects[i].corners())
      b = {std::min(b.x0, c.x(p.x())), std::min(b.y0, c.y(p.y())), std::max(b.x1, c.x(p.x())),
           std::max(b.y1, c.y(p.y()))};
    labels.block(b);
  }
  std::vector<int> unlabelled;
  for (int i = 0; i < in.size(); ++i) {
    if (!state.present[i]) continue;
    const std::string s = std::to_string(in.objects[i].id);
    const svg::Box& b = objectBoxes[i];
    const double x = (b.x0 + b.x1) / 2, y = b.y0 - 8;
    if (const auto placed = labels.place(x, y, textWidth(s), 14))
      drawLabel(labelText, x, b.y0, *placed, s);
    else
      unlabelled.push_back(i);
  }

  // Below the room: the queues outside each exit, then the legend table of unlabelled objects.
  std::string below;
  double y = roomBottom + c.margin + 6;
  const auto line = [&](const std::string& s) {
    below += text(c.margin, y, s);
    y += kLineHeight;
  };
  for (int e = 0; e < in.exitCount(); ++e) {
    double x = c.margin;
    below +=
        text(x, y, "outside exit " + std::to_string(e) + " (capacity " + std::to_string(in.exits[e].capacity) + "):");
    x += 190;
    bool any = false;
    for (RobotPhase phase : {RobotPhase::Drop, RobotPhase::Wait, RobotPhase::Idle})
      for (int r = 0; r < plan.robots; ++r) {
        const RobotAt& at = state.robots[r];
        if (at.inside || at.exit != e || at.phase != phase) continue;
        const std::string s =
            withCarried(robotName(r) + " " + toString(phase), " ", at.carried >= 0 ? in.objects[at.carried].id : -1);
        if (x + textWidth(s) + 20 > widthPx - c.margin) {
          y += kLineHeight;
          x = c.margin + 190;
        }
        below += "  <circle cx=\"" + fmt(x + 5) + "\" cy=\"" + fmt(y - 4) + "\" r=\"5\" fill=\"" + svg::robotColour(r) +
                 "\"/>\n" + text(x + 14, y, s);
        x += textWidth(s) + 24;
        any = true;
      }
    if (!any) below += text(x, y, "nobody");
    y += kLineHeight;
  }
  if (!unlabelled.empty()) {
    line("objects too dense to label in place (id: centre in m):");
    const double column = 150;
    const int perRow = std::max(1, static_cast<int>((widthPx - 2 * c.margin) / column));
    for (std::size_t k = 0; k < unlabelled.size(); ++k) {
      const Object& o = in.objects[unlabelled[k]];
      below += text(c.margin + column * static_cast<double>(k % perRow), y,
                    std::to_string(o.id) + ": (" + fmt(o.center.x()) + ", " + fmt(o.center.y()) + ")");
      if (static_cast<int>(k % perRow) == perRow - 1 || k + 1 == unlabelled.size()) y += kLineHeight;
    }
  }
  const double heightPx = y + c.margin / 2;

  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(widthPx) + "\" height=\"" + fmt(heightPx) +
         "\" viewBox=\"0 0 " + fmt(widthPx) + " " + fmt(heightPx) + "\" font-family=\"sans-serif\">\n";
  out += "  <rect x=\"0\" y=\"0\" width=\"" + fmt(widthPx) + "\" height=\"" + fmt(heightPx) + "\" fill=\"#eef0f3\"/>\n";
  out += "  <rect x=\"" + fmt(c.x(0)) + "\" y=\"" + fmt(c.y(in.height)) + "\" width=\"" + fmt(in.width * scale) +
         "\" height=\"" + fmt(in.height * scale) + "\" fill=\"#ffffff\"/>\n";
  out += text(c.margin, c.margin - 10,
              in.name + " at t = " + fmt(time) + " s: " + plan.planner + ", k = " + std::to_string(plan.robots) +
                  ", makespan " + fmt(plan.makespan) + " s");
  return out + body + labelText + below + "</svg>\n";
}

}  // namespace mrcr
