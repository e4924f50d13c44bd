// A dependency-free SVG writer for stacked time-history panels (q, ω, ε, error against time).
// Contract: allocates; no shared state; returns false when the file cannot be written.
#pragma once

#include <string>
#include <vector>

namespace poinsot::monitor {

struct Series {
  std::string name;
  std::string color;  ///< any SVG colour
  std::vector<double> x, y;
};

struct Panel {
  std::string title;
  std::string y_label;
  std::vector<Series> series;
};

[[nodiscard]] bool write_svg(const std::string& path, const std::string& title, const std::string& x_label,
                             const std::vector<Panel>& panels);

}  // namespace poinsot::monitor
