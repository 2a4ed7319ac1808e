// SvgRender: hand-written SVG of an instance and optionally a plan (SvgRender.hpp).
#include "instances/render/SvgRender.hpp"

#include "instances/render/LabelPlacer.hpp"
#include "instances/render/SvgPrimitives.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>

namespace mrcr {

namespace {

using svg::Canvas;
using svg::escapeXml;
using svg::fmt;
using svg::kMargin;
using svg::kPixelsPerMetre;
using svg::robotColour;

constexpr double kLegendHeight = 40;  // px below it
constexpr const char* kReachableFill = "#8fd18f";
constexpr const char* kBlockedFill = "#f08a7e";
constexpr const char* kUnknownFill = "#f2e6a0";   // reachability not computed
constexpr const char* kObstacleFill = "#9a9a9a";  // static obstacles (MODEL.md "Instance")

// Adds "x,y" to an SVG points list.
void appendPoint(std::string& points, const std::string& xy) {
  if (!points.empty()) points += ' ';
  points += xy;
}

void drawExitsAndHome(std::string& svg, const Canvas& c, const Instance& in) {
  const double rPx = in.robot.radius * kPixelsPerMetre;
  for (int e = 0; e < static_cast<int>(in.exits.size()); ++e) {
    const Vec2 home = in.home(e), centre = in.exitCenter(e);
    svg += "  <circle cx=\"" + fmt(c.x(home.x())) + "\" cy=\"" + fmt(c.y(home.y())) + "\" r=\"" + fmt(rPx) +
           "\" fill=\"none\" stroke=\"#555\" stroke-dasharray=\"3,2\"/>\n";
    // Inside the room, just above the home circle: below the wall it would collide with the legend.
    svg += "  <text x=\"" + fmt(c.x(centre.x())) + "\" y=\"" + fmt(c.y(home.y()) - rPx - 4) +
           "\" font-size=\"11\" text-anchor=\"middle\" fill=\"#555\">home (exit " + std::to_string(e) + ", capacity " +
           std::to_string(in.exits[e].capacity) + ")</text>\n";
  }
}

// Removal rank (1-based, by lift time) of each object index; 0 when the plan does not lift it.
std::vector<int> removalRanks(const Instance& in, const Plan& plan) {
  std::vector<int> order(plan.trips.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return plan.trips[a].lift < plan.trips[b].lift; });
  std::vector<int> rank(in.size(), 0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = in.indexOfId(plan.trips[order[k]].object);
    if (i >= 0) rank[i] = static_cast<int>(k) + 1;
  }
  return rank;
}

void drawPaths(std::string& svg, const Canvas& c, const Plan& plan) {
  // Only the approach: the return retraces it (MODEL.md "A trip").
  for (const Trip& t : plan.trips) {
    std::string points;
    for (const Waypoint& w : t.path) appendPoint(points, c.point(w.p));
    svg += "  <polyline points=\"" + points + "\" fill=\"none\" stroke=\"" + robotColour(t.robot) +
           "\" stroke-width=\"2\" stroke-opacity=\"0.75\" stroke-linejoin=\"round\"/>\n";
    svg += "  <circle cx=\"" + fmt(c.x(t.grasp.x())) + "\" cy=\"" + fmt(c.y(t.grasp.y())) + "\" r=\"3\" fill=\"" +
           robotColour(t.robot) + "\"/>\n";
  }
}

// Objects, then their labels placed so that none overlaps another (LabelPlacer: a moved label
// gets a leader line). Returns the labels that found no room, for the legend.
std::vector<std::string> drawObjects(std::string& svg, const Canvas& c, const Instance& in,
                                     const std::vector<bool>& reachable, const std::vector<int>* ranks) {
  for (int i = 0; i < in.size(); ++i) {
    const Object& o = in.objects[i];
    std::string points;
    for (const Vec2& p : o.corners()) appendPoint(points, c.point(p));
    const bool known = !reachable.empty();
    const bool ok = i < static_cast<int>(reachable.size()) && reachable[i];
    const char* fill = !known ? kUnknownFill : ok ? kReachableFill : kBlockedFill;
    const char* state = !known ? ", reachability not computed"
                        : ok   ? ", reachable at the start"
                               : ", blocked at the start";
    svg += "  <polygon points=\"" + points + "\" fill=\"" + fill + "\" stroke=\"#222\" stroke-width=\"1\"><title>id " +
           std::to_string(o.id) + state + "</title></polygon>\n";
  }
  svg::LabelPlacer placer({0, 0, c.x(in.width) + c.margin, c.y(0) + c.margin});
  std::vector<std::string> unplaced;
  for (int i = 0; i < in.size(); ++i) {
    const Object& o = in.objects[i];
    // With a plan the label is "#rank:id" (removal order first, as that is what a plan shows).
    std::string label = std::to_string(o.id);
    if (ranks && (*ranks)[i] > 0)
      label = std::string("#").append(std::to_string((*ranks)[i])).append(":").append(label);
    const double ax = c.x(o.center.x()), ay = c.y(o.center.y()), w = 7.0 * static_cast<double>(label.size()) + 2;
    const auto at = placer.place(ax, ay, w, 13);
    if (!at) {
      unplaced.push_back(label);
      continue;
    }
    if (at->leader)
      svg += "  <line x1=\"" + fmt(ax) + "\" y1=\"" + fmt(ay) + "\" x2=\"" + fmt(at->x) + "\" y2=\"" + fmt(at->y) +
             "\" stroke=\"#666\" stroke-width=\"0.8\"/>\n";
    svg += "  <text x=\"" + fmt(at->x) + "\" y=\"" + fmt(at->y + 4) +
           "\" font-size=\"11\" text-anchor=\"middle\" font-weight=\"bold\" fill=\"#111\">" + label + "</text>\n";
  }
  return unplaced;
}

void drawObstacles(std::string& svg, const Canvas& c, const Instance& in) {
  for (const Object& o : in.obstacles) {
    std::string points;
    for (const Vec2& p : o.corners()) appendPoint(points, c.point(p));
    svg += "  <polygon points=\"" + points + "\" fill=\"" + kObstacleFill +
           "\" stroke=\"#444\" stroke-width=\"1\"><title>obstacle " + std::to_string(o.id) + "</title></polygon>\n";
  }
}

void drawLegend(std::string& svg, const Canvas& c, const Instance& in, bool reachability, const Plan* plan,
                double widthPx, const std::vector<std::string>& unplaced) {
  double y = c.y(0) + kMargin + 10;
  double x = kMargin;
  const auto swatch = [&](const std::string& fill, const std::string& text) {
    const double advance = 22 + 6.5 * static_cast<double>(text.size());
    if (x > kMargin && x + advance > widthPx - kMargin) {  // wrap instead of running off the page
      x = kMargin;
      y += 16;
    }
    svg += "  <rect x=\"" + fmt(x) + "\" y=\"" + fmt(y - 10) + "\" width=\"12\" height=\"12\" fill=\"" + fill +
           "\" stroke=\"#222\"/>\n";
    svg += "  <text x=\"" + fmt(x + 16) + "\" y=\"" + fmt(y) + "\" font-size=\"11\">" + escapeXml(text) + "</text>\n";
    x += advance;
  };
  if (reachability) {
    swatch(kReachableFill, "reachable at the start");
    swatch(kBlockedFill, "blocked at the start");
  } else {
    swatch(kUnknownFill, "object (reachability not computed)");
  }
  if (!in.obstacles.empty()) swatch(kObstacleFill, "static obstacle");
  if (!unplaced.empty()) {
    std::string list;
    for (const std::string& label : unplaced) list += (list.empty() ? "" : ", ") + label;
    svg += "  <text x=\"" + fmt(kMargin) + "\" y=\"" + fmt(y + 16) +
           "\" font-size=\"11\">too dense to label: " + escapeXml(list) + "</text>\n";
    y += 16;
  }
  if (!plan) return;
  for (int r = 0; r < plan->robots; ++r) swatch(robotColour(r), "robot " + std::to_string(r));
  svg += "  <text x=\"" + fmt(kMargin) + "\" y=\"" + fmt(y + 18) + "\" font-size=\"11\">labels #removal order:id; " +
         escapeXml(plan->planner) + ", k = " + std::to_string(plan->robots) + ", makespan " + fmt(plan->makespan) +
         " s</text>\n";
}

}  // namespace

std::string renderSvg(const Instance& in, const std::vector<bool>& reachable, const Plan* plan) {
  const Canvas c{in.height, kPixelsPerMetre, kMargin};
  const double widthPx = 2 * kMargin + in.width * kPixelsPerMetre;
  std::string body;
  for (Side side : {Side::South, Side::North, Side::West, Side::East}) svg::drawWall(body, c, in, side);
  drawExitsAndHome(body, c, in);
  std::vector<int> ranks;
  if (plan) {
    drawPaths(body, c, *plan);
    ranks = removalRanks(in, *plan);
  }
  drawObstacles(body, c, in);
  const std::vector<std::string> unplaced = drawObjects(body, c, in, reachable, plan ? &ranks : nullptr);
  drawLegend(body, c, in, !reachable.empty(), plan, widthPx, unplaced);
  // Room for the swatch rows (about six robots per row), the unlabelled line and the caption.
  const int swatchRows = plan ? plan->robots / 6 + 2 : 0;
  const double legendPx = kLegendHeight + 16.0 * swatchRows + (unplaced.empty() ? 0 : 16);
  const double heightPx = 2 * kMargin + in.height * kPixelsPerMetre + legendPx;
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(widthPx) + "\" height=\"" + fmt(heightPx) +
         "\" viewBox=\"0 0 " + fmt(widthPx) + " " + fmt(heightPx) + "\" font-family=\"sans-serif\">\n";
  svg += "  <title>" + escapeXml(in.name) + "</title>\n";
  svg += "  <rect x=\"0\" y=\"0\" width=\"" + fmt(widthPx) + "\" height=\"" + fmt(heightPx) + "\" fill=\"#ffffff\"/>\n";
  svg += "  <text x=\"" + fmt(kMargin) + "\" y=\"" + fmt(kMargin - 10) + "\" font-size=\"13\">" + escapeXml(in.name) +
         " (" + fmt(in.width) + " m x " + fmt(in.height) + " m, " + std::to_string(in.size()) + " objects)</text>\n";
  return svg + body + "</svg>\n";
}

}  // namespace mrcr
