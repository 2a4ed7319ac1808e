// SvgPrimitives: the pieces both SVG pictures share (SvgRender: the whole plan; SnapshotSvg: the
// state at one time): number formatting, XML escaping, the metre-to-pixel canvas, robot colours,
// and the walls with their exit gaps (MODEL.md "Instance": an exit is a gap in one wall).
#pragma once
#include <string>

#include "engine/model/Instance.hpp"

namespace mrcr::svg {

constexpr double kPixelsPerMetre = 60;
constexpr double kMargin = 30;  // px around the workspace

std::string fmt(double x);  // two decimals
std::string escapeXml(const std::string& s);
// Okabe-Ito colours (readable with colour blindness), reused cyclically beyond eight robots.
const char* robotColour(int robot);

// Workspace metres to SVG pixels; SVG's y axis points down.
struct Canvas {
  double height;  // workspace height H in metres
  double scale = kPixelsPerMetre;
  double margin = kMargin;
  double x(double mx) const { return margin + mx * scale; }
  double y(double my) const { return margin + (height - my) * scale; }
  std::string point(const Vec2& p) const { return fmt(x(p.x())) + "," + fmt(y(p.y())); }
};

// One wall as segments along it, interrupted by the exit gaps on it.
void drawWall(std::string& svg, const Canvas& c, const Instance& in, Side side);
// An oriented rectangle (object or obstacle) as a polygon with the given attributes.
std::string polygon(const Canvas& c, const std::array<Vec2, 4>& corners, const std::string& attributes);

}  // namespace mrcr::svg
