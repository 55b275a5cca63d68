#pragma once
// A small SVG writer for the report's scatter plots with fitted curves on linear or
// logarithmic axes (why not gnuplot: docs/own-code.md). Output is plain SVG 1.1 that
// browsers and Markdown viewers show inline; no fonts or scripts needed.
#include <cstddef>
#include <string>
#include <vector>

namespace wetgran::rheology {

// At most this many markers (or curve vertices) per series, plus a curve's last one: a
// longer series is drawn as every k-th point, and the legend says so (docs/rheology.md).
inline constexpr std::size_t maxPlotPointsPerSeries = 2000;

class SvgPlot {
 public:
  SvgPlot(std::string title, std::string xLabel, std::string yLabel, bool logX, bool logY);

  // Markers; `style` picks shape and colour (circle, square, triangle, ...; cycles).
  // `sizes` (optional, same length): marker size grows with ln(size), as the paper
  // draws larger symbols for larger strain rates.
  void addPoints(const std::vector<double>& x, const std::vector<double>& y, const std::string& label,
                 int style, const std::vector<double>& sizes = {});
  void addCurve(const std::vector<double>& x, const std::vector<double>& y, const std::string& label,
                int style, bool dashed = false);

  std::string render(int width = 640, int height = 460) const;

 private:
  struct Series {
    std::vector<double> x, y, sizes;
    std::string label;
    int style = 0;
    bool curve = false, dashed = false;
  };
  std::string title_, xLabel_, yLabel_;
  bool logX_, logY_;
  std::vector<Series> series_;
};

}  // namespace wetgran::rheology
