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

// One scale for every plot of a row, from zero, so that a flat curve looks as flat as it is.
draw::Range shared_range(const std::vector<SoakSeries>& series, const std::vector<Curve>& curves) {
  double hi = 1;
  for (const SoakSeries& s : series)
    for (const Curve& c : curves)
      for (const SoakPoint& p : s.points) hi = std::max(hi, c.measure(p.sample));
  return {0, 1.1 * hi};
}

// The last plot is wider by the legend's room, so the data rectangles match.
draw::Plot plot_series(const SoakSeries& s, double warmed_up, const std::vector<Curve>& curves,
                       draw::Range y, const std::string& y_label, const std::string* legend_note) {
  const double last = s.points.empty() ? 1 : s.points.back().step;
  draw::Plot plot(legend_note ? 760 : 480, 380, {0, 1.04 * std::max(1.0, last)}, y);
  plot.title(s.name);
  plot.x_label(s.unit);
  plot.y_label(y_label);
  plot.axes();
  plot.polyline({{warmed_up, y.lo}, {warmed_up, y.hi}}, {draw::colours::grey, 1.0, true});
  plot.text({warmed_up, y.lo + 0.04 * (y.hi - y.lo)}, " warmed up", 10, draw::colours::grey);
  std::vector<draw::LegendEntry> entries;
  for (size_t i = 0; i < curves.size(); ++i) {
    std::vector<draw::Point> points;
    for (const SoakPoint& p : s.points) points.push_back({p.step, curves[i].measure(p.sample)});
    const draw::Colour colour = draw::series_colour(static_cast<int>(i));
    plot.polyline(points, {colour, 2.0});
    plot.markers(points, draw::Marker::Dot, colour, 4);
    entries.push_back({curves[i].label, colour});
  }
  if (legend_note) {
    plot.legend(entries);
    plot.note(*legend_note);
  }
  return plot;
}

void draw_row(const std::vector<SoakSeries>& series, const std::vector<double>& warmed_up,
              const std::vector<Curve>& curves, const std::string& y_label, const std::string& path,
              const std::string& note) {
  const draw::Range y = shared_range(series, curves);
  std::vector<draw::Plot> plots;
  for (size_t i = 0; i < series.size(); ++i)
    plots.push_back(plot_series(series[i], warmed_up.at(i), curves, y, y_label,
                                i + 1 == series.size() ? &note : nullptr));
  draw::PlotRow(std::move(plots)).save(path);
}

}  // namespace

void draw_soak(const std::vector<SoakSeries>& series, const std::vector<double>& warmed_up,
               const std::string& memory_png, const std::string& handles_png,
               const std::string& note) {
  draw_row(series, warmed_up,
           {{"resident MB", [](const ProcessSample& s) { return s.rss_kb / 1024.0; }}},
           "resident memory (MB)", memory_png, note);
  draw_row(series, warmed_up,
           {{"memory mappings", [](const ProcessSample& s) { return double(s.mappings); }},
            {"open fds", [](const ProcessSample& s) { return double(s.fds); }}},
           "count", handles_png, note);
}

}  // namespace arplan::soak
