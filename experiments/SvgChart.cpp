// SvgChart: see SvgChart.hpp.
#include "experiments/SvgChart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>

#include "instances/render/SvgPrimitives.hpp"

namespace mrcr::runner {
namespace {

constexpr double kLeft = 56, kRight = 130, kTop = 24, kBottom = 40;  // plot margins, px; legend right

std::string num(double v, const char* format = "%.2f") {
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// Titles and series names: the same escaping as the engine's other SVG pictures.
using svg::escapeXml;

// About six ticks at 1, 2 or 5 times a power of ten.
std::vector<double> linearTicks(double lo, double hi) {
  const double raw = (hi - lo) / 6, p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * p;
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) ticks.push_back(t);
  return ticks;
}

std::string tickText(double v) {
  if (v != 0 && (std::fabs(v) < 1e-2 || std::fabs(v) >= 1e5)) return num(v, "%.0e");
  return num(v, "%g");
}

}  // namespace

const char* seriesColour(std::size_t index) {
  static constexpr const char* colours[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7",
                                            "#56b4e9", "#d55e00", "#000000", "#f0e442"};
  return colours[index % std::size(colours)];
}

std::string svgChart(const Chart& chart, double width, double height) {
  // The data range, with the error bars; on a log axis only positive values count.
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  const auto usable = [&](double y) { return !chart.log_y || y > 0; };
  for (const ChartSeries& s : chart.series)
    for (const ChartPoint& p : s.points) {
      if (!usable(p.y)) continue;
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, usable(p.y - p.sd) ? p.y - p.sd : p.y), y1 = std::max(y1, p.y + p.sd);
    }
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
                    "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
                    "\" font-family=\"sans-serif\" font-size=\"11\">\n<text x=\"" + num(kLeft) +
                    "\" y=\"15\" font-size=\"12\" font-weight=\"bold\">" + escapeXml(chart.title) + "</text>\n";
  if (!(x0 <= x1)) return svg + "<text x=\"" + num(kLeft) + "\" y=\"60\">no data</text>\n</svg>\n";
  if (chart.scatter) x0 = y0 = std::min(x0, y0), x1 = y1 = std::max(x1, y1);
  if (chart.log_y) y0 = std::log10(y0), y1 = std::log10(y1);
  // A flat series (every ratio 1 at k = 1) still gets a readable axis: at least 2 % of its level.
  const double minSpan = std::max(1e-9, 0.02 * std::max(std::fabs(y0), std::fabs(y1)));
  if (y1 - y0 < minSpan) {
    const double mid = (y0 + y1) / 2;
    y0 = mid - minSpan / 2, y1 = mid + minSpan / 2;
  }
  const double padY = y1 > y0 ? 0.06 * (y1 - y0) : 0.5, padX = x1 > x0 ? 0.04 * (x1 - x0) : 0.5;
  x0 -= padX, x1 += padX, y0 -= padY, y1 += padY;
  const double pw = width - kLeft - kRight, ph = height - kTop - kBottom;
  const auto X = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * pw; };
  const auto Y = [&](double y) { return kTop + ph - ((chart.log_y ? std::log10(y) : y) - y0) / (y1 - y0) * ph; };

  svg += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
         "\" fill=\"#fff\" stroke=\"#999\"/>\n";
  for (double t : linearTicks(x0, x1))
    svg += "<line x1=\"" + num(X(t)) + "\" x2=\"" + num(X(t)) + "\" y1=\"" + num(kTop + ph) + "\" y2=\"" +
           num(kTop + ph + 4) + "\" stroke=\"#555\"/><text x=\"" + num(X(t)) + "\" y=\"" + num(kTop + ph + 15) +
           "\" text-anchor=\"middle\">" + tickText(t) + "</text>\n";
  const std::vector<double> yTicks = chart.log_y ? [&] {
    std::vector<double> decades;
    for (double d = std::ceil(y0); d <= y1; d += 1) decades.push_back(std::pow(10.0, d));
    return decades;
  }() : linearTicks(y0, y1);
  for (double t : yTicks)
    svg += "<line x1=\"" + num(kLeft - 4) + "\" x2=\"" + num(kLeft + pw) + "\" y1=\"" + num(Y(t)) + "\" y2=\"" +
           num(Y(t)) + "\" stroke=\"#e4e4e4\"/><text x=\"" + num(kLeft - 6) + "\" y=\"" + num(Y(t) + 4) +
           "\" text-anchor=\"end\">" + tickText(t) + "</text>\n";
  svg += "<text x=\"" + num(kLeft + pw / 2) + "\" y=\"" + num(height - 6) + "\" text-anchor=\"middle\">" +
         escapeXml(chart.x_label) + "</text>\n<text transform=\"translate(12 " + num(kTop + ph / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escapeXml(chart.y_label) + "</text>\n";
  if (chart.scatter)
    svg += "<line x1=\"" + num(X(x0)) + "\" y1=\"" + num(Y(x0)) + "\" x2=\"" + num(X(x1)) + "\" y2=\"" + num(Y(x1)) +
           "\" stroke=\"#999\" stroke-dasharray=\"4 3\"><title>y = x</title></line>\n";

  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const ChartSeries& s = chart.series[i];
    std::vector<ChartPoint> points;
    std::copy_if(s.points.begin(), s.points.end(), std::back_inserter(points),
                 [&](const ChartPoint& p) { return usable(p.y); });
    std::sort(points.begin(), points.end(), [](const ChartPoint& a, const ChartPoint& b) { return a.x < b.x; });
    if (!chart.scatter && points.size() > 1) {
      std::string line;
      for (const ChartPoint& p : points) line += num(X(p.x)) + "," + num(Y(p.y)) + " ";
      svg += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"1.8\"" +
             (s.dashed ? " stroke-dasharray=\"5 3\"" : "") + "/>\n";
    }
    for (const ChartPoint& p : points) {
      if (p.sd > 0) {
        const double lo = usable(p.y - p.sd) ? p.y - p.sd : p.y;
        svg += "<line x1=\"" + num(X(p.x)) + "\" x2=\"" + num(X(p.x)) + "\" y1=\"" + num(Y(lo)) + "\" y2=\"" +
               num(Y(p.y + p.sd)) + "\" stroke=\"" + s.colour + "\"/>\n";
      }
      svg += "<circle cx=\"" + num(X(p.x)) + "\" cy=\"" + num(Y(p.y)) + "\" r=\"3\" fill=\"" + s.colour + "\"><title>" +
             escapeXml(s.name) + ": " + tickText(p.x) + ", " + num(p.y, "%.4g") +
             (p.sd > 0 ? " ± " + num(p.sd, "%.2g") : std::string()) + "</title></circle>\n";
    }
    const double ly = kTop + 8 + 16 * static_cast<double>(i);
    svg += "<line x1=\"" + num(width - kRight + 10) + "\" x2=\"" + num(width - kRight + 28) + "\" y1=\"" + num(ly) +
           "\" y2=\"" + num(ly) + "\" stroke=\"" + s.colour + "\" stroke-width=\"2\"" +
           (s.dashed ? " stroke-dasharray=\"5 3\"" : "") + "/><text x=\"" + num(width - kRight + 32) + "\" y=\"" +
           num(ly + 4) + "\">" + escapeXml(s.name) + "</text>\n";
  }
  return svg + "</svg>\n";
}

}  // namespace mrcr::runner
