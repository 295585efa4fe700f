#include "bench/soak/soak_picture.hpp"

#include <algorithm>
#include <functional>

#include "draw/plot.hpp"

namespace arplan::soak {

namespace {

using Measure = std::function<double(const ProcessSample&)>;

struct Curve {
  std::string label;
  Measure measure;
};

draw::Range padded(double lo, double hi) {
  const double pad = std::max(0.05 * (hi - lo), 0.05 * std::max(1.0, hi));
  return {std::max(0.0, lo - pad), hi + pad};
}

draw::Plot plot_series(const SoakSeries& s, const std::vector<Curve>& curves,
                       const std::string& y_label, bool legend) {
  double lo = 1e300, hi = -1e300;
  for (const Curve& c : curves)
    for (const SoakPoint& p : s.points) {
      lo = std::min(lo, c.measure(p.sample));
      hi = std::max(hi, c.measure(p.sample));
    }
  const double last = s.points.empty() ? 1 : s.points.back().step;
  draw::Plot plot(520, 380, {0, std::max(1.0, last)}, padded(lo, hi));
  plot.title(s.name);
  plot.x_label(s.unit);
  plot.y_label(y_label);
  plot.axes();
  std::vector<draw::LegendEntry> entries;
  for (size_t i = 0; i < curves.size(); ++i) {
    std::vector<draw::Point> points;
    for (const SoakPoint& p : s.points) points.push_back({p.step, curves[i].measure(p.sample)});
    const draw::Colour colour = draw::series_colour(static_cast<int>(i));
    plot.polyline(points, {colour, 2.0});
    plot.markers(points, draw::Marker::Dot, colour, 4);
    entries.push_back({curves[i].label, colour});
  }
  if (legend) plot.legend(entries);
  return plot;
}

void draw_row(const std::vector<SoakSeries>& series, const std::vector<Curve>& curves,
              const std::string& y_label, const std::string& path, const std::string& note) {
  std::vector<draw::Plot> plots;
  for (size_t i = 0; i < series.size(); ++i)
    plots.push_back(plot_series(series[i], curves, y_label, i + 1 == series.size()));
  plots.back().note(note);
  draw::PlotRow(std::move(plots)).save(path);
}

}  // namespace

void draw_soak(const std::vector<SoakSeries>& series, const std::string& memory_png,
               const std::string& handles_png, const std::string& note) {
  draw_row(series, {{"resident MB", [](const ProcessSample& s) { return s.rss_kb / 1024.0; }}},
           "resident memory (MB)", memory_png, note);
  draw_row(series,
           {{"memory mappings", [](const ProcessSample& s) { return double(s.mappings); }},
            {"open fds", [](const ProcessSample& s) { return double(s.fds); }}},
           "count", handles_png, note);
}

}  // namespace arplan::soak
