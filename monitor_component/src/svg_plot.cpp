#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace poinsot::monitor {
namespace {

constexpr double kWidth = 900.0, kPanelHeight = 190.0, kLeft = 90.0, kRight = 150.0, kTop = 40.0, kGap = 40.0;
constexpr int kMaxTicks = 20;  // tick_step gives 5-10 ticks per axis; the bound only guards degenerate ranges

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') {
      o += "&lt;";
    } else if (c == '>') {
      o += "&gt;";
    } else if (c == '&') {
      o += "&amp;";
    } else {
      o += c;
    }
  }
  return o;
}

// "Nice" tick step (1, 2 or 5 × 10^k) for about five ticks.
double tick_step(double span) {
  const double raw = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

}  // namespace

bool write_svg(const std::string& path, const std::string& title, const std::string& x_label,
               const std::vector<Panel>& panels) {
  std::ofstream out(path);
  if (!out) return false;
  const double height = kTop + static_cast<double>(panels.size()) * (kPanelHeight + kGap) + 20.0;
  const double plot_w = kWidth - kLeft - kRight;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << escape(title)
      << "</text>\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    const double top = kTop + static_cast<double>(p) * (kPanelHeight + kGap);
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Series& s : panel.series) {
      for (double v : s.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
      for (double v : s.y) {
        if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
      }
    }
    if (!(x1 > x0)) x0 = 0.0, x1 = 1.0;
    if (!std::isfinite(y0)) y0 = 0.0, y1 = 1.0;
    if (!(y1 > y0)) {
      const double pad = y0 == 0.0 ? 1.0 : std::abs(y0) * 0.1;
      y0 -= pad, y1 += pad;
    }
    const double ypad = 0.05 * (y1 - y0);
    y0 -= ypad, y1 += ypad;
    const auto X = [&](double v) { return kLeft + (v - x0) / (x1 - x0) * plot_w; };
    const auto Y = [&](double v) { return top + kPanelHeight - (v - y0) / (y1 - y0) * kPanelHeight; };
    out << "<rect x=\"" << kLeft << "\" y=\"" << top << "\" width=\"" << plot_w << "\" height=\"" << kPanelHeight
        << "\" fill=\"none\" stroke=\"black\"/>\n";
    out << "<text x=\"" << kLeft << "\" y=\"" << top - 6 << "\" font-size=\"12\">" << escape(panel.title)
        << "</text>\n";
    out << "<text transform=\"translate(18," << top + kPanelHeight / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
        << escape(panel.y_label) << "</text>\n";
    const double ys = tick_step(y1 - y0);
    // Ticks by index, not by accumulating v += ys: no drift, and bounded whatever the range.
    for (int k = 0; k < kMaxTicks; ++k) {
      const double v = (std::ceil(y0 / ys) + k) * ys;
      if (v > y1) break;
      out << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + plot_w << "\" y1=\"" << Y(v) << "\" y2=\"" << Y(v)
          << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 4 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">"
          << fmt(std::abs(v) < ys * 1e-9 ? 0.0 : v) << "</text>\n";
    }
    const double xs = tick_step(x1 - x0);
    for (int k = 0; k < kMaxTicks; ++k) {
      const double v = (std::ceil(x0 / xs) + k) * xs;
      if (v > x1) break;
      out << "<line y1=\"" << top << "\" y2=\"" << top + kPanelHeight << "\" x1=\"" << X(v) << "\" x2=\"" << X(v)
          << "\" stroke=\"#eee\"/><text x=\"" << X(v) << "\" y=\"" << top + kPanelHeight + 13
          << "\" text-anchor=\"middle\">" << fmt(v) << "</text>\n";
    }
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const Series& s = panel.series[i];
      out << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.3\" points=\"";
      for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
        if (std::isfinite(s.y[k])) out << X(s.x[k]) << ',' << Y(s.y[k]) << ' ';
      }
      out << "\"/>\n";
      const double ly = top + 14.0 + 15.0 * static_cast<double>(i);
      out << "<line x1=\"" << kLeft + plot_w + 10 << "\" x2=\"" << kLeft + plot_w + 30 << "\" y1=\"" << ly - 4
          << "\" y2=\"" << ly - 4 << "\" stroke=\"" << s.color << "\" stroke-width=\"2\"/><text x=\""
          << kLeft + plot_w + 35 << "\" y=\"" << ly << "\">" << escape(s.name) << "</text>\n";
    }
  }
  out << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << height - 8 << "\" text-anchor=\"middle\">"
      << escape(x_label) << "</text>\n</svg>\n";
  return static_cast<bool>(out);
}

}  // namespace poinsot::monitor
