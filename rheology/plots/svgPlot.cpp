#include "rheology/plots/svgPlot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace wetgran::rheology {
namespace {

const char* kColours[] = {"#1f4e9c", "#c0392b", "#1e8449", "#7d3c98", "#b9770e", "#117a8b"};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

struct Axis {
  bool log;
  double lo, hi;  // in data units
  // Data value -> fraction of the axis length.
  double frac(double v) const {
    return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
  }
  // Major ticks: decades on a log axis; 1-2-5 steps on a linear one.
  std::vector<double> ticks() const {
    std::vector<double> t;
    if (log) {
      for (int e = int(std::floor(std::log10(lo))); e <= int(std::ceil(std::log10(hi))); ++e) {
        const double v = std::pow(10.0, e);
        if (v >= lo * 0.999 && v <= hi * 1.001) t.push_back(v);
      }
      return t;
    }
    const double raw = (hi - lo) / 6.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    return t;
  }
};

Axis makeAxis(bool log, std::vector<double> values) {
  Axis a{log, 0.0, 1.0};
  if (log) values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !(v > 0.0); }), values.end());
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return log ? Axis{true, 1.0, 10.0} : a;
  const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
  double lo = *mn, hi = *mx;
  if (log) {
    // Pad to whole decades if the data span more than one, else a little.
    if (hi / lo > 10.0) {
      lo = std::pow(10.0, std::floor(std::log10(lo)));
      hi = std::pow(10.0, std::ceil(std::log10(hi)));
    } else {
      lo /= 1.5;
      hi *= 1.5;
    }
  } else {
    const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1.0, std::abs(hi) * 0.1);
    lo = lo >= 0.0 && lo - pad < 0.0 ? 0.0 : lo - pad;
    hi += pad;
  }
  return Axis{log, lo, hi};
}

std::string marker(int style, double x, double y, double r) {
  const char* colour = kColours[style % 6];
  std::ostringstream s;
  s << "<g fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.2\">";
  switch (style % 5) {
    case 0: s << "<circle cx=\"" << fmt(x) << "\" cy=\"" << fmt(y) << "\" r=\"" << fmt(r) << "\" fill=\"" << colour << "\" fill-opacity=\"0.5\"/>"; break;
    case 1: s << "<rect x=\"" << fmt(x - r) << "\" y=\"" << fmt(y - r) << "\" width=\"" << fmt(2 * r) << "\" height=\"" << fmt(2 * r) << "\"/>"; break;
    case 2: s << "<path d=\"M" << fmt(x) << "," << fmt(y - 1.2 * r) << "L" << fmt(x + r) << "," << fmt(y + 0.8 * r) << "L" << fmt(x - r) << "," << fmt(y + 0.8 * r) << "Z\"/>"; break;
    case 3: s << "<path d=\"M" << fmt(x) << "," << fmt(y + 1.2 * r) << "L" << fmt(x + r) << "," << fmt(y - 0.8 * r) << "L" << fmt(x - r) << "," << fmt(y - 0.8 * r) << "Z\"/>"; break;
    default: s << "<circle cx=\"" << fmt(x) << "\" cy=\"" << fmt(y) << "\" r=\"" << fmt(r) << "\"/>"; break;
  }
  s << "</g>";
  return s.str();
}

// A tick label at (x, y) with the given anchor; decades as 10 with a raised
// exponent, drawn as two <text> elements so that every renderer places them alike.
std::string tickLabel(const Axis& a, double v, double x, double y, const char* anchor) {
  std::ostringstream s;
  if (!a.log) {
    s << "<text x=\"" << fmt(x) << "\" y=\"" << fmt(y) << "\" text-anchor=\"" << anchor << "\">" << fmt(v) << "</text>";
    return s.str();
  }
  const std::string e = std::to_string(int(std::lround(std::log10(v))));
  const double w = 6.5 * (2 + 0.8 * e.size());  // approximate width of "10" + exponent
  const double x0 = std::string(anchor) == "end" ? x - w : x - 0.5 * w;
  s << "<text x=\"" << fmt(x0) << "\" y=\"" << fmt(y) << "\">10</text><text x=\"" << fmt(x0 + 14)
    << "\" y=\"" << fmt(y - 6) << "\" font-size=\"9\">" << e << "</text>";
  return s.str();
}

}  // namespace

SvgPlot::SvgPlot(std::string title, std::string xLabel, std::string yLabel, bool logX, bool logY)
    : title_(std::move(title)), xLabel_(std::move(xLabel)), yLabel_(std::move(yLabel)), logX_(logX), logY_(logY) {}

namespace {
// Every k-th element, k = ceil(n / maxPlotPointsPerSeries), and always the last one (a
// curve keeps its end); `v` unchanged when short enough or empty.
std::vector<double> everyKth(const std::vector<double>& v, std::size_t k) {
  if (k <= 1 || v.empty()) return v;
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += k) out.push_back(v[i]);
  if ((v.size() - 1) % k != 0) out.push_back(v.back());
  return out;
}
std::size_t strideFor(std::size_t n) { return (n + maxPlotPointsPerSeries - 1) / maxPlotPointsPerSeries; }
}  // namespace

void SvgPlot::addPoints(const std::vector<double>& x, const std::vector<double>& y, const std::string& label,
                        int style, const std::vector<double>& sizes) {
  // A million cells would be hundreds of MB of SVG: a regular subset, said in the legend.
  const std::size_t k = strideFor(x.size());
  const std::string shown = k <= 1 ? label
                                   : label + " (1 in " + std::to_string(k) + " of " + std::to_string(x.size()) + " shown)";
  series_.push_back({everyKth(x, k), everyKth(y, k), everyKth(sizes, k), shown, style, false, false});
}

void SvgPlot::addCurve(const std::vector<double>& x, const std::vector<double>& y, const std::string& label,
                       int style, bool dashed) {
  const std::size_t k = strideFor(x.size());
  series_.push_back({everyKth(x, k), everyKth(y, k), {}, label, style, true, dashed});
}

std::string SvgPlot::render(int width, int height) const {
  std::vector<double> xs, ys;
  for (const auto& s : series_) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  const Axis ax = makeAxis(logX_, xs), ay = makeAxis(logY_, ys);
  const double left = 70, right = width - 20, top = 34, bottom = height - 50;
  const auto px = [&](double v) { return left + ax.frac(v) * (right - left); };
  const auto py = [&](double v) { return bottom - ay.frac(v) * (bottom - top); };
  const auto visible = [&](double x, double y) {
    return std::isfinite(x) && std::isfinite(y) && (!logX_ || x > 0) && (!logY_ || y > 0);
  };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << escape(title_) << "</text>\n"
    ;
  // Axes frame, ticks, grid.
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << right - left << "\" height=\"" << bottom - top
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double t : ax.ticks()) {
    const double x = px(t);
    s << "<line x1=\"" << fmt(x) << "\" y1=\"" << top << "\" x2=\"" << fmt(x) << "\" y2=\"" << bottom
      << "\" stroke=\"#ddd\"/>" << tickLabel(ax, t, x, bottom + 18, "middle") << "\n";
  }
  for (double t : ay.ticks()) {
    const double y = py(t);
    s << "<line x1=\"" << left << "\" y1=\"" << fmt(y) << "\" x2=\"" << right << "\" y2=\"" << fmt(y)
      << "\" stroke=\"#ddd\"/>" << tickLabel(ay, t, left - 6, y + 4, "end") << "\n";
  }
  s << "<text x=\"" << (left + right) / 2 << "\" y=\"" << height - 12 << "\" text-anchor=\"middle\">"
    << escape(xLabel_) << "</text>\n<text transform=\"translate(16," << (top + bottom) / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << escape(yLabel_) << "</text>\n";

  s << "<g>\n";
  for (const auto& ser : series_) {
    if (ser.curve) {
      s << "<polyline fill=\"none\" stroke=\"" << kColours[ser.style % 6] << "\" stroke-width=\"2\""
        << (ser.dashed ? " stroke-dasharray=\"7,4\"" : "") << " points=\"";
      for (std::size_t i = 0; i < ser.x.size(); ++i) {
        if (visible(ser.x[i], ser.y[i])) s << fmt(px(ser.x[i])) << "," << fmt(py(ser.y[i])) << " ";
      }
      s << "\"/>\n";
      continue;
    }
    double sMin = std::numeric_limits<double>::infinity(), sMax = 0.0;
    for (double v : ser.sizes) {
      if (v > 0.0) {
        sMin = std::min(sMin, v);
        sMax = std::max(sMax, v);
      }
    }
    for (std::size_t i = 0; i < ser.x.size(); ++i) {
      if (!visible(ser.x[i], ser.y[i])) continue;
      double r = 3.0;
      if (i < ser.sizes.size() && ser.sizes[i] > 0.0 && sMax > sMin) {
        r = 1.5 + 4.0 * std::log(ser.sizes[i] / sMin) / std::log(sMax / sMin);
      }
      s << marker(ser.style, px(ser.x[i]), py(ser.y[i]), r) << "\n";
    }
  }
  s << "</g>\n";
  // Legend, top right inside the frame.
  double ly = top + 16;  // the axes span all data, so nothing needs clipping
  for (const auto& ser : series_) {
    if (ser.label.empty()) continue;
    const double lx = right - 270;
    if (ser.curve) {
      s << "<line x1=\"" << lx << "\" y1=\"" << ly - 4 << "\" x2=\"" << lx + 22 << "\" y2=\"" << ly - 4
        << "\" stroke=\"" << kColours[ser.style % 6] << "\" stroke-width=\"2\""
        << (ser.dashed ? " stroke-dasharray=\"7,4\"" : "") << "/>";
    } else {
      s << marker(ser.style, lx + 11, ly - 4, 3.5);
    }
    s << "<text x=\"" << lx + 28 << "\" y=\"" << ly << "\">" << escape(ser.label) << "</text>\n";
    ly += 16;
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace wetgran::rheology
