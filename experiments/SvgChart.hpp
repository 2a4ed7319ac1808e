// SvgChart: a small chart as inline SVG for the HTML report (ReportHtml.hpp): series of points
// with mean ± sd error bars against a numeric x axis (n), linear or logarithmic y; or a scatter
// with the diagonal y = x (planned against executed makespan). Drawn by hand: the report must be
// one file with no plotting library at hand (matplotlib is optional on the machine), and lines,
// markers, ticks and a legend are all it takes.
#pragma once
#include <string>
#include <vector>

namespace mrcr::runner {

struct ChartPoint {
  double x = 0, y = 0;
  double sd = 0;  // error bar half-height (0: none)
};

struct ChartSeries {
  std::string name;
  std::string colour;   // CSS colour
  bool dashed = false;  // e.g. lookahead off, as the paper's dashed lines
  std::vector<ChartPoint> points;
};

struct Chart {
  std::string title, x_label, y_label;
  bool log_y = false;    // decades on y (computation time); values <= 0 are left out
  bool scatter = false;  // markers only, plus the diagonal y = x
  std::vector<ChartSeries> series;
};

// Series colours, in order (Okabe-Ito; readable with colour blindness).
const char* seriesColour(std::size_t index);

std::string svgChart(const Chart& chart, double width = 440, double height = 280);

}  // namespace mrcr::runner
