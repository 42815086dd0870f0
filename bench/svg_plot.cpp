#include "bench/svg_plot.h"
#include "bench/html.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace navbench::bench {
namespace {

constexpr double kLeft = 64, kRight = 16, kTop = 30, kBottom = 46;
// Per series: 100 buckets, each drawn by its lowest and highest point, in whole pixels: the
// shape of a 10-minute track survives and the standard suite's report stays light (1.5 MB).
constexpr std::size_t kBuckets = 100;

// The indices of the points to draw: all of them when few, else per bucket of consecutive
// points the first, its lowest and its highest (in index order), and the last point.
std::vector<std::size_t> drawn_points(const std::vector<double>& y, std::size_t n) {
  std::vector<std::size_t> idx;
  if (n <= 3 * kBuckets) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t b = 0; b < kBuckets; ++b) {
    const std::size_t lo = b * n / kBuckets, hi = (b + 1) * n / kBuckets;
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (!std::isfinite(y[i])) continue;
      if (!std::isfinite(y[imin]) || y[i] < y[imin]) imin = i;
      if (!std::isfinite(y[imax]) || y[i] > y[imax]) imax = i;
    }
    for (std::size_t i : {lo, std::min(imin, imax), std::max(imin, imax)})
      if (idx.empty() || idx.back() < i) idx.push_back(i);
  }
  if (idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

// "Nice" tick step (1, 2 or 5 times a power of ten) for about `count` ticks.
double tick_step(double span, int count) {
  if (!(span > 0)) return 1.0;
  const double raw = span / count, power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * power) return m * power;
  return 10 * power;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void pad() {
    if (!(hi >= lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
    const double m = 0.04 * (hi - lo);
    lo -= m, hi += m;
  }
};

// The larger side of a series' bounding box (its unit), 0 for an empty or flat series.
double hi_lo_extent(const Range& xr, const Range& yr) {
  const double dx = xr.hi >= xr.lo ? xr.hi - xr.lo : 0.0, dy = yr.hi >= yr.lo ? yr.hi - yr.lo : 0.0;
  return std::max(dx, dy);
}


// The series the axes are fitted to: all but those whose extent is over kOffScaleFactor times
// the median series' (an estimate that diverges to 100 km would squash every other line into
// a pixel); those run off the plot, clipped, and say so in the legend.
constexpr double kOffScaleFactor = 20.0;

std::vector<bool> on_scale(const Plot& p) {
  std::vector<double> extents;
  for (const auto& s : p.series) {
    Range xr, yr;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) xr.add(s.x[i]), yr.add(s.y[i]);
    extents.push_back(hi_lo_extent(xr, yr));
  }
  std::vector<double> sorted = extents;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  std::vector<bool> on(p.series.size(), true);
  for (std::size_t k = 0; k < extents.size(); ++k) on[k] = !(median > 0 && extents[k] > kOffScaleFactor * median);
  return on;
}

}  // namespace

std::string palette(std::size_t index) {
  static const char* colors[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"};
  return colors[index % 8];
}

std::string svg_plot(const Plot& p) {
  const std::vector<bool> on = on_scale(p);
  Range xr, yr;
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    if (!on[k]) continue;
    const auto& s = p.series[k];
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) xr.add(s.x[i]), yr.add(s.y[i]);
  }
  xr.pad();
  yr.pad();
  const double w = p.width - kLeft - kRight, h = p.height - kTop - kBottom;
  if (p.equal_aspect) {  // widen the tighter axis so one metre is as long on both
    const double scale = std::max((xr.hi - xr.lo) / w, (yr.hi - yr.lo) / h);
    const double xc = 0.5 * (xr.lo + xr.hi), yc = 0.5 * (yr.lo + yr.hi);
    xr = {xc - 0.5 * scale * w, xc + 0.5 * scale * w};
    yr = {yc - 0.5 * scale * h, yc + 0.5 * scale * h};
  }
  // off-scale points are pinned just outside the frame (clipped there): short numbers, and
  // the line still leaves the plot where the series does
  auto px = [&](double x) { return std::clamp(kLeft + (x - xr.lo) / (xr.hi - xr.lo) * w, -20.0, p.width + 20.0); };
  auto py = [&](double y) { return std::clamp(kTop + (yr.hi - y) / (yr.hi - yr.lo) * h, -20.0, p.height + 20.0); };

  std::string svg = fmt::format(
      "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<title>{}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{}\" y=\"18\" font-size=\"13\" font-weight=\"bold\">{}</text>\n",
      p.width, p.height, p.width, p.height, escape(p.title), kLeft, escape(p.title));
  for (const auto& [a, b] : p.shaded_x)
    svg += fmt::format("<rect class=\"shade\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#f2d0a4\" opacity=\"0.6\"/>\n",
                       px(std::max(a, xr.lo)), kTop, std::max(0.0, px(std::min(b, xr.hi)) - px(std::max(a, xr.lo))), h);
  // grid and tick labels
  const double xs = tick_step(xr.hi - xr.lo, 6), ys = tick_step(yr.hi - yr.lo, 5);
  for (double x = std::ceil(xr.lo / xs) * xs; x <= xr.hi; x += xs)
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/><text x=\"{0:.1f}\" y=\"{3}\" "
                       "text-anchor=\"middle\">{4:g}</text>\n",
                       px(x), kTop, kTop + h, kTop + h + 14, std::abs(x) < 1e-12 ? 0.0 : x);
  for (double y = std::ceil(yr.lo / ys) * ys; y <= yr.hi; y += ys)
    svg += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/><text x=\"{3}\" y=\"{4:.1f}\" "
                       "text-anchor=\"end\">{5:g}</text>\n",
                       kLeft, py(y), kLeft + w, kLeft - 4, py(y) + 4, std::abs(y) < 1e-12 ? 0.0 : y);
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333\"/>\n", kLeft, kTop, w, h);
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", kLeft + w / 2, p.height - 8, escape(p.x_label));
  svg += fmt::format("<text transform=\"translate(14,{}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n", kTop + h / 2,
                     escape(p.y_label));
  // series, in a nested viewport of the frame (same coordinates): it clips what runs off
  // the scale, with no clip-path id to keep unique across the report's plots
  svg += fmt::format("<svg x=\"{0}\" y=\"{1}\" width=\"{2}\" height=\"{3}\" viewBox=\"{0} {1} {2} {3}\" overflow=\"hidden\">\n", kLeft, kTop, w, h);
  for (const Series& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    const std::vector<std::size_t> drawn = drawn_points(s.y, n);
    if (s.markers) {
      for (std::size_t i : drawn)
        svg += fmt::format("<circle class=\"series\" cx=\"{:.0f}\" cy=\"{:.0f}\" r=\"3.5\" fill=\"{}\"/>\n", px(s.x[i]), py(s.y[i]), s.color);
    } else {
      std::string points;
      for (std::size_t i : drawn)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points += fmt::format("{:.0f},{:.0f} ", px(s.x[i]), py(s.y[i]));
      svg += fmt::format("<polyline class=\"series\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.4\"{} points=\"{}\"/>\n", s.color,
                         s.dashed ? " stroke-dasharray=\"5,3\"" : "", points);
    }
  }
  svg += "</svg>\n";
  for (std::size_t k = 0; k < p.series.size(); ++k)
    svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"3\" fill=\"{}\"/><text x=\"{}\" y=\"{}\">{}</text>\n",
                       kLeft + w - 170, kTop + 10 + 14 * k, p.series[k].color, kLeft + w - 154, kTop + 14 + 14 * k,
                       escape(on[k] ? p.series[k].name : p.series[k].name + " (off scale)"));
  return svg + "</svg>\n";
}

}  // namespace navbench::bench
