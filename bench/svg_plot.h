#pragma once
// Line plots as inline SVG, for the self-contained HTML report (no scripts, no network).
#include <string>
#include <utility>
#include <vector>

namespace navbench::bench {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool dashed = false;
  bool markers = false;  // draw points instead of a line
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::vector<std::pair<double, double>> shaded_x;  // x intervals to shade (e.g. GNSS outages)
  bool equal_aspect = false;                        // same scale on both axes (maps)
  int width = 640, height = 380;                    // (px)
};

std::string svg_plot(const Plot& plot);

// A colour per index, from a qualitative palette.
std::string palette(std::size_t index);

}  // namespace navbench::bench
