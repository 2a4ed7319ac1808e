// SvgPrimitives: see SvgPrimitives.hpp.
#include "instances/render/SvgPrimitives.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <vector>

namespace mrcr::svg {

namespace {
constexpr const char* kRobotColours[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7",
                                         "#56b4e9", "#d55e00", "#f0e442", "#000000"};
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* robotColour(int robot) { return kRobotColours[static_cast<std::size_t>(robot) % std::size(kRobotColours)]; }

void drawWall(std::string& svg, const Canvas& c, const Instance& in, Side side) {
  const bool horizontal = side == Side::South || side == Side::North;
  const double length = horizontal ? in.width : in.height;
  std::vector<std::pair<double, double>> gaps;
  for (const Exit& e : in.exits)
    if (e.side == side) gaps.emplace_back(e.offset - e.width / 2, e.offset + e.width / 2);
  std::sort(gaps.begin(), gaps.end());
  const auto at = [&](double s) -> Vec2 {
    switch (side) {
      case Side::South: return {s, 0.0};
      case Side::North: return {s, in.height};
      case Side::West: return {0.0, s};
      case Side::East: return {in.width, s};
    }
    return {s, 0.0};
  };
  double from = 0;
  gaps.emplace_back(length, length);
  for (const auto& [lo, hi] : gaps) {
    if (lo > from)
      svg += "  <line x1=\"" + fmt(c.x(at(from).x())) + "\" y1=\"" + fmt(c.y(at(from).y())) + "\" x2=\"" +
             fmt(c.x(at(lo).x())) + "\" y2=\"" + fmt(c.y(at(lo).y())) +
             "\" stroke=\"#333\" stroke-width=\"4\" stroke-linecap=\"square\"/>\n";
    from = std::max(from, hi);
  }
}

std::string polygon(const Canvas& c, const std::array<Vec2, 4>& corners, const std::string& attributes) {
  std::string points;
  for (const Vec2& p : corners) {
    if (!points.empty()) points += ' ';
    points += c.point(p);
  }
  return "  <polygon points=\"" + points + "\" " + attributes + "/>\n";
}

}  // namespace mrcr::svg
